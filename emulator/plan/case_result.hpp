#pragma once
// What one case gives the ranking: its figures (the report's latency figures, then every metric
// the program recorded, by key) or why its emulation failed. Simulated quantities only.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "emulator/report/run_summary.hpp"

namespace t800emu::plan {

struct Figure {
  std::string key;
  double value = 0;
};

struct CaseResult {
  bool ok = false;
  std::string failure;          // the emulation's error, one line (ok == false)
  std::vector<Figure> figures;  // latency_figure_keys() in order, then the metrics in the program's order
  double periods = 0;

  const double* find(const std::string& key) const;
};

// The report's figures every case has, in this order: worst, mean, p50, p99 latency and jitter
// (us), deadline misses and their share of the periods, the busiest processor's busy share
// (utilisation), the throughput the network could sustain (periods/s).
const std::vector<std::string>& latency_figure_keys();

CaseResult result_of(const report::RunSummary& summary);
CaseResult failed(std::string why);

}  // namespace t800emu::plan
