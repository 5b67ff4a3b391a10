// REAL32 TAN of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/maths/tanfl.occ,
// "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 9), transliterated into
// costed arithmetic: N = ROUND (X * 2/pi), the reduction in REAL64, a rational form
// XNum / XDen, and the division by REAL32OP (lines 79, 83), the integer IEEE32OP on a T800
// (ieee32_op.cpp).
#include <bit>
#include <cmath>

#include "occam_kernels/maths/ieee32_op.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;
using inmos_library::Ieee32Operation;

namespace {

// mathhdr.inc and tanfl.occ constants.
const Const<float> kZero{0.0f}, kOne{1.0f};
const Const<float> kTMax{std::bit_cast<float>(0x47C90FDBu)};
const Const<float> kTwoOverPi{std::bit_cast<float>(0x3F22F983u)};
const Const<double> kDPiBy2{std::bit_cast<double>(0x3FF921FB54442D18ull)};
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);
const float kUnstableNaN = std::bit_cast<float>(0x7F800008u);
const float kInexactNaN = std::bit_cast<float>(0x7F800004u);
const Const<float> kP1{-9.58017723E-2f}, kQ2{9.71685835E-3f}, kQ1{-4.29135777E-1f};

Fp<float> tan_body(Workspace& caller, float X) {
  Frame f(caller, "TAN");
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), xnum(ws), xden(ws), g(ws);
  Int32 even(ws), n(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    inmos_library::not_finite_result(ws, rwork, x, kUndefinedNaN);  // NaN transmitted, Inf undefined
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool too_large = t800::greater(ws, abs(x), kTMax);  // ABS(X) > TMax
  ws.cj(!too_large);
  if (too_large) {
    t800::assign_constant(rwork, kInexactNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // N := INT32 ROUND (X * TwoOverPi)
  t800::round_to_int32(x * kTwoOverPi, n);
  // XWork := REAL32 ROUND ((REAL64 X) - ((REAL64 ROUND N) * DPiBy2))
  xwork = t800::round_to_real32(t800::to_real64(x) - t800::round_from_int32<double>(ws, n) * kDPiBy2);
  // Even := ((N /\ one) = 0(INT32)): ldc 1; ldl N; and; eqc 0; stl Even (occ21-asm)
  ws.op(Instr::ldc, 1);
  n.load();
  ws.op(Instr::and_);
  ws.op(Instr::eqc, 0);
  even.store((n.value() & 1) == 0 ? 1 : 0);
  g = xwork * xwork;                         // VAL REAL32 G IS XWork * XWork
  xnum = ((kP1 * g) * xwork) + xwork;        // XNum := ((P1*G) * XWork) + XWork
  xden = (((kQ2 * g) + kQ1) * g) + kOne;     // XDen := (((Q2 * G) + Q1) * G) + One
  even.load();  // IF Even
  ws.cj(even.value() == 0);
  if (even.value() != 0) {
    rwork = inmos_library::real32_op(ws, xnum, Ieee32Operation::div, xden);  // REAL32OP (XNum, Div, XDen)
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool zero = inmos_library::equal(ws, xnum, kZero);  // XNum = Zero
  ws.cj(!zero);
  if (zero) {
    t800::assign_constant(rwork, kUnstableNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // RWork := - REAL32OP (XDen, Div, XNum): the result on the stack, then fpldzero; fprev;
  // fpsub (occ21-asm; the costed unary minus charges fpldzero and fpsub)
  const Fp<float> q = inmos_library::real32_op(ws, xden, Ieee32Operation::div, xnum);
  const Fp<float> minus_q = -q;
  ws.op(Instr::fprev);
  rwork = minus_q;
  return f.leave(rwork);
}

}  // namespace

Fp<float> TAN_body(Workspace& caller, float x) { return tan_body(caller, x); }

}  // namespace t800emu::kernels
