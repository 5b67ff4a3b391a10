#pragma once
// Processor clock from the speed grade. The T800's PLL multiplies the 5 MHz ClockIn
// (t800-timing.md §0), so a grade is a multiple of 2.5 MHz: 17.5 = 7 × 2.5, 20 = 8 × 2.5 ...
// The one rounding rule: n cycles last round(n × 400'000 ps / k) for k half-multiples of 5 MHz,
// rounded once per conversion (never per cycle), so long runs do not drift.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "emulator/sim/time.hpp"

namespace t800emu::t800 {

class Clock {
 public:
  // k = MHz / 2.5: 7 (17.5), 8 (20), 9 (22.5), 10 (25), 12 (30), 14 (35).
  static std::optional<Clock> from_speed_grade(std::string_view mhz);
  static Clock mhz20() { return Clock{8}; }

  sim::Duration cycles(std::uint64_t n) const {
    // 2.5 MHz period is 400'000 ps.
    const std::uint64_t ps = (n * 400'000u + k_ / 2) / k_;
    return sim::Duration::ps(static_cast<std::int64_t>(ps));
  }
  // The fewest cycles that last at least d under the rounding rule above: the inverse of
  // cycles(), so cycles_in(cycles(n)) == n at every grade. The remainder of a preempted or
  // timesliced burst is cycles_in(burst_end - now): a partial cycle counts as one still to run,
  // and a burst cut at the instant it starts keeps exactly its cycles.
  std::uint64_t cycles_in(sim::Duration d) const;
  std::string grade() const;  // "20", "17.5", ...
  unsigned half_multiple() const { return k_; }

 private:
  explicit Clock(unsigned k) : k_(k) {}
  unsigned k_;
};

}  // namespace t800emu::t800
