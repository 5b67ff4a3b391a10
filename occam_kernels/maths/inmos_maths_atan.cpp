// REAL32 ATAN of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/maths/atanfl.occ,
// "Floating point maths library, V1.2 10/04/91"; Cody & Waite ch. 11), transliterated into
// costed arithmetic: the nested ReducedATan, the guards in source order, IEEECOMPARE for an
// infinite or NaN argument (inmos_real32_support.cpp). ATAN2 (the same file, lines 150-184)
// divides with REAL32OP (ieee32_op.cpp) and calls ATAN beside it.
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/ieee32_op.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

// mathhdr.inc and atanfl.occ constants, by their bit patterns where the source gives them so.
const Const<float> kZero{0.0f}, kHalf{0.5f}, kOne{1.0f};
const Const<float> kPiBy2{std::bit_cast<float>(0x3FC90FDBu)};
const Const<float> kPiBy2Err{std::bit_cast<float>(0xB33BBD2Eu)};
const Const<float> kXMax{std::bit_cast<float>(0x4B800000u)};
const Const<float> kTwoSubR3{std::bit_cast<float>(0x3E8930A3u)};  // 2 - sqrt(3)
const Const<float> kPiBy6{std::bit_cast<float>(0x3F060A92u)};
const Const<float> kA{7.320508076E-1f}, kR3{1.732050808f};
const Const<float> kP1{-5.090958253E-2f}, kP0{-4.708325141E-1f}, kQ0{1.412500740f};

// REAL32 FUNCTION ReducedATan (VAL REAL32 X), nested in ATAN: called with X already passed.
Fp<float> reduced_atan(Workspace& caller, float X) {
  Frame f(caller, "ATAN.ReducedATan", inmos_library::kNearCallOffset);
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), g(ws);
  Int32 reduced(ws);
  f.enter();
  Real32 x(ws, X);
  const bool big = t800::greater(ws, x, kTwoSubR3);  // IF X > TwoSubR3
  ws.cj(!big);
  if (big) {
    ws.op(Instr::ldc, 1);  // Reduced := TRUE
    reduced.store(1);
    xwork = ((((kA * x) - kHalf) - kHalf) + x) / (kR3 + x);
    ws.op(Instr::j);
  } else {
    ws.op(Instr::ldc, 0);  // Reduced := FALSE
    reduced.store(0);
    xwork = x;
  }
  g = xwork * xwork;  // VAL G IS XWork * XWork
  rwork = (((((kP1 * g) + kP0) * g) / (g + kQ0)) * xwork) + xwork;
  reduced.load();  // IF Reduced
  ws.cj(!big);
  if (big) {
    rwork = rwork + kPiBy6;
    ws.op(Instr::j);
  }
  return f.leave(rwork);
}

// ReducedATan (e) of an expression: e to a temporary, passed in a word.
Fp<float> reduced_atan_of(Workspace& ws, Fp<float> e) {
  inmos_library::pass_word(ws, e);
  return reduced_atan(ws, e.value());
}

// ReducedATan (XWork) of a variable: ldl XWork.
Fp<float> reduced_atan_of(Workspace& ws, const Real32& v) {
  ws.op(Instr::ldl, v.slot());
  return reduced_atan(ws, v.value());
}

// IF X < Zero  Result := negative  TRUE Result := positive, for two constants.
void by_sign(Workspace& ws, Real32& result, const Real32& x, float negative, float positive) {
  const bool neg = t800::greater(ws, kZero, x);
  ws.cj(!neg);
  t800::assign_constant(result, neg ? negative : positive);
  if (neg) ws.op(Instr::j);
}

// `offset`: ATAN's call from ATAN2, in the same source file, is a near call.
Fp<float> atan_body(Workspace& caller, float X, std::int64_t offset = inmos_library::kLibraryCallOffset) {
  Frame f(caller, "ATAN", offset);
  Workspace& ws = f.ws;
  Real32 result(ws), xwork(ws);
  Int32 order(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    const int o = inmos_library::compare_with_zero_case(ws, order, x);  // order := IEEECOMPARE (X, Zero); CASE order
    if (o == 2) {
      result = x;  // transmit NaN
    } else {
      t800::assign_constant(result, o < 0 ? -kPiBy2.value() : kPiBy2.value());
      ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL XWork IS ABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);
  ws.cj(!huge);
  if (huge) {
    by_sign(ws, result, x, -kPiBy2.value(), kPiBy2.value());
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool above_one = t800::greater(ws, xwork, kOne);
  ws.cj(!above_one);
  if (above_one) {
    const bool neg = t800::greater(ws, kZero, x);  // IF X < Zero
    ws.cj(!neg);
    if (neg) {
      // Result := (ReducedATan (One/XWork) - PiBy2.err) - PiBy2
      result = (reduced_atan_of(ws, kOne / xwork) - kPiBy2Err) - kPiBy2;
      ws.op(Instr::j);
    } else {
      // Result := PiBy2 + (PiBy2.err - ReducedATan (One/XWork))
      const Fp<float> r = reduced_atan_of(ws, kOne / xwork);
      result = kPiBy2 + (kPiBy2Err - r);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool neg = t800::greater(ws, kZero, x);  // X < Zero
  ws.cj(!neg);
  if (neg) {
    result = -reduced_atan_of(ws, xwork);
    ws.op(Instr::j);
  } else {
    result = reduced_atan_of(ws, xwork);
  }
  return f.leave(result);
}

// ATAN (e) from ATAN2: e (REAL32OP's quotient) to a temporary, passed in a word, a near call.
Fp<float> atan_of(Workspace& ws, Fp<float> e) {
  inmos_library::pass_word(ws, e);
  return atan_body(ws, e.value(), inmos_library::kNearCallOffset);
}

const Const<float> kPi{std::bit_cast<float>(0x40490FDBu)};
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);

// REAL32 FUNCTION ATAN2 (VAL REAL32 U, V): atan (V / U) in the quadrant of (U, V) (atanfl.occ
// V1.2, lines 150-184), U in A and V in B at the call.
Fp<float> atan2_body(Workspace& caller, float U, float V) {
  using inmos_library::Ieee32Operation;
  Frame f(caller, "ATAN2");
  Workspace& ws = f.ws;
  Real32 result(ws);
  Int32 u_order(ws), v_order(ws);
  f.enter();
  Real32 u(ws, U), v(ws, V);
  // VAL U.compared.with.zero IS IEEECOMPARE (U, Zero), and V's: each evaluated once, stored
  const int uo = inmos_library::ieee_compare_with_zero(ws, u);
  u_order.store(uo);
  const int vo = inmos_library::ieee_compare_with_zero(ws, v);
  v_order.store(vo);
  // (U.compared.with.zero = is.nan) OR (V.compared.with.zero = is.nan): occ21-asm: ldc 2;
  // ldl Uc; diff; cj to the branch; ldl Vc; eqc 2; cj past it
  ws.op(Instr::ldc, 2);
  u_order.load();
  ws.op(Instr::diff);
  ws.cj(uo == 2);
  if (uo != 2) {
    v_order.load();
    ws.op(Instr::eqc, 2);
    ws.cj(vo != 2);
  }
  if (uo == 2 || vo == 2) {
    result = inmos_library::real32_op(ws, u, Ieee32Operation::add, v);  // the NaNs' precedence rule
    ws.op(Instr::j);
    return f.leave(result);
  }
  // NOTFINITE (U) AND NOTFINITE (V)
  const bool u_inf = t800::not_finite(u);
  ws.cj(!u_inf);
  bool both = false;
  if (u_inf) {
    both = t800::not_finite(v);
    ws.cj(!both);
  }
  if (both) {
    t800::assign_constant(result, kUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  u_order.load();  // U.compared.with.zero = equal.to
  ws.op(Instr::eqc, 0);
  ws.cj(uo != 0);
  if (uo == 0) {
    v_order.load();  // IF V.compared.with.zero = equal.to
    ws.op(Instr::eqc, 0);
    ws.cj(vo != 0);
    if (vo == 0) {
      t800::assign_constant(result, kUndefinedNaN);
      ws.op(Instr::j);
    } else {
      v_order.load();  // V.compared.with.zero = greater.than
      ws.op(Instr::eqc, 1);
      ws.cj(vo != 1);
      t800::assign_constant(result, vo == 1 ? kPiBy2.value() : -kPiBy2.value());
      if (vo == 1) ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  u_order.load();  // U.compared.with.zero = greater.than: ATAN (REAL32OP (V, Div, U))
  ws.op(Instr::eqc, 1);
  ws.cj(uo != 1);
  if (uo == 1) {
    result = atan_of(ws, inmos_library::real32_op(ws, v, Ieee32Operation::div, u));
    ws.op(Instr::j);
    return f.leave(result);
  }
  v_order.load();  // V.compared.with.zero = less.than: ATAN (REAL32OP (V, Div, U)) - Pi
  ws.op(Instr::eqc, -1);
  ws.cj(vo != -1);
  if (vo == -1) {
    result = atan_of(ws, inmos_library::real32_op(ws, v, Ieee32Operation::div, u)) - kPi;
    ws.op(Instr::j);
    return f.leave(result);
  }
  result = kPi + atan_of(ws, inmos_library::real32_op(ws, v, Ieee32Operation::div, u));  // TRUE
  return f.leave(result);
}

}  // namespace

Fp<float> ATAN_body(Workspace& caller, float x) { return atan_body(caller, x); }
Fp<float> ATAN2_body(Workspace& caller, float u, float v) { return atan2_body(caller, u, v); }

}  // namespace t800emu::kernels
