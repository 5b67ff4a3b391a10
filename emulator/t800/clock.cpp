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

std::string Clock::grade() const {
  for (auto [name, k] : kGrades) {
    if (k == k_) return std::string(name);
  }
  return "?";
}

}  // namespace t800emu::t800
