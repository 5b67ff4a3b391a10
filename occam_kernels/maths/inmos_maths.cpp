#include "occam_kernels/maths/inmos_maths.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

// mathhdr.inc constants, by their bit patterns.
const Const<float> kSMax{std::bit_cast<float>(0x48490FDBu)};
const Const<float> kInvPi{std::bit_cast<float>(0x3EA2F983u)};
const Const<float> kNearlyPiBy2{std::bit_cast<float>(0x3FC907DBu)};
const Const<float> kZero{0.0f};
const Const<double> kDPi{std::bit_cast<double>(0x400921FB54442D18ull)};
const Const<double> kDPiBy2{std::bit_cast<double>(0x3FF921FB54442D18ull)};
const Const<double> kDInvPi{std::bit_cast<double>(0x3FD45F306DC9C883ull)};
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);
const float kInexactNaN = std::bit_cast<float>(0x7F800004u);

// Cody & Waite coefficients, sinfl.occ / cosfl.occ.
const Const<float> kR0{2.601903036E-6f}, kR1{-1.980741872E-4f}, kR2{8.333025139E-3f},
    kR3{-1.666665668E-1f};

// (N /\ one) = one: ldl N; ldc 1; and; eqc 1 — the truth value is left in A.
[[gnu::always_inline]] inline bool odd(Workspace& ws, const Int32& n) {
  n.load();
  ws.op(Instr::ldc, 1);
  ws.op(Instr::and_);
  ws.op(Instr::eqc, 1);
  return (n.value() & 1) == 1;
}

// The NaN/Inf branch of SIN and COS: IF ISNAN (X) RWork := X  TRUE RWork := undefined.NaN.
void non_finite(Workspace& ws, Real32& rwork, const Real32& x) { inmos_library::not_finite_result(ws, rwork, x, kUndefinedNaN); }

// The common part of SIN and COS once XWork is reduced: clamp or polynomial.
[[gnu::always_inline]] inline void primary_range(Workspace& ws, Real32& rwork, Real32& xwork, Real32& g) {
  // IF ABS(XWork) > Nearly.PiBy2 -- trap to ensure |result| <= 1
  const bool clamp = t800::greater(ws, abs(xwork), kNearlyPiBy2);
  ws.cj(!clamp);
  if (clamp) {
    const bool negative = t800::greater(ws, kZero, xwork);  // XWork < Zero
    ws.cj(!negative);
    if (negative) {
      t800::assign_constant(rwork, -1.0f);
      ws.op(Instr::j);
    } else {
      t800::assign_constant(rwork, 1.0f);
    }
    ws.op(Instr::j);
    return;
  }
  // VAL REAL32 G IS XWork * XWork :
  g = xwork * xwork;
  rwork = ((((((((kR0 * g) + kR1) * g) + kR2) * g) + kR3) * g) * xwork) + xwork;
}

// IF <odd> RWork := - RWork  TRUE SKIP (the test's cj is charged here).
[[gnu::always_inline]] inline void set_sign(Workspace& ws, Real32& rwork, bool is_odd) {
  ws.cj(!is_odd);
  if (is_odd) {
    rwork = -rwork;
    ws.op(Instr::j);
  }
}

Fp<float> sin_body(Workspace& caller, float X) {
  Frame f(caller, "SIN");
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), g(ws);
  Int32 n(ws);
  f.enter();
  Real32 x(ws, X);  // the parameter, above the saved Iptr

  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    non_finite(ws, rwork, x);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool too_large = t800::greater(ws, abs(x), kSMax);  // IF ABS(X) > SMax
  ws.cj(!too_large);
  if (too_large) {
    t800::assign_constant(rwork, kInexactNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // N := INT32 ROUND (X * InvPi)
  t800::round_to_int32(x * kInvPi, n);
  // XWork := REAL32 ROUND ((REAL64 X) - ((REAL64 ROUND N) * DPi))
  xwork = t800::round_to_real32(t800::to_real64(x) - t800::round_from_int32<double>(ws, n) * kDPi);
  primary_range(ws, rwork, xwork, g);
  set_sign(ws, rwork, odd(ws, n));  // IF (N /\ one) = one
  return f.leave(rwork);
}

Fp<float> cos_body(Workspace& caller, float X) {
  Frame f(caller, "COS");
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), g(ws);
  Int32 n(ws), odd_flag(ws);
  f.enter();
  Real32 x(ws, X);

  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    non_finite(ws, rwork, x);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  xwork = abs(x);  // XWork := ABS (X)
  const bool too_large = t800::greater(ws, xwork, kSMax);  // IF XWork > SMax
  ws.cj(!too_large);
  if (too_large) {
    t800::assign_constant(rwork, kInexactNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // N := INT32 ROUND (((REAL64 XWork) + DPiBy2) * DInvPi)
  t800::round_to_int32((t800::to_real64(xwork) + kDPiBy2) * kDInvPi, n);
  // XWork := REAL32 ROUND ((REAL64 XWork) - (DDIVBY2 (REAL64 ROUND ((N TIMES two) - one)) * DPi))
  n.load();
  ws.op(Instr::ldc, 2);
  ws.op_plus(Instr::prod_base, 1);  // prod: b + 4 with b = 1, the highest set bit of 2
  ws.op(Instr::adc, -1);
  Int32 two_n_minus_1(ws);  // the integer operand of REAL64 ROUND goes through memory
  two_n_minus_1.store(n.value() * 2 - 1);
  xwork = t800::round_to_real32(
      t800::to_real64(xwork) -
      t800::divide_by_2(t800::round_from_int32<double>(ws, two_n_minus_1)) * kDPi);
  // Odd := ((N /\ one) = one)
  odd_flag.store(odd(ws, n) ? 1 : 0);
  primary_range(ws, rwork, xwork, g);
  odd_flag.load();  // IF Odd
  set_sign(ws, rwork, odd_flag.value() != 0);
  return f.leave(rwork);
}

// An expression argument: ldlp tmp; fpstnlsn; ldl tmp (VAL REAL32 is passed in a word).
template <class F>
void pass_expression(Workspace& caller) {
  caller.op(Instr::ldlp, caller.size_words());
  caller.op(t800::FpTraits<F>::store);
  caller.op(Instr::ldl, caller.size_words());
}

}  // namespace

Fp<float> SIN_body(Workspace& caller, float x) { return sin_body(caller, x); }
Fp<float> COS_body(Workspace& caller, float x) { return cos_body(caller, x); }

Fp<float> SIN(Workspace& caller, const Real32& x) {
  caller.op(Instr::ldl, x.slot());
  return sin_body(caller, x.value());
}
Fp<float> COS(Workspace& caller, const Real32& x) {
  caller.op(Instr::ldl, x.slot());
  return cos_body(caller, x.value());
}
Fp<float> SIN(Workspace& caller, Fp<float> x) {
  pass_expression<float>(caller);
  return sin_body(caller, x.value());
}
Fp<float> COS(Workspace& caller, Fp<float> x) {
  pass_expression<float>(caller);
  return cos_body(caller, x.value());
}

}  // namespace t800emu::kernels
