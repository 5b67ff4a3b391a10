#include "emulator/plan/case_result.hpp"

#include <algorithm>

namespace t800emu::plan {

const double* CaseResult::find(const std::string& key) const {
  for (const auto& f : figures) {
    if (f.key == key) return &f.value;
  }
  return nullptr;
}

const std::vector<std::string>& latency_figure_keys() {
  static const std::vector<std::string> keys = {"latency_worst_us", "latency_mean_us",  "latency_p50_us",
                                                "latency_p99_us",   "latency_jitter_us", "deadline_misses",
                                                "deadline_miss_share", "utilisation",   "throughput_per_s"};
  return keys;
}

CaseResult result_of(const report::RunSummary& s) {
  CaseResult r;
  r.ok = true;
  r.periods = static_cast<double>(s.periods);
  double busiest = 0;
  for (const auto& p : s.processors) busiest = std::max(busiest, p.busy_share);
  const double misses = static_cast<double>(s.deadline_misses);
  r.figures = {{"latency_worst_us", s.latency_worst_us},
               {"latency_mean_us", s.latency_mean_us},
               {"latency_p50_us", s.latency_p50_us},
               {"latency_p99_us", s.latency_p99_us},
               {"latency_jitter_us", s.latency_jitter_us},
               {"deadline_misses", misses},
               {"deadline_miss_share", s.periods > 0 ? misses / static_cast<double>(s.periods) : 0},
               {"utilisation", busiest},
               {"throughput_per_s", s.throughput_per_s}};
  for (const auto& m : s.metrics) {
    if (r.find(m.key) == nullptr) r.figures.push_back({m.key, m.value});
  }
  return r;
}

CaseResult failed(std::string why) {
  CaseResult r;
  r.failure = std::move(why);
  const auto nl = r.failure.find('\n');
  if (nl != std::string::npos) r.failure.resize(nl);
  return r;
}

}  // namespace t800emu::plan
