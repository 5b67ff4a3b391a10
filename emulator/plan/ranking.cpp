#include "emulator/plan/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace t800emu::plan {

CaseCost cost_of(const Cost& cost, const CaseResult& result) {
  if (!result.ok) return {};
  double sum = 0;
  for (const auto& w : cost.weights) {
    const double* v = result.find(w.key);
    if (v == nullptr) return {std::nullopt, w.key};
    sum += w.weight * *v;
  }
  const double* share = result.find("deadline_miss_share");
  if (share != nullptr) sum += cost.deadline_penalty * *share;
  if (!std::isfinite(sum)) return {std::nullopt, "a finite cost"};  // a diverged plant's figures
  return {sum, {}};
}

std::vector<std::uint64_t> rank(const std::vector<CaseCost>& costs) {
  std::vector<std::uint64_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::uint64_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::uint64_t a, std::uint64_t b) {
    const auto& x = costs[a].value;
    const auto& y = costs[b].value;
    if (x.has_value() != y.has_value()) return x.has_value();
    return x.has_value() && *x < *y;
  });
  return order;
}

}  // namespace t800emu::plan
