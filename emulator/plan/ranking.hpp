#pragma once
// The ranking of a sweep's cases by their cost (docs/planning.md, "Cost"):
//   cost = sum over the weights of weight * figure + deadline_penalty * deadline_miss_share.
// A failed case, or one that lacks a weighted figure, has no cost and ranks after every case
// that has one. Ties, and the cases without a cost, keep the cases' order.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "emulator/plan/case_result.hpp"
#include "emulator/plan/sweep.hpp"

namespace t800emu::plan {

struct CaseCost {
  std::optional<double> value;
  std::string missing;  // the weighted figure the case lacks, when value is empty and the case ran
};

CaseCost cost_of(const Cost& cost, const CaseResult& result);

// Case indices, best first.
std::vector<std::uint64_t> rank(const std::vector<CaseCost>& costs);

}  // namespace t800emu::plan
