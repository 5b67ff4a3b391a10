#pragma once
// A sweep's cases on threads: each thread takes the next case (an atomic counter), runs it with
// its own registry, and the results are handed on in case order as soon as all the cases before
// them are done, so that what is written does not depend on the number of threads. Once `stop` is
// set no case is started and the ones running are dropped.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "emulator/plan/case_result.hpp"
#include "emulator/session/registry.hpp"

namespace t800emu::app {

struct CasePool {
  // Runs case `index` (std::nullopt: dropped at a stop).
  std::function<std::optional<plan::CaseResult>(const session::Registry&, std::uint64_t index)> run;
  // Given each result in the order of `indices`, one at a time.
  std::function<void(std::uint64_t index, const plan::CaseResult&)> in_order;
  // After each case, with the cases done so far (under the same lock as in_order).
  std::function<void(std::uint64_t done)> progress;

  // Runs indices on `jobs` threads; returns the results in the order of `indices`, only the first
  // ones up to the first case not run when stopped.
  std::vector<plan::CaseResult> run_all(const std::vector<std::uint64_t>& indices, unsigned jobs,
                                        const std::atomic<bool>& stop) const;
};

}  // namespace t800emu::app
