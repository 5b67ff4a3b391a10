#pragma once
// `t800emu compare`: several runs side by side, the speedup of each relative to the first (by
// worst sample-to-torque latency) and a one-line conclusion.
#include <string>
#include <vector>

#include "emulator/report/run_summary.hpp"

namespace t800emu::report {

struct ComparedRun {
  RunSummary run;
  double speedup = 1;  // first run's worst latency / this run's
};

std::vector<ComparedRun> compare(std::vector<RunSummary> runs);
// Which meet their deadline, which is fastest and by how much over the next.
std::string conclusion(const std::vector<ComparedRun>& runs);
std::string format_comparison_text(const std::vector<ComparedRun>& runs);
std::string format_comparison_json(const std::vector<ComparedRun>& runs);

}  // namespace t800emu::report
