#pragma once
// The paper's measured level times (§4.3: one T800-20, internal memory, timer 0). They are the
// comparison column of reports and the target of the regression test, never an input.
#include <array>

namespace t800emu::kernels::paper {
inline constexpr std::array<double, 4> level_us = {98, 20, 10, 4};
inline constexpr double total_us = 132;
// §4.4: one byte over a 20 Mbit/s link, and from the master to the 7th worker.
inline constexpr double byte_ns_20mbit = 550;
inline constexpr double byte_to_7th_worker_us = 1.1;
}  // namespace t800emu::kernels::paper
