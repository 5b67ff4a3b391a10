// REAL32 SINH, COSH and TANH of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/
// maths/hyperfl.occ, "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 12 and
// 13), transliterated into costed arithmetic, with the file's local exp (EXP's reduction and
// rational form without EXP's guards) and SCALEB (inmos_real32_support.cpp).
#include <bit>
#include <cmath>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

const Const<float> kZero{0.0f}, kOne{1.0f}, kTwo{2.0f};
const float kRInf = std::bit_cast<float>(0x7F800000u);
const Const<double> kDLn2{std::bit_cast<double>(0x3FE62E42FEFA39EFull)};
// hyperfl.occ, file level
const Const<float> kXMax{std::bit_cast<float>(0x42B2CCCDu)};    // 89.4
const Const<float> kXBig{std::bit_cast<float>(0x41051EB8u)};    // 8.32
const Const<float> kVBy2M1{std::bit_cast<float>(0x37680897u)};  // 1.383e-5
const Const<float> kLnV{std::bit_cast<float>(0x3F317300u)};     // 0.693161
// exp
const Const<float> kInvLn2{std::bit_cast<float>(0x3FB8AA3Bu)};
const Const<float> kA0{4.1602886268E-3f}, kA1{2.4999999950E-1f}, kB0{0.5f}, kB1{4.9987178778E-2f};
// SINH
const Const<float> kSP1{-1.90333399E-1f}, kSP0{-7.13793159f}, kSQ0{-4.28277109E+1f};
// TANH
const Const<float> kTXMax{std::bit_cast<float>(0x41051592u)};   // 8.3178
const Const<float> kLn3By2{std::bit_cast<float>(0x3F0C9F54u)};  // 0.5493
const Const<float> kTP1{-3.831010665E-3f}, kTP0{-8.237728127E-1f}, kTQ0{2.471319654f};

// REAL32 FUNCTION exp (VAL REAL32 X), local to hyperfl.occ; X passed already.
Fp<float> local_exp(Workspace& caller, float X) {
  Frame f(caller, "hyperfl.exp", inmos_library::kNearCallOffset);
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), z(ws), gpz(ws);
  Int32 n(ws);
  f.enter();
  Real32 x(ws, X);
  t800::round_to_int32(x * kInvLn2, n);  // N := INT ROUND (X * InvLn2)
  xwork = t800::round_to_real32(t800::to_real64(x) - t800::round_from_int32<double>(ws, n) * kDLn2);
  z = xwork * xwork;
  gpz = xwork * ((z * kA0) + kA1);
  rwork = inmos_library::scaleb(ws, kB0 + (gpz / ((kB0 + (z * kB1)) - gpz)), n, 1);
  return f.leave(rwork);
}

Fp<float> exp_of(Workspace& ws, Fp<float> e) {
  inmos_library::pass_word(ws, e);
  return local_exp(ws, e.value());
}
Fp<float> exp_of(Workspace& ws, const Real32& v) {
  ws.op(Instr::ldl, v.slot());
  return local_exp(ws, v.value());
}

// IF X < Zero (or X > Zero, `test_positive`): cj, the two assignments; true if the first.
bool sign_test(Workspace& ws, const Real32& x, bool test_positive) {
  const bool t = test_positive ? t800::greater(ws, x, kZero) : t800::greater(ws, kZero, x);
  ws.cj(!t);
  return t;
}

Fp<float> sinh_body(Workspace& caller, float X) {
  Frame f(caller, "SINH");
  Workspace& ws = f.ws;
  Real32 result(ws), xwork(ws), ex(ws), g(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X): Result := X
  ws.cj(!nf);
  if (nf) {
    result = x;
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL REAL32 XWork IS ABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);
  ws.cj(!huge);
  if (huge) {
    const bool neg = sign_test(ws, x, false);
    t800::assign_constant(result, neg ? -kRInf : kRInf);  // MINUSX (RInf) is a constant
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool big = t800::greater(ws, xwork, kXBig);
  ws.cj(!big);
  if (big) {
    ex = exp_of(ws, xwork - kLnV);  // VAL EX IS exp (XWork - LnV)
    const bool neg = sign_test(ws, x, false);
    if (neg) result = -(ex + (ex * kVBy2M1));
    else result = ex + (ex * kVBy2M1);
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  // XWork >= One: NOT (One > XWork): fpgt; eqc 0
  const bool below_one = t800::greater(ws, kOne, xwork);
  ws.op(Instr::eqc, 0);
  ws.cj(below_one);
  if (!below_one) {
    ex = exp_of(ws, xwork);  // VAL EX IS exp (XWork)
    const bool neg = sign_test(ws, x, false);
    if (neg) result = -t800::divide_by_2(ex - (kOne / ex));
    else result = t800::divide_by_2(ex - (kOne / ex));
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  g = x * x;  // VAL REAL32 G IS X * X
  result = x + (x * (g * (((kSP1 * g) + kSP0) / (g + kSQ0))));
  return f.leave(result);
}

Fp<float> cosh_body(Workspace& caller, float X) {
  Frame f(caller, "COSH");
  Workspace& ws = f.ws;
  Real32 result(ws), xwork(ws), ex(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    inmos_library::not_finite_result(ws, result, x, kRInf);
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL XWork IS ABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);
  ws.cj(!huge);
  if (huge) {
    t800::assign_constant(result, kRInf);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool big = t800::greater(ws, xwork, kXBig);
  ws.cj(!big);
  if (big) {
    ex = exp_of(ws, xwork - kLnV);
    result = ex + (ex * kVBy2M1);
    ws.op(Instr::j);
    return f.leave(result);
  }
  ex = exp_of(ws, xwork);  // VAL EX IS exp (XWork)
  result = t800::divide_by_2(ex + (kOne / ex));
  return f.leave(result);
}

Fp<float> tanh_body(Workspace& caller, float X) {
  Frame f(caller, "TANH");
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), g(ws);
  Int32 order(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    const int o = inmos_library::compare_with_zero_case(ws, order, x);  // order := IEEECOMPARE (X, Zero); CASE order
    if (o == 2) {
      rwork = x;
    } else {
      t800::assign_constant(rwork, o < 0 ? -1.0f : 1.0f);
      ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  xwork = abs(x);  // VAL REAL32 XWork IS ABS (X)
  const bool saturated = t800::greater(ws, xwork, kTXMax);
  ws.cj(!saturated);
  if (saturated) {
    const bool pos = sign_test(ws, x, true);  // IF X > Zero
    t800::assign_constant(rwork, pos ? 1.0f : -1.0f);
    if (pos) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool mid = t800::greater(ws, xwork, kLn3By2);
  ws.cj(!mid);
  if (mid) {
    const bool pos = sign_test(ws, x, true);
    // exp (MULBY2 (XWork)) first: a function call is evaluated before its operands' expression
    const Fp<float> e = exp_of(ws, inmos_library::multiply_by_2(load(xwork)));
    if (pos) rwork = kOne - (kTwo / (kOne + e));  // One - (Two/(One + exp (MULBY2 (XWork))))
    else rwork = (kTwo / (kOne + e)) - kOne;
    if (pos) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  g = xwork * xwork;  // VAL REAL32 G IS XWork * XWork
  rwork = x + (((((kTP1 * g) + kTP0) * g) / (g + kTQ0)) * x);
  return f.leave(rwork);
}

}  // namespace

Fp<float> SINH_body(Workspace& caller, float x) { return sinh_body(caller, x); }
Fp<float> COSH_body(Workspace& caller, float x) { return cosh_body(caller, x); }
Fp<float> TANH_body(Workspace& caller, float x) { return tanh_body(caller, x); }

}  // namespace t800emu::kernels
