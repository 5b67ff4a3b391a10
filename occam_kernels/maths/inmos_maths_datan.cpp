// REAL64 DATAN and DATAN2 of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/maths/
// datanfl.occ, "Floating point maths library, V1.2 10/04/91"; Cody & Waite ch. 11),
// transliterated into costed arithmetic as ATAN is (inmos_maths_atan.cpp): the nested
// DReducedATan with its 4/4-term rational form, DIEEECOMPARE for an infinite or NaN argument
// (inmos_real64_support.cpp). DATAN's divisions are occam's `/`, the FPU's fpdivdb; DATAN2's
// V / U is REAL64OP by name (real64_op.cpp), as the source writes it ("V/U may overflow, and so
// must not be 'checked'"). occ21-asm of datanfl.occ (stubs for DIEEECOMPARE and REAL64OP) shows
// DATAN2's code around the calls, which this follows: each DIEEECOMPARE's result stored, the
// NaN guard `ldc 2; ldl U.cmp; diff; cj` then `ldl V.cmp; eqc 2; cj`, REAL64OP's parameters
// `ldl Y; ldc Op; ldl X` (VAL parameters are addresses already), its result stored to a
// temporary and copied word by word to the one whose address DATAN gets, `- DPi` as the sum
// with the folded constant -DPi.
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"
#include "occam_kernels/maths/real64_op.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Cost;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;
using inmos_library::Real64Op;

namespace {

// mathhdr.inc and datanfl.occ constants, by their bit patterns where the source gives them so.
const Const<double> kDZero{0.0}, kDHalf{0.5}, kDOne{1.0};
const Const<double> kDPiBy2{std::bit_cast<double>(0x3FF921FB54442D18ull)};
const Const<double> kDPiBy2Err{std::bit_cast<double>(0x3C91A62633145C07ull)};
const Const<double> kDPi{std::bit_cast<double>(0x400921FB54442D18ull)};
const Const<double> kMinusDPi{-std::bit_cast<double>(0x400921FB54442D18ull)};
const Const<double> kXMax{std::bit_cast<double>(0x4340000000000000ull)};
const Const<double> kTwoSubR3{std::bit_cast<double>(0x3FD126145E9ECD56ull)};  // 2 - sqrt(3)
const Const<double> kDPiBy6{std::bit_cast<double>(0x3FE0C152382D7366ull)};
const Const<double> kA{0.73205080756887729353}, kR3{1.73205080756887729353};
const Const<double> kP[4] = {Const<double>{-8.3758299368150059274E-1}, Const<double>{-8.4946240351320683534E+0},
                             Const<double>{-2.0505855195861651981E+1}, Const<double>{-1.3688768894191926929E+1}};
const Const<double> kQ[4] = {Const<double>{1.5024001160028576121E+1}, Const<double>{5.9578436142597344465E+1},
                             Const<double>{8.6157349597130242515E+1}, Const<double>{4.1066306682575781263E+1}};
const double kDUndefinedNaN = std::bit_cast<double>(0x7FF0000200000000ull);

// y := X for a VAL REAL64 X (an address): word by word, ldl X; ldnl 0; stl y; ldl X; ldnl 1;
// stl y + 1 (occ21-asm's RWork := X in DATAN; Real64's own copy assumes a local source).
void copy_from_reference(Workspace& ws, Real64& y, const Real64& x) {
  ws.charge(Cost::of(Instr::ldl, x.slot()) + Cost::of(Instr::ldnl, 0) + Cost::of(Instr::stl, y.slot()) +
            Cost::of(Instr::ldl, x.slot()) + Cost::of(Instr::ldnl, 1) + Cost::of(Instr::stl, y.slot() + 1));
  y.preset(x.value());
}

// REAL64 FUNCTION DReducedATan (VAL REAL64 X), nested in DATAN: called with X's address passed.
Fp<double> reduced_atan(Workspace& caller, double X) {
  Frame f(caller, "DATAN.DReducedATan", inmos_library::kNearCallOffset);
  Workspace& ws = f.ws;
  Real64 rwork(ws), xwork(ws), g(ws);
  Int32 reduced(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool big = t800::greater(ws, x, kTwoSubR3);  // IF X > TwoSubR3
  ws.cj(!big);
  if (big) {
    ws.op(Instr::ldc, 1);  // Reduced := TRUE
    reduced.store(1);
    xwork = ((((kA * x) - kDHalf) - kDHalf) + x) / (kR3 + x);
    ws.op(Instr::j);
  } else {
    ws.op(Instr::ldc, 0);  // Reduced := FALSE
    reduced.store(0);
    copy_from_reference(ws, xwork, x);  // XWork := X
  }
  g = xwork * xwork;  // VAL G IS XWork * XWork
  // RWork := XWork + (XWork * ((((((((P[0]*G)+P[1])*G)+P[2])*G)+P[3])*G) /
  //                            (((((((G+Q[0])*G)+Q[1])*G)+Q[2])*G)+Q[3])))
  const Fp<double> num = (((((((kP[0] * g) + kP[1]) * g) + kP[2]) * g) + kP[3]) * g);
  const Fp<double> den = (((((((g + kQ[0]) * g) + kQ[1]) * g) + kQ[2]) * g) + kQ[3]);
  rwork = xwork + (xwork * (num / den));
  reduced.load();  // IF Reduced
  ws.cj(!big);
  if (big) {
    rwork = rwork + kDPiBy6;
    ws.op(Instr::j);
  }
  return f.leave(rwork);
}

// DReducedATan (e) of an expression: e to a temporary of the caller (ldlp t; fpstnldb), its
// address passed.
Fp<double> reduced_atan_of(Workspace& ws, Real64& temp, Fp<double> e) {
  temp = e;
  ws.op(Instr::ldlp, temp.slot());
  return reduced_atan(ws, temp.value());
}

// DReducedATan (XWork) of a local: ldlp XWork.
Fp<double> reduced_atan_of(Workspace& ws, const Real64& v) {
  ws.op(Instr::ldlp, v.slot());
  return reduced_atan(ws, v.value());
}

// IF X < DZero  Result := negative  TRUE Result := positive, for two constants.
void by_sign(Workspace& ws, Real64& result, const Real64& x, double negative, double positive) {
  const bool neg = t800::greater(ws, kDZero, x);
  ws.cj(!neg);
  t800::assign_constant(result, neg ? negative : positive);
  if (neg) ws.op(Instr::j);
}

Fp<double> datan_body(Workspace& caller, double X, std::int64_t call_offset) {
  Frame f(caller, "DATAN", call_offset);
  Workspace& ws = f.ws;
  Real64 result(ws), xwork(ws), temp(ws);
  Int32 order(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    // order := DIEEECOMPARE (X, DZero); CASE order
    const int o = inmos_library::dieee_compare_with_zero_case(ws, order, x);
    if (o == 2) {
      copy_from_reference(ws, result, x);  // transmit NaN
    } else {
      t800::assign_constant(result, o < 0 ? -kDPiBy2.value() : kDPiBy2.value());
      ws.op(Instr::j);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL XWork IS DABS (X)
  const bool huge = t800::greater(ws, xwork, kXMax);
  ws.cj(!huge);
  if (huge) {
    by_sign(ws, result, x, -kDPiBy2.value(), kDPiBy2.value());
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool above_one = t800::greater(ws, xwork, kDOne);
  ws.cj(!above_one);
  if (above_one) {
    const bool neg = t800::greater(ws, kDZero, x);  // IF X < DZero
    ws.cj(!neg);
    if (neg) {
      // Result := (DReducedATan (DOne/XWork) - DPiBy2.err) - DPiBy2
      result = (reduced_atan_of(ws, temp, kDOne / xwork) - kDPiBy2Err) - kDPiBy2;
      ws.op(Instr::j);
    } else {
      // Result := DPiBy2 + (DPiBy2.err - DReducedATan (DOne/XWork))
      const Fp<double> r = reduced_atan_of(ws, temp, kDOne / xwork);
      result = kDPiBy2 + (kDPiBy2Err - r);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool neg = t800::greater(ws, kDZero, x);  // X < DZero
  ws.cj(!neg);
  if (neg) {
    result = -reduced_atan_of(ws, xwork);
    ws.op(Instr::j);
  } else {
    result = reduced_atan_of(ws, xwork);
  }
  return f.leave(result);
}

// The REAL64OP (V, Div, U) whose result DATAN gets: ldl U; ldc Div; ldl V; the call; ldlp t4;
// fpstnldb; t3 := t4 word by word (ldl; stl; ldl; stl); ldlp t3; DATAN (in the same file: one
// pfix away).
Fp<double> datan_of_quotient(Workspace& ws, const Real64& u, const Real64& v, Real64& t3, Real64& t4) {
  ws.charge(Cost::of(Instr::ldl, u.slot()) + Cost::of(Instr::ldc, static_cast<int>(Real64Op::div)) +
            Cost::of(Instr::ldl, v.slot()));
  const double q = inmos_library::real64_op(ws, v.value(), Real64Op::div, u.value()).value();
  ws.charge(Cost::of(Instr::ldlp, t4.slot()) + Cost::of(Instr::fpstnldb) + Cost::of(Instr::ldl, t4.slot()) +
            Cost::of(Instr::stl, t3.slot()) + Cost::of(Instr::ldl, t4.slot() + 1) + Cost::of(Instr::stl, t3.slot() + 1) +
            Cost::of(Instr::ldlp, t3.slot()));
  t4.preset(q);
  t3.preset(q);
  return datan_body(ws, q, inmos_library::kNearCallOffset);
}

Fp<double> datan2_body(Workspace& caller, double U, double V) {
  Frame f(caller, "DATAN2");
  Workspace& ws = f.ws;
  Real64 result(ws), t3(ws), t4(ws);
  Int32 u_cmp(ws), v_cmp(ws);
  f.enter();
  Real64 u = Real64::by_reference(ws, U);
  Real64 v = Real64::by_reference(ws, V);
  // VAL U.compared.with.zero IS DIEEECOMPARE (U, DZero); the same for V
  const int uc = inmos_library::dieee_compare(ws, u, kDZero);
  ws.op(Instr::stl, u_cmp.slot());
  u_cmp.set(uc);
  const int vc = inmos_library::dieee_compare(ws, v, kDZero);
  ws.op(Instr::stl, v_cmp.slot());
  v_cmp.set(vc);
  // IF (U.compared.with.zero = is.nan) OR (V.compared.with.zero = is.nan)
  ws.op(Instr::ldc, 2);
  u_cmp.load();
  ws.op(Instr::diff);
  ws.cj(uc == 2);
  if (uc != 2) {
    v_cmp.load();
    ws.op(Instr::eqc, 2);
    ws.cj(vc != 2);
  }
  if (uc == 2 || vc == 2) {
    // Result := REAL64OP (U, Add, V): ldl V; ldc Add; ldl U; the call; ldlp Result; fpstnldb
    ws.charge(Cost::of(Instr::ldl, v.slot()) + Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldl, u.slot()));
    const double r = inmos_library::real64_op(ws, U, Real64Op::add, V).value();
    ws.charge(Cost::of(Instr::ldlp, result.slot()) + Cost::of(Instr::fpstnldb) + Cost::of(Instr::j));
    result.preset(r);
    return f.leave(result);
  }
  // DNOTFINITE (U) AND DNOTFINITE (V)
  const bool u_nf = t800::not_finite(u);
  ws.cj(!u_nf);
  if (u_nf) {
    const bool v_nf = t800::not_finite(v);
    ws.cj(!v_nf);
    if (v_nf) {
      t800::assign_constant(result, kDUndefinedNaN);
      ws.op(Instr::j);
      return f.leave(result);
    }
  }
  u_cmp.load();  // U.compared.with.zero = equal.to
  ws.op(Instr::eqc, 0);
  ws.cj(uc != 0);
  if (uc == 0) {
    v_cmp.load();  // IF V.compared.with.zero = equal.to
    ws.op(Instr::eqc, 0);
    ws.cj(vc != 0);
    if (vc == 0) {
      t800::assign_constant(result, kDUndefinedNaN);
    } else {
      v_cmp.load();  // V.compared.with.zero = greater.than
      ws.op(Instr::eqc, 1);
      ws.cj(vc != 1);
      t800::assign_constant(result, vc == 1 ? kDPiBy2.value() : -kDPiBy2.value());
    }
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  u_cmp.load();  // U.compared.with.zero = greater.than
  ws.op(Instr::eqc, 1);
  ws.cj(uc != 1);
  if (uc == 1) {
    // Result := DATAN (REAL64OP (V, Div, U)); ldlp Result; fpstnldb
    const Fp<double> a = datan_of_quotient(ws, u, v, t3, t4);
    ws.charge(Cost::of(Instr::ldlp, result.slot()) + Cost::of(Instr::fpstnldb) + Cost::of(Instr::j));
    result.preset(a.value());
    return f.leave(result);
  }
  v_cmp.load();  // V.compared.with.zero = less.than
  ws.op(Instr::eqc, -1);
  ws.cj(vc != -1);
  // Result := DATAN (REAL64OP (V, Div, U)) - DPi, as + (-DPi); TRUE Result := DPi + DATAN (...)
  const Fp<double> a = datan_of_quotient(ws, u, v, t3, t4);
  result = a + (vc == -1 ? kMinusDPi : kDPi);
  ws.op(Instr::j);
  return f.leave(result);
}

}  // namespace

Fp<double> DATAN_body(Workspace& caller, double x) { return datan_body(caller, x, inmos_library::kLibraryCallOffset); }
Fp<double> DATAN2_body(Workspace& caller, double u, double v) { return datan2_body(caller, u, v); }

}  // namespace t800emu::kernels
