#include "emulator/sim/time.hpp"

#include <cstdlib>

namespace t800emu::sim {

std::string format_us(Duration d) {
  const std::int64_t ps = d.ps();
  const bool negative = ps < 0;
  // Round half away from zero to the nanosecond, then print us.nnn.
  const std::uint64_t mag = negative ? static_cast<std::uint64_t>(-(ps + 1)) + 1 : static_cast<std::uint64_t>(ps);
  const std::uint64_t ns = (mag + 500) / 1000;
  return fmt::format("{}{}.{:03} us", negative ? "-" : "", ns / 1000, ns % 1000);
}

}  // namespace t800emu::sim
