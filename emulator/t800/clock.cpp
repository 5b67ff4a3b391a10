#include "emulator/t800/clock.hpp"

#include <array>
#include <utility>

namespace t800emu::t800 {

namespace {
// The speed grades of t800-timing.md §0 [T400DS-p8].
constexpr std::array<std::pair<std::string_view, unsigned>, 6> kGrades = {{
    {"17.5", 7}, {"20", 8}, {"22.5", 9}, {"25", 10}, {"30", 12}, {"35", 14},
}};
}  // namespace

std::optional<Clock> Clock::from_speed_grade(std::string_view mhz) {
  for (auto [name, k] : kGrades) {
    if (name == mhz) return Clock{k};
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
  for (auto [name, k] : kGrades) {
    if (k == k_) return std::string(name);
  }
  return "?";
}

}  // namespace t800emu::t800
