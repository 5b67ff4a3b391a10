#pragma once
// The cycles of one maths library call at one argument, as the cost model derives them: what
// `t800emu costs --call NAME --arg X` prints (docs/cost-model.md, "One call's cycles").
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace t800emu::kernels {

struct LibraryRoutine {
  std::string_view name;       // the occam name: SIN, COS, DSIN, DCOS, ATAN, EXP, ...
  std::string_view precision;  // REAL32 or REAL64
};

// Every routine the library layer costs (inmos_maths.cpp, inmos_maths_real64.cpp).
std::span<const LibraryRoutine> costed_routines();

struct CallCost {
  LibraryRoutine routine;
  double value;          // the library's result (a REAL32 result widened)
  std::uint64_t cycles;  // from the caller's argument load to the result on the FPU stack
};

// `name` called on a variable of its precision at slot 0 of a fresh caller's workspace, in
// on-chip memory with the default error mode (the call as the case study's level 1 makes it).
// A REAL32 routine takes `arg` rounded to REAL32. No value if `name` is not a costed routine.
std::optional<CallCost> call_cost(std::string_view name, double arg);

}  // namespace t800emu::kernels
