// REAL32 POWER of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/maths/powfl.occ,
// "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 7, simplified), transliterated
// into costed arithmetic: the special cases in source order (IEEECOMPARE against Zero and One,
// NaNs through REAL32OP (Base.r, Add, Expn.r), ieee32_op.cpp), then ln Base.r in REAL64 with
// DFLOATING.UNPACK (inmos_real64_support.cpp) and DDIVBY2, times Expn.r, and the REAL32 exp
// kernel of expfl.occ with SCALEB.
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/ieee32_op.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

// mathhdr.inc
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);
const float kUnstableNaN = std::bit_cast<float>(0x7F800008u);
const float kRInf = std::bit_cast<float>(0x7F800000u);
const Const<double> kDLn2{std::bit_cast<double>(0x3FE62E42FEFA39EFull)};
// powfl.occ:43-46, 123-130, 172-175
const Const<double> kDInvLn2{std::bit_cast<double>(0x3FF71547652B82FEull)};
const Const<double> kMaxLog{88.72}, kMinLog{-104.0};
const Const<double> kC0{std::bit_cast<double>(0x3FE6A09E667F3BCDull)};  // SQRT (0.5)
const Const<double> kA2{-7.8956112887491257267E-1}, kA1{1.6383943563021534222E+1}, kA0{-6.4124943423745581147E+1};
const Const<double> kB2{-3.5667977739034646171E+1}, kB1{3.1203222091924532844E+2}, kB0{-7.6949932108494879777E+2};
const Const<double> kDHalf{0.5};
const Const<float> kEA0{4.1602886268E-3f}, kEA1{2.4999999950E-1f}, kEB0{0.5f}, kEB1{4.9987178778E-2f};

constexpr int kLess = -1, kEqual = 0, kGreater = 1, kNaN = 2;  // mathhdr.inc

// `ldl v; eqc k; cj`: a CASE-like test of a stored order, true when it is k.
bool order_is(Workspace& ws, const Int32& v, int k) {
  v.load();
  ws.op(Instr::eqc, k);
  ws.cj(v.value() != k);
  return v.value() == k;
}

Fp<float> power_body(Workspace& caller, float base_value, float expn_value) {
  Frame f(caller, "POWER");
  Workspace& ws = f.ws;
  // in the order of the declarations (powfl.occ:39-178); the two RealN share a slot
  Real32 result(ws);
  Int32 expn_not_finite(ws), base_zero(ws), expn_zero(ws), base_one(ws), expn_one(ws);
  Real64 xwork(ws), rwork(ws);
  Int32 n1(ws);
  Real64 z(ws), znum(ws), w(ws), real_n(ws);
  Int32 n(ws);
  Real32 xwork32(ws), z32(ws), gpz(ws);
  Real64 base64(ws);  // the temporary of DFLOATING.UNPACK's argument REAL64 Base.r
  f.enter();
  Real32 base(ws, base_value), expn(ws, expn_value);  // the parameters, Base.r in A at the call

  // VAL BOOL ExpnNotFinite IS NOTFINITE (Expn.r), and the four IEEECOMPAREs: each evaluated once
  // and stored (occ21-asm: fpnotfinite; stl, then call; stl for each)
  expn_not_finite.store(t800::not_finite(expn) ? 1 : 0);
  base_zero.store(inmos_library::ieee_compare(ws, base, 0.0f));
  expn_zero.store(inmos_library::ieee_compare(ws, expn, 0.0f));
  base_one.store(inmos_library::ieee_compare(ws, base, 1.0f));
  expn_one.store(inmos_library::ieee_compare(ws, expn, 1.0f));
  const bool enf = expn_not_finite.value() != 0;

  // (base.compared.with.zero = is.nan) OR (expn.compared.with.zero = is.nan): ldc 2; ldl;
  // diff; cj to the branch; ldl; eqc 2; cj past it (occ21-asm)
  ws.op(Instr::ldc, kNaN);
  base_zero.load();
  ws.op(Instr::diff);
  ws.cj(base_zero.value() == kNaN);
  if (base_zero.value() != kNaN) {
    expn_zero.load();
    ws.op(Instr::eqc, kNaN);
    ws.cj(expn_zero.value() != kNaN);
  }
  if (base_zero.value() == kNaN || expn_zero.value() == kNaN) {
    result = inmos_library::real32_op(ws, base, inmos_library::Ieee32Operation::add, expn);  // the NaNs' precedence
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, base_zero, kLess)) {  // Base.r < Zero
    t800::assign_constant(result, kUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, base_zero, kEqual)) {  // Base.r = Zero
    // IF expn.compared.with.zero <= equal.to: NOT (e > 0): ldl; ldc 0; gt; eqc 0; cj
    expn_zero.load();
    ws.op(Instr::ldc, kEqual);
    ws.op(Instr::gt);
    ws.op(Instr::eqc, 0);
    const bool not_positive = expn_zero.value() <= kEqual;
    ws.cj(!not_positive);
    if (not_positive) {
      t800::assign_constant(result, kUndefinedNaN);
      ws.op(Instr::j);
    } else {
      expn_not_finite.load();  // ExpnNotFinite
      ws.cj(!enf);
      if (enf) {
        t800::assign_constant(result, kUnstableNaN);
        ws.op(Instr::j);
      } else {
        result = base;  // Result := Base.r (ldl; stl)
      }
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  // ExpnNotFinite AND (base.compared.with.one = less.than): Zero < Base.r < 1, Expn.r = +-Inf
  expn_not_finite.load();
  ws.cj(!enf);
  bool small_base = false;
  if (enf) small_base = order_is(ws, base_one, kLess);
  if (enf && small_base) {
    const bool plus = order_is(ws, expn_zero, kGreater);  // Expn.r = +Inf
    t800::assign_constant(result, plus ? 0.0f : kRInf);
    if (plus) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, base_one, kEqual)) {  // Base.r = 1
    expn_not_finite.load();
    ws.cj(!enf);
    t800::assign_constant(result, enf ? kUnstableNaN : 1.0f);
    if (enf) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool base_inf = t800::not_finite(base);  // NOTFINITE (Base.r): Base.r = +Inf
  ws.cj(!base_inf);
  if (base_inf) {
    // IF expn.compared.with.one >= equal.to: NOT (0 > e): ldc 0; ldl; gt; eqc 0; cj
    ws.op(Instr::ldc, kEqual);
    expn_one.load();
    ws.op(Instr::gt);
    ws.op(Instr::eqc, 0);
    const bool at_least_one = expn_one.value() >= kEqual;
    ws.cj(!at_least_one);
    if (at_least_one) {
      t800::assign_constant(result, kRInf);
      ws.op(Instr::j);
    } else {
      // IEEECOMPARE (Expn.r, -One) <= equal.to: the order in A; ldc 0; gt; eqc 0; cj
      const int o = inmos_library::ieee_compare(ws, expn, -1.0f);
      ws.op(Instr::ldc, kEqual);
      ws.op(Instr::gt);
      ws.op(Instr::eqc, 0);
      ws.cj(!(o <= kEqual));
      t800::assign_constant(result, o <= kEqual ? 0.0f : kUndefinedNaN);
      if (o <= kEqual) ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, expn_one, kEqual)) {  // Expn.r = 1
    result = base;
    ws.op(Instr::j);
    return f.leave(result);
  }
  expn_not_finite.load();  // ExpnNotFinite: 1 < Base.r < Inf
  ws.cj(!enf);
  if (enf) {
    const bool plus = order_is(ws, expn_zero, kGreater);
    t800::assign_constant(result, plus ? kRInf : 0.0f);
    if (plus) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }

  // TRUE. N1, XWork := DFLOATING.UNPACK (REAL64 Base.r): the argument to a temporary first
  base64 = t800::to_real64(base);
  inmos_library::dfloating_unpack(ws, base64, n1, xwork);
  xwork = t800::divide_by_2(load(xwork));  // XWork := DDIVBY2 (XWork), to [0.5, 1)
  const bool above = t800::greater(ws, xwork, kC0);  // IF XWork > C0
  ws.cj(!above);
  if (above) {
    z = ((xwork - kDHalf) - kDHalf) / ((xwork * kDHalf) + kDHalf);
    n1.load();  // N1 := N1 + 1
    ws.op(Instr::adc, 1);
    n1.store(n1.value() + 1);
    ws.op(Instr::j);
  } else {
    znum = xwork - kDHalf;  // VAL REAL64 ZNum IS XWork - DHalf
    z = znum / ((znum * kDHalf) + kDHalf);
  }
  w = z * z;  // VAL W IS Z * Z
  rwork = z + (z * ((((((kA2 * w) + kA1) * w) + kA0) * w) / ((((((w + kB2) * w) + kB1) * w) + kB0))));
  n1.load();  // IF N1 = 0
  ws.op(Instr::eqc, 0);
  const bool zero_n = n1.value() == 0;
  ws.cj(!zero_n);
  if (zero_n) {
    ws.op(Instr::j);  // SKIP
  } else {
    real_n = t800::round_from_int32<double>(ws, n1);  // VAL RealN IS REAL64 ROUND N1
    rwork = rwork + (real_n * kDLn2);
  }
  xwork = rwork * t800::to_real64(expn);  // XWork := RWork * (REAL64 Expn.r)
  const bool over = t800::greater(ws, xwork, kMaxLog);  // XWork > MaxLog
  ws.cj(!over);
  if (over) {
    t800::assign_constant(result, kRInf);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool under = t800::greater(ws, kMinLog, xwork);  // XWork < MinLog
  ws.cj(!under);
  if (under) {
    t800::assign_constant(result, 0.0f);
    ws.op(Instr::j);
    return f.leave(result);
  }
  // N := INT ROUND (XWork * DInvLn2); VAL RealN IS REAL64 ROUND N
  t800::round_to_int32(xwork * kDInvLn2, n);
  real_n = t800::round_from_int32<double>(ws, n);
  // VAL XWork IS REAL32 ROUND (XWork - (RealN * DLn2)), then expfl.occ's kernel
  xwork32 = t800::round_to_real32(xwork - (real_n * kDLn2));
  z32 = xwork32 * xwork32;              // VAL Z IS XWork * XWork
  gpz = xwork32 * ((z32 * kEA0) + kEA1);  // VAL GPZ IS XWork * ((Z * A0) + A1)
  // Result := SCALEB (B0 + (GPZ / ((B0 + (Z * B1)) - GPZ)), N + 1)
  result = inmos_library::scaleb(ws, kEB0 + (gpz / ((kEB0 + (z32 * kEB1)) - gpz)), n, 1);
  return f.leave(result);
}

}  // namespace

Fp<float> POWER_body(Workspace& caller, float base, float expn) { return power_body(caller, base, expn); }

}  // namespace t800emu::kernels
