// REAL64 DSINH, DCOSH and DTANH of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/
// maths/dhyperfl.occ, "Floating point maths library, V1.3 11/02/91"; Cody & Waite ch. 12 and
// 13), transliterated into costed arithmetic, with the file's Dexp (DEXP's general case without
// its guards: inmos_maths_dexp_kernel.hpp). VAL REAL64 X is passed by reference.
//
// The control flow is occ21's (occ21-asm on dhyperfl.occ, DARGUMENT.REDUCE, DSCALEB and
// DIEEECOMPARE replaced by one-line stubs): every branch of an IF ends with `j`, the last one
// too; a REAL64 parameter copied word by word. The FP expressions and assignments follow the
// model's rules (docs/cost-model.md), and where occ21 evaluates a call first and so needs an
// `fprev` the model's operators cannot see, it is charged here (`reversed`, `negate_full`).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_dexp_kernel.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Cost;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

namespace {

const Const<double> kDZero{0.0}, kDOne{1.0}, kDTwo{2.0};
const double kDRInf = std::numeric_limits<double>::infinity();
// dhyperfl.occ, file level
const Const<double> kXMax{std::bit_cast<double>(0x408633CE9708893Bull)};    // 710.47...
const Const<double> kXBig{std::bit_cast<double>(0x40325E4F7B2737FAull)};    // (BitsInFrac / 2) log 2
const Const<double> kVBy2M1{std::bit_cast<double>(0x3EED0112EB0202D5ull)};  // 1.383e-5
const Const<double> kLnV{std::bit_cast<double>(0x3FE62E6000000000ull)};     // 0.6931610107421875
// DSINH
const Const<double> kSP3{-7.8966127417357099479E-1}, kSP2{-1.6375798202630751372E+2}, kSP1{-1.1563521196851768270E+4},
    kSP0{-3.5181283430177117881E+5};
const Const<double> kSQ2{-2.7773523119650701667E+2}, kSQ1{3.6162723109421836460E+4}, kSQ0{-2.1108770058106271242E+6};
// DTANH
const Const<double> kTXMax{std::bit_cast<double>(0x40330FC193B3A68Bull)};   // 19.06...
const Const<double> kLn3By2{std::bit_cast<double>(0x3FE193EA7AAD030Bull)};  // 0.5493...
const Const<double> kTP2{-9.6437492777225469787E-1}, kTP1{-9.9225929672236083313E+1}, kTP0{-1.6134119023996228053E+3};
const Const<double> kTQ2{1.1274474380534949335E+2}, kTQ1{2.2337720718962312926E+3}, kTQ0{4.8402357071988688686E+3};

// REAL64 FUNCTION Dexp (VAL REAL64 X), dhyperfl.occ:28-54; X's address passed already.
Fp<double> local_dexp(Workspace& caller, double X) {
  Frame f(caller, "dhyperfl.Dexp", inmos_library::kNearCallOffset);
  Workspace& ws = f.ws;
  Real64 rwork(ws), xwork(ws);
  Int32 n(ws), ok(ws);
  Real64 z(ws), gpz(ws);
  f.enter();
  (void)Real64::by_reference(ws, X);  // its slot: the parameter
  rwork = dexp_reduced(ws, xwork, n, ok, z, gpz, X);
  return f.leave(rwork);
}

// Dexp (expression): the expression to a temporary (ldlp t; fpstnldb; fpchkerr), its address.
// With `copied`, occ21's second temporary for a nested call's argument (DTANH's Dexp (DMULBY2
// (XWork)): ldl t; stl t2; ldl t + 1; stl t2 + 1; ldlp t2).
Fp<double> dexp_of(Workspace& ws, Fp<double> e, bool copied = false) {
  const std::uint16_t t = ws.size_words();
  ws.op(Instr::ldlp, t);
  ws.op(Instr::fpstnldb);
  if (ws.error_checks()) ws.op(Instr::fpchkerr);
  std::uint16_t passed = t;
  if (copied) {
    passed = static_cast<std::uint16_t>(t + 2);
    for (int w = 0; w < 2; ++w) {
      ws.op(Instr::ldl, t + w);
      ws.op(Instr::stl, passed + w);
    }
  }
  ws.op(Instr::ldlp, passed);
  return local_dexp(ws, e.value());
}
// Dexp (XWork): ldlp XWork.
Fp<double> dexp_of(Workspace& ws, const Real64& v) {
  ws.op(Instr::ldlp, v.slot());
  return local_dexp(ws, v.value());
}

// k - e or k / e with e computed first (a call's result): k loaded after it, then fprev
// (occ21-asm: `DTwo; fprev; fpdiv`, `DOne; fprev; fpsub`).
Fp<double> reversed(Workspace& ws, Const<double> k, Fp<double> e, t800::BinOp op) {
  const Instr arith = op == t800::BinOp::sub ? Instr::fpsub : Instr::fpdivdb;
  ws.charge(k.operand().push + Cost::of(Instr::fprev) + Cost::of(arith));
  ws.fpu_started(arith);
  const double v = op == t800::BinOp::sub ? k.value() - e.value() : k.value() / e.value();
  return Fp<double>(ws, v, 2);
}

// - e for an e that fills the stack (three registers): fpldzerodb after it, fprev, fpsub
// (occ21-asm on DSINH's - DDIVBY2 (EX - (DOne/EX))); the model's unary minus loads the zero first.
Fp<double> negate_full(Fp<double> e) {
  Workspace& ws = e.workspace();
  ws.charge(Cost::of(Instr::fpldzerodb) + Cost::of(Instr::fprev) + Cost::of(Instr::fpsub));
  ws.fpu_started(Instr::fpsub);
  return Fp<double>(ws, -e.value(), 3);
}

// IF X < DZero: fpldzerodb; ldl X; fpldnldb; fpgt; cj
bool negative(Workspace& ws, const Real64& x) {
  const bool neg = t800::greater(ws, kDZero, x);
  ws.cj(!neg);
  return neg;
}

Fp<double> dsinh_body(Workspace& caller, double X) {
  Frame f(caller, "DSINH");
  Workspace& ws = f.ws;
  Real64 result(ws), xwork(ws), ex(ws), g(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // dhyperfl.occ:66 IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    inmos_library::assign_by_reference(ws, result, x);  // transmit Infs and NaNs
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // :68 VAL XWork IS DABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);  // :70 XWork > XMax
  ws.cj(!huge);
  if (huge) {
    const bool neg = negative(ws, x);
    t800::assign_constant(result, neg ? -kDRInf : kDRInf);  // DMINUSX (DRInf) is folded
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool big = t800::greater(ws, xwork, kXBig);  // :78 XWork > XBig
  ws.cj(!big);
  if (big) {
    ex = dexp_of(ws, xwork - kLnV);  // :80 VAL EX IS Dexp (XWork - LnV)
    if (negative(ws, x)) result = -(ex + (ex * kVBy2M1));
    else result = ex + (ex * kVBy2M1);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  // :87 XWork >= DOne: NOT (DOne > XWork): fpgt; eqc 0
  const bool at_least_one = !t800::greater(ws, kDOne, xwork);
  ws.op(Instr::eqc, 0);
  ws.cj(!at_least_one);
  if (at_least_one) {
    ex = dexp_of(ws, xwork);  // :89 VAL EX IS Dexp (XWork)
    const bool neg = negative(ws, x);
    const Fp<double> half_difference = t800::divide_by_2(ex - (kDOne / ex));  // DDIVBY2 (EX - (DOne/EX))
    if (neg) result = negate_full(half_difference);
    else result = half_difference;
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  g = xwork * xwork;  // :105 VAL G IS XWork * XWork
  // :106 Result := (((((((((P3*G)+P2)*G)+P1)*G)+P0)/(((((G+Q2)*G)+Q1)*G)+Q0))*G)*X)+X
  const Fp<double> num = (((((kSP3 * g) + kSP2) * g) + kSP1) * g) + kSP0;
  const Fp<double> den = (((((g + kSQ2) * g) + kSQ1) * g) + kSQ0);
  result = (((num / den) * g) * x) + x;
  ws.op(Instr::j);
  return f.leave(result);
}

Fp<double> dcosh_body(Workspace& caller, double X) {
  Frame f(caller, "DCOSH");
  Workspace& ws = f.ws;
  Real64 result(ws), xwork(ws), ex(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // dhyperfl.occ:122 DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    load(x);  // :124 IF DISNAN (X)
    ws.op(Instr::fpnan);
    const bool nan = std::isnan(X);
    ws.cj(!nan);
    if (nan) inmos_library::assign_by_reference(ws, result, x);
    else t800::assign_constant(result, kDRInf);  // +/- Inf
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // :129 VAL XWork IS DABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);  // :131 XWork > XMax
  ws.cj(!huge);
  if (huge) {
    t800::assign_constant(result, kDRInf);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool big = t800::greater(ws, xwork, kXBig);  // :133 XWork > XBig
  ws.cj(!big);
  if (big) {
    ex = dexp_of(ws, xwork - kLnV);  // :134 VAL EX IS Dexp (XWork - LnV)
    result = ex + (ex * kVBy2M1);
  } else {
    ex = dexp_of(ws, xwork);  // :137 VAL EX IS Dexp (XWork)
    result = t800::divide_by_2(ex + (kDOne / ex));
  }
  ws.op(Instr::j);
  return f.leave(result);
}

Fp<double> dtanh_body(Workspace& caller, double X) {
  Frame f(caller, "DTANH");
  Workspace& ws = f.ws;
  Real64 rwork(ws);
  Int32 order(ws);
  Real64 xwork(ws), g(ws);
  f.enter();
  const Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // dhyperfl.occ:152 IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    // :156 order := DIEEECOMPARE (X, DZero); CASE order
    const int o = inmos_library::dieee_compare_with_zero_case(ws, order, x);
    if (o == 2) inmos_library::assign_by_reference(ws, rwork, x);  // transmit NaN
    else t800::assign_constant(rwork, 1.0);  // less.than and greater.than: DOne (as the source reads)
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  xwork = abs(x);  // :169 VAL XWork IS DABS (X)
  const bool huge = t800::greater(ws, xwork, kTXMax);  // :172 XWork > XMax
  ws.cj(!huge);
  if (huge) {
    const bool neg = negative(ws, x);
    t800::assign_constant(rwork, neg ? -1.0 : 1.0);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  const bool large = t800::greater(ws, xwork, kLn3By2);  // :180 XWork > Ln3By2
  ws.cj(!large);
  if (large) {
    const bool pos = t800::greater(ws, x, kDZero);  // :183 X > DZero
    ws.cj(!pos);
    // DTwo / (DOne + Dexp (DMULBY2 (XWork)))
    const Fp<double> e = dexp_of(ws, inmos_library::multiply_by_2(load(xwork)), true);
    const Fp<double> q = reversed(ws, kDTwo, kDOne + e, t800::BinOp::div);
    if (pos) rwork = reversed(ws, kDOne, q, t800::BinOp::sub);  // DOne - (...)
    else rwork = q - kDOne;                                     // (...) - DOne
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(rwork);
  }
  g = xwork * xwork;  // :196 VAL G IS XWork * XWork
  // :197 RWork := X+(X*((((((P2*G)+P1)*G)+P0)*G)/(((((G+Q2)*G)+Q1)*G)+Q0)))
  const Fp<double> num = ((((kTP2 * g) + kTP1) * g) + kTP0) * g;
  const Fp<double> den = (((((g + kTQ2) * g) + kTQ1) * g) + kTQ0);
  rwork = x + (x * (num / den));
  ws.op(Instr::j);
  return f.leave(rwork);
}

}  // namespace

Fp<double> DSINH_body(Workspace& caller, double x) { return dsinh_body(caller, x); }
Fp<double> DCOSH_body(Workspace& caller, double x) { return dcosh_body(caller, x); }
Fp<double> DTANH_body(Workspace& caller, double x) { return dtanh_body(caller, x); }

}  // namespace t800emu::kernels
