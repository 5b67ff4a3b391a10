#pragma once
// REAL64OP, the compiler library's integer IEEE double-precision Add, Sub, Mul and Div, round to
// nearest (KRoC modules/inmoslibs/libsrc/forall/r64op.occ, "TA compiler library, V1.3 27/06/90",
// the 32-bit code, lines 35-547), with the RealIMul (forall/rimul.occ V1.2) and RealIDiv
// (ridiv.occ, real_idiv.hpp) it calls. occ21 never compiles it inline on a T800
// (tools/occ21/be/gen2.c, is_inline = falseval): the maths routines that call it on a T800
// (DTAN, DATAN, DPOWER ...) run this integer code, charged along the branch the operands' bits take.
#include "emulator/t800/costed.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::kernels::inmos_library {

// realvals.inc: Add, Sub, Mul, Div.
enum class Real64Op : int { add = 0, sub = 1, mul = 2, div = 3 };

// REAL64OP (X, Op, Y): charged from the call (the caller has loaded its parameters: ldlp Y;
// ldc Op; ldlp X, VAL REAL64 by reference) to the result on the FPU stack (ldlp Result;
// fpldnldb; ajw; ret). The value is the routine's, word by word: IEEE round to nearest for
// finite operands; the NaNs and infinities r64op.occ defines for the others.
t800::Fp<double> real64_op(t800::Workspace& ws, double x, Real64Op op, double y);

}  // namespace t800emu::kernels::inmos_library
