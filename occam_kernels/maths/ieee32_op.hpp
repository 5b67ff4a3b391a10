#pragma once
// IEEE32OP, the integer IEEE 754 single-length arithmetic of the INMOS compiler library (KRoC
// modules/inmoslibs/libsrc/forall/ie32op.occ, "TA compiler library, V1.3 06/04/90", lines
// 40-424), and REAL32OP, its round-to-nearest front (forall/r32op.occ V1.0, lines 52-62). On a
// T800 occ21 never compiles REAL32OP inline (tools/occ21/be/gen2.c: `falseval`), so the maths
// routines that call it (TAN, ATAN2, POWER) run this integer code, not the FPU.
#include <cstdint>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// ie32op.occ / realvals.inc: the operation codes and round modes.
enum class Ieee32Operation : std::int32_t { add = 0, sub = 1, mul = 2, div = 3 };
enum class RoundMode : std::int32_t { zero = 0, nearest = 1, plus = 2, minus = 3 };

struct Ieee32Result {
  bool error;            // an operand infinite or NaN, an invalid operation, division by zero, overflow
  std::uint32_t result;  // the REAL32's bit pattern (the NaNs are nan32.inc's, bit for bit)
};

// Error, Result := IEEE32OP (X, RoundMode, Op, Y), X and Y given by their bit patterns, once
// the caller has passed them: from the `call` to the `ret`, the branch charged the one the
// operands' words take, the instructions those occ21-asm shows for ie32op.occ. Error is left
// in A, Result in B. A RoundMode or Op out of range is occam's CAUSEERROR: std::invalid_argument.
Ieee32Result ieee32_op(t800::Workspace& ws, std::uint32_t x, RoundMode mode, Ieee32Operation op, std::uint32_t y);

// REAL32OP (X, Op, Y) once the caller has loaded its arguments (ldl Y; ldc Op; ldl X): its
// call, its own frame, the call of IEEE32OP with RN and the result onto the FPU stack.
t800::Fp<float> real32_op_body(t800::Workspace& caller, float x, Ieee32Operation op, float y);

// REAL32OP (X, Op, Y) of two REAL32 variables of `caller` (a local or a VAL parameter in a
// word): ldl Y; ldc Op; ldl X, then the call.
t800::Fp<float> real32_op(t800::Workspace& caller, const t800::Real32& x, Ieee32Operation op, const t800::Real32& y);

}  // namespace t800emu::kernels::inmos_library
