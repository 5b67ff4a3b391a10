#pragma once
// The cycles of one maths library call at one argument, as the cost model derives them: what
// `t800emu costs --call NAME --arg X` prints (docs/cost-model.md, "One call's cycles").
#include <cstdint>
#include <optional>
#include <string_view>

#include "occam_kernels/maths/maths_routines.hpp"

namespace t800emu::kernels {

struct CallCost {
  const MathsRoutine* routine;
  double value;          // the library's result (a REAL32 result widened)
  std::uint64_t cycles;  // from the caller's first argument load to the result on the FPU stack
};

// `name` called on variables of its precision, X at slot 0 of a fresh caller's workspace and a
// second argument (Y, or ATAN2's and SCALEB's n, `y` converted to INT) in the slot after it, in
// on-chip memory with the default error mode (the call as the case study's level 1 makes it).
// A REAL32 routine takes its arguments rounded to REAL32; a one-argument routine ignores `y`.
// No value if `name` is not a costed routine (maths_routines.hpp).
std::optional<CallCost> call_cost(std::string_view name, double x, double y = 0);

}  // namespace t800emu::kernels
