#include "emulator/t800/clock.hpp"

#include "emulator/t800/cost_table.hpp"

namespace t800emu::t800 {

std::optional<Clock> Clock::from_speed_grade(std::string_view mhz) {
  for (const auto& g : facts::speed_grades) {
    if (g.mhz == mhz) return Clock{g.k};
  }
  return std::nullopt;
}

std::uint64_t Clock::cycles_in(sim::Duration d) const {
  if (d.ps() <= 0) return 0;
  const auto ps = static_cast<std::uint64_t>(d.ps());
  // First guess: the exact quotient ps x k / 400 000 rounded down (split so as not to overflow);
  // cycles() rounds to the nearest picosecond, so the answer is within one of it.
  std::uint64_t n = (ps / 400'000u) * k_ + (ps % 400'000u) * k_ / 400'000u;
  while (n > 0 && cycles(n - 1).ps() >= d.ps()) --n;
  while (cycles(n).ps() < d.ps()) ++n;
  return n;
}

std::string Clock::grade() const {
  for (const auto& g : facts::speed_grades) {
    if (g.k == k_) return std::string(g.mhz);
  }
  return "?";
}

}  // namespace t800emu::t800
