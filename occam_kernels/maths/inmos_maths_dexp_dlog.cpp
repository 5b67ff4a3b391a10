// REAL64 DEXP, DALOG and DALOG10 of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/
// maths/dexpfl.occ, dalogfl.occ, "Floating point maths library, V1.1 27/03/90"; Cody & Waite
// ch. 5 and 6), transliterated into costed arithmetic. DEXP reduces with DARGUMENT.REDUCE by
// ln 2 and scales with DSCALEB; DALOG splits off the exponent with DFLOATING.UNPACK
// (inmos_real64_support.cpp). VAL REAL64 X is passed by reference.
//
// The control flow is occ21's (occ21-asm on the files, the library calls replaced by one-line
// stubs): every branch of an IF ends with `j`, the last one too; CASE as occ21 tests it; a
// REAL64 parameter copied word by word (`RWork := X`); `IF N = 0 SKIP` as `ldl N; cj`. The FP
// expressions and assignments follow the model's rules (docs/cost-model.md).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "occam_kernels/maths/dargument_reduce.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_dexp_kernel.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

const Const<double> kDZero{0.0}, kDHalf{0.5};
const double kDRInf = std::numeric_limits<double>::infinity();
const double kDUndefinedNaN = std::bit_cast<double>(0x7FF0000200000000ull);  // mathhdr.inc
// dexpfl.occ
const Const<double> kXMax{std::bit_cast<double>(0x40862E42FF08893Bull)};  // 709.78...
const Const<double> kXMin{745.5};                                          // -ln (smallest real)
const double kDLn2 = std::bit_cast<double>(0x3FE62E42FEFA39EFull);
const double kDLn2Err = std::bit_cast<double>(0x3C7ABC9E3B39803Full);
const Const<double> kP2{3.1555192765684646356E-5}, kP1{7.5753180159422776666E-3}, kP0{0.25};
const Const<double> kQ3{7.5104028399870046114E-7}, kQ2{6.3121894374398503557E-4}, kQ1{5.6817302698551221787E-2},
    kQ0{0.5};
// dalogfl.occ
const Const<double> kC0{std::bit_cast<double>(0x3FE6A09E667F3BCDull)};  // SQRT (0.5)
const Const<double> kA2{-7.8956112887491257267E-1}, kA1{1.6383943563021534222E+1}, kA0{-6.4124943423745581147E+1};
const Const<double> kB2{-3.5667977739034646171E+1}, kB1{3.1203222091924532844E+2}, kB0{-7.6949932108494879777E+2};
const Const<double> kC1{std::bit_cast<double>(0x3FE6300000000000ull)};
const Const<double> kC2{std::bit_cast<double>(0xBF2BD0105C610CA8ull)};
const Const<double> kLogE{std::bit_cast<double>(0x3FDBCB7B1526E50Eull)};

Fp<double> dexp_body(Workspace& caller, double X) {
  Frame f(caller, "DEXP");
  Workspace& ws = f.ws;
  Real64 rwork(ws);
  Int32 order(ws);
  Real64 xwork(ws);
  Int32 n(ws), ok(ws);
  Real64 z(ws), gpz(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // dexpfl.occ:41 IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    // :45 order := DIEEECOMPARE (X, DZero); CASE order
    const int o = inmos_library::dieee_compare_with_zero_case(ws, order, x);
    if (o == 2) inmos_library::assign_by_reference(ws, rwork, x);  // transmit NaN
    else t800::assign_constant(rwork, o < 0 ? 0.0 : kDRInf);     // underflow, overflow
    ws.op(Instr::j);  // the selection's end
    ws.op(Instr::j);  // the IF's branch's
    return f.leave(rwork);
  }
  const bool over = t800::greater(ws, x, kXMax);  // :62 X > XMax
  ws.cj(!over);
  if (over) {
    t800::assign_constant(rwork, kDRInf);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool under = t800::greater(ws, abs(x), kXMin);  // :64 DABS (X) > XMin
  ws.cj(!under);
  if (under) {
    t800::assign_constant(rwork, 0.0);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  rwork = dexp_reduced(ws, xwork, n, ok, z, gpz, X);  // :70 TRUE, the general case
  ws.op(Instr::j);
  return f.leave(rwork);
}

Fp<double> dalog_body(Workspace& caller, double X, std::int64_t call_offset = inmos_library::kLibraryCallOffset) {
  Frame f(caller, "DALOG", call_offset);
  Workspace& ws = f.ws;
  Real64 rwork(ws), xwork(ws);
  Int32 n(ws);
  Real64 z(ws), znum(ws), w(ws), real_n(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // dalogfl.occ:41 IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    load(x);  // :44 IF DISNAN (X)
    ws.op(Instr::fpnan);
    const bool nan = std::isnan(X);
    ws.cj(!nan);
    if (nan) inmos_library::assign_by_reference(ws, rwork, x);  // transmit NaN
    else t800::assign_constant(rwork, kDUndefinedNaN);          // Inf
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  // :49 X <= DZero: NOT (X > DZero): fpgt; eqc 0
  const bool positive = t800::greater(ws, x, kDZero);
  ws.op(Instr::eqc, 0);
  ws.cj(positive);
  if (!positive) {
    t800::assign_constant(rwork, kDUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  inmos_library::dfloating_unpack(ws, x, n, xwork);  // :55 N, XWork := DFLOATING.UNPACK (X)
  xwork = t800::divide_by_2(load(xwork));            // :56 XWork := DDIVBY2 (XWork)
  const bool above = t800::greater(ws, xwork, kC0);  // :68 IF XWork > C0
  ws.cj(!above);
  if (above) {
    z = ((xwork - kDHalf) - kDHalf) / ((xwork * kDHalf) + kDHalf);
    n.load();  // :71 N := N + 1
    ws.op(Instr::adc, 1);
    n.store(n.value() + 1);
  } else {
    znum = xwork - kDHalf;  // :73 VAL REAL64 ZNum IS XWork - DHalf
    z = znum / ((znum * kDHalf) + kDHalf);
  }
  ws.op(Instr::j);
  w = z * z;  // :75 VAL W IS Z * Z
  // :76 RWork := Z+(Z*(((((((A2*W)+A1)*W)+A0)*W)/(((((W+B2)*W)+B1)*W)+B0))))
  const Fp<double> num = ((((kA2 * w) + kA1) * w) + kA0) * w;
  const Fp<double> den = ((((w + kB2) * w) + kB1) * w) + kB0;
  rwork = z + (z * (num / den));
  // :78 IF N = 0 SKIP: ldl N; cj (taken past the TRUE branch)
  n.load();
  const bool zero_n = n.value() == 0;
  ws.cj(zero_n);
  if (!zero_n) {
    real_n = t800::round_from_int32<double>(ws, n);  // :86 VAL RealN IS REAL64 ROUND N
    rwork = (rwork + (real_n * kC2)) + (real_n * kC1);
    ws.op(Instr::j);
  }
  ws.op(Instr::j);  // the outer IF's TRUE branch ends
  return f.leave(rwork);
}

Fp<double> dalog10_body(Workspace& caller, double X) {
  Frame f(caller, "DALOG10");
  Workspace& ws = f.ws;
  Real64 rwork(ws), nlog(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  ws.op(Instr::ldl, x.slot());  // NLog := DALOG (X): X's address passed on (ldl X); call (the same file)
  nlog = dalog_body(ws, X, inmos_library::kNearCallOffset);
  load(nlog);  // IF DISNAN (NLog)
  ws.op(Instr::fpnan);
  const bool nan = std::isnan(nlog.value());
  ws.cj(!nan);
  if (nan) rwork = nlog;  // RWork := NLog (ldl; stl per word)
  else rwork = nlog * kLogE;
  ws.op(Instr::j);
  return f.leave(rwork);
}

}  // namespace

Fp<double> dexp_reduced(Workspace& ws, Real64& xwork, Int32& n, Int32& ok, Real64& z, Real64& gpz, double x) {
  // ok, N, XWork := DARGUMENT.REDUCE (X, DLn2, DLn2.err): XWork's address is the hidden result.
  // The routine's transliteration takes workspace words of its own for its values: free them
  // again, so that the temporaries after it are where they would be.
  const std::uint16_t mark = ws.size_words();
  inmos_library::dargument_reduce(ws, xwork, n, ok, x, kDLn2, kDLn2Err, inmos_library::ReducedResult::direct);
  ws.release(mark);
  z = xwork * xwork;                                    // VAL Z IS XWork * XWork
  gpz = ((((kP2 * z) + kP1) * z) + kP0) * xwork;        // VAL GPZ IS ((((P2 * Z) + P1) * Z) + P0) * XWork
  // DSCALEB (Q0 + (GPZ / (((((((Q3 * Z) + Q2) * Z) + Q1) * Z) + Q0) - GPZ)), (INT N) + 1)
  const Fp<double> den = (((((kQ3 * z) + kQ2) * z) + kQ1) * z) + kQ0;
  return inmos_library::dscaleb(ws, kQ0 + (gpz / (den - gpz)), n, 1);
}

Fp<double> DEXP_body(Workspace& caller, double x) { return dexp_body(caller, x); }
Fp<double> DALOG_body(Workspace& caller, double x) { return dalog_body(caller, x); }
Fp<double> DALOG10_body(Workspace& caller, double x) { return dalog10_body(caller, x); }

}  // namespace t800emu::kernels
