// REAL32 EXP, ALOG and ALOG10 of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/
// maths/expfl.occ, alogfl.occ, "Floating point maths library, V1.1 27/03/90"; Cody & Waite
// ch. 5 and 6), transliterated into costed arithmetic. EXP reduces by N ln 2 in REAL64 and
// scales with SCALEB; ALOG splits off the exponent with FLOATING.UNPACK (both
// inmos_real32_support.cpp).
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

const Const<float> kZero{0.0f}, kHalf{0.5f};
const float kRInf = std::bit_cast<float>(0x7F800000u);
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);
const Const<double> kDLn2{std::bit_cast<double>(0x3FE62E42FEFA39EFull)};
// expfl.occ
const Const<float> kXMax{std::bit_cast<float>(0x42B17218u)};  // 88.72...
const Const<float> kXMin{std::bit_cast<float>(0x42CE8ED1u)};  // 103.27...
const Const<float> kInvLn2{std::bit_cast<float>(0x3FB8AA3Bu)};
const Const<float> kA0{4.1602886268E-3f}, kA1{2.4999999950E-1f}, kB0{0.5f}, kB1{4.9987178778E-2f};
// alogfl.occ
const Const<float> kC0{std::bit_cast<float>(0x3F3504F3u)};  // SQRT (0.5)
const Const<float> kLA0{-5.527074855E-1f}, kLB0{-6.632718214f};
const Const<float> kLogE{std::bit_cast<float>(0x3EDE5BD9u)};

Fp<float> exp_body(Workspace& caller, float X) {
  Frame f(caller, "EXP");
  Workspace& ws = f.ws;
  Real32 rwork(ws), posx(ws), xwork(ws), z(ws), gpz(ws);
  Int32 order(ws), n(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    const int o = inmos_library::compare_with_zero_case(ws, order, x);  // order := IEEECOMPARE (X, Zero); CASE order
    if (o == 2) {
      rwork = x;
    } else {
      t800::assign_constant(rwork, o < 0 ? 0.0f : kRInf);  // underflow to Zero, or RInf
      ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  posx = abs(x);  // VAL PosX IS ABS (X)
  const bool over = t800::greater(ws, x, kXMax);  // X > XMax
  ws.cj(!over);
  if (over) {
    t800::assign_constant(rwork, kRInf);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool under = t800::greater(ws, posx, kXMin);  // PosX > XMin
  ws.cj(!under);
  if (under) {
    t800::assign_constant(rwork, 0.0f);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // N := INT32 ROUND (X * InvLn2)
  t800::round_to_int32(x * kInvLn2, n);
  // XWork := REAL32 ROUND ((REAL64 X) - ((REAL64 ROUND N) * DLn2))
  xwork = t800::round_to_real32(t800::to_real64(x) - t800::round_from_int32<double>(ws, n) * kDLn2);
  z = xwork * xwork;            // VAL Z IS XWork * XWork
  gpz = xwork * ((z * kA0) + kA1);  // VAL GPZ IS XWork * ((Z * A0) + A1)
  // RWork := SCALEB (B0 + (GPZ / ((B0 + (Z * B1)) - GPZ)), (INT N) + 1)
  rwork = inmos_library::scaleb(ws, kB0 + (gpz / ((kB0 + (z * kB1)) - gpz)), n, 1);
  return f.leave(rwork);
}

Fp<float> alog_body(Workspace& caller, float X, std::int64_t call_offset = inmos_library::kLibraryCallOffset) {
  Frame f(caller, "ALOG", call_offset);
  Workspace& ws = f.ws;
  Real32 rwork(ws), xwork(ws), z(ws), znum(ws), zden(ws), w(ws);
  Int32 n(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    inmos_library::not_finite_result(ws, rwork, x, kUndefinedNaN);  // +Inf or -Inf
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // (X <= Zero): NOT (X > Zero): fpgt; eqc 0
  const bool positive = t800::greater(ws, x, kZero);
  ws.op(Instr::eqc, 0);
  ws.cj(positive);
  if (!positive) {
    t800::assign_constant(rwork, kUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  inmos_library::floating_unpack(ws, x, n, xwork);  // N, XWork := FLOATING.UNPACK (X)
  xwork = t800::divide_by_2(load(xwork));           // XWork := DIVBY2 (XWork)
  const bool above = t800::greater(ws, xwork, kC0);  // IF XWork > C0
  ws.cj(!above);
  if (above) {
    z = ((xwork - kHalf) - kHalf) / ((xwork * kHalf) + kHalf);
    n.load();  // N := N + 1
    ws.op(Instr::adc, 1);
    n.store(n.value() + 1);
    ws.op(Instr::j);
  } else {
    znum = xwork - kHalf;          // VAL ZNum IS XWork - Half
    zden = (znum * kHalf) + kHalf;  // VAL ZDen IS (ZNum * Half) + Half
    z = znum / zden;
  }
  w = z * z;  // VAL W IS Z * Z
  rwork = z + (z * ((w * kLA0) / (w + kLB0)));
  n.load();  // IF N = 0
  ws.op(Instr::eqc, 0);
  const bool zero_n = n.value() == 0;
  ws.cj(!zero_n);
  if (zero_n) {
    ws.op(Instr::j);  // SKIP
  } else {
    // RWork := REAL32 ROUND ((REAL64 RWork) + ((REAL64 ROUND N) * DLn2))
    rwork = t800::round_to_real32(t800::to_real64(rwork) + t800::round_from_int32<double>(ws, n) * kDLn2);
  }
  return f.leave(rwork);
}

Fp<float> alog10_body(Workspace& caller, float X) {
  Frame f(caller, "ALOG10");
  Workspace& ws = f.ws;
  Real32 nlog(ws);
  f.enter();
  Real32 x(ws, X);
  ws.op(Instr::ldl, x.slot());  // NLog := ALOG (X): ldl X; call (the same file)
  nlog = alog_body(ws, X, inmos_library::kNearCallOffset);
  load(nlog);  // IF ISNAN (NLog)
  ws.op(Instr::fpnan);
  const bool nan = std::isnan(nlog.value());
  ws.cj(!nan);
  if (nan) {
    ws.op(Instr::j);  // SKIP
  } else {
    nlog = nlog * kLogE;
  }
  return f.leave(nlog);
}

}  // namespace

Fp<float> EXP_body(Workspace& caller, float x) { return exp_body(caller, x); }
Fp<float> ALOG_body(Workspace& caller, float x) { return alog_body(caller, x); }
Fp<float> ALOG10_body(Workspace& caller, float x) { return alog10_body(caller, x); }

}  // namespace t800emu::kernels
