#pragma once
// What the REAL32 maths routines beyond SIN/COS call (tan/atan, asin/acos, exp/log, the
// hyperbolic functions): the compiler-library routines of KRoC modules/inmoslibs/libsrc/forall
// that occ21 never inlines on a T800 (tools/occ21/be/gen2.c: SCALEB, FLOATING.UNPACK,
// IEEECOMPARE are `falseval`), transliterated along the branches the maths routines reach, and
// the short inline FPU sequences of the predefined SQRT, MULBY2 and x = y.
#include <cstdint>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// a = b, leaving the truth value in A: both pushed, fpeq.
template <t800::detail::CostedValue A, t800::detail::CostedValue B>
bool equal(t800::Workspace& ws, const A& a, const B& b) {
  const auto oa = a.operand();
  const auto ob = b.operand();
  ws.charge(oa.push + ob.push + t800::Cost::of(t800::Instr::fpeq));
  return oa.value == ob.value;
}

// SQRT (x) on the stack: fpusqrtfirst, two fpusqrtstep, fpusqrtlast (REAL32; the sequence the
// occam interpreter charges for SQRT, emulator/occam2run/expression.cpp).
t800::Fp<float> square_root(t800::Fp<float> x);
// MULBY2 (x): fpumulby2.
t800::Fp<float> multiply_by_2(t800::Fp<float> x);

// A VAL REAL32 argument that is an expression: stored to a temporary of the caller, then passed
// in a word (ldlp t; fpstnlsn; ldl t).
void pass_word(t800::Workspace& caller, const t800::Fp<float>& x);

// IEEECOMPARE (X, Zero) (forall/ie32comp.occ V1.1), X a REAL32 parameter or local of `ws`:
// -1 less, 0 equal, 1 greater, 2 unordered. Calls REAL32GT and REAL32EQ, the T8 versions
// (forall/r32gt.occ, r32eq.occ V1.3: ASM fpgt / fpeq).
int ieee_compare_with_zero(t800::Workspace& ws, const t800::Real32& x);

// The opening of a routine whose X is not finite: IF ISNAN (X) -> result := X (the NaN passed
// on), TRUE -> result := `infinite` (X an infinity). X a REAL32 parameter of `ws`.
void not_finite_result(t800::Workspace& ws, t800::Real32& result, const t800::Real32& x, float infinite);

// order := IEEECOMPARE (X, Zero), then `CASE order` over -1, 1, 2 in turn (`ldl order; eqc k;
// cj`): the order, stored in `order`.
int compare_with_zero_case(t800::Workspace& ws, t800::Int32& order, const t800::Real32& x);

// SCALEB (Y, n) (forall/rscaleb.occ V1.1, 32-bit): Y an expression on the FPU stack, n the INT
// variable `n_word` plus `n_add` (EXP passes (INT N) + 1). The result is on the FPU stack.
t800::Fp<float> scaleb(t800::Workspace& ws, t800::Fp<float> y, const t800::Int32& n_word, std::int32_t n_add);
// The same once Y and n are passed (`ldl n; ldl Y`): SCALEB's code from the call on, as occ21-asm
// prints it for rscaleb.occ (the WHILE test `ldl m; cj`, the constants through a constptr
// local), every branch (n above 126 or below -126 loops).
t800::Fp<float> scaleb_body(t800::Workspace& caller, float y, std::int32_t n);

// n, X := FLOATING.UNPACK (Y) (forall/rfunpack.occ V1.3, 32-bit) for Y > 0 finite, Y a
// REAL32 parameter of `ws`: stores n and X (X = Y / 2^n, in [1, 2)).
void floating_unpack(t800::Workspace& ws, const t800::Real32& y, t800::Int32& n, t800::Real32& x);

}  // namespace t800emu::kernels::inmos_library
