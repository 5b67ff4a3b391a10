#pragma once
// `t800emu plan SWEEP`: the planning level (docs/planning.md). Reads and checks the whole sweep
// before any case runs (exit 2 and nothing written on bad input), runs the cases on threads (and
// across mpirun's ranks), writes the CSV as cases complete and the JSON at the end, and prints the
// best cases. Exit codes: 0 done (failed cases are rows, not errors), 2 bad input or usage,
// 130 interrupted (SIGINT or SIGTERM: the CSV holds the whole rows of the cases done before).
#include <cstddef>
#include <optional>
#include <string>

namespace t800emu::app {

struct PlanRequest {
  std::string sweep;
  std::optional<unsigned> jobs;  // default: every core
  std::string csv, json;         // empty: not written
  std::size_t top = 10;
};

inline constexpr int kPlanInterrupted = 130;  // 128 + SIGINT, as a shell reports it

int plan_command(const PlanRequest& request);

}  // namespace t800emu::app
