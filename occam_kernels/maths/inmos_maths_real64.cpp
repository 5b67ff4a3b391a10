// DSIN and DCOS of the INMOS dblmath library (dsinfl.occ, dcosfl.occ V1.1; forall/dargred.occ
// V1.4 for DSIN's argument reduction), transliterated into costed arithmetic.
//
// DCOS reduces its argument in floating point (Cody & Waite, two-part pi) and is costed
// operation by operation. DSIN calls DARGUMENT.REDUCE, which calls the integer routine
// IEEE64QUOTREM twice; its normal path (both operands normal, exponent difference small, as for
// joint angles) is costed below line by line in integer instructions, and the RealIDiv it calls
// (ridiv, not in the sources at hand) by a two-step long division (ldiv, lmul, ldiff each twice).
// docs/cost-model.md lists this as the least certain part of the REAL64 reading.
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;
using inmos_library::kLibraryCallOffset;

namespace {

const Const<double> kDPiBy2{std::bit_cast<double>(0x3FF921FB54442D18ull)};
const Const<double> kDInvPi{std::bit_cast<double>(0x3FD45F306DC9C883ull)};
const Const<double> kNearlyDPiBy2{std::bit_cast<double>(0x3FF921FB50442D18ull)};
const Const<double> kXMax{std::bit_cast<double>(0x41A921FB54442D18ull)};
const Const<double> kC1{std::bit_cast<double>(0x4009220000000000ull)};
const Const<double> kC2{std::bit_cast<double>(0xBEE2AEEF4B9EE59Eull)};
const Const<double> kDHalf{0.5};
const Const<double> kDZero{0.0};
const double kDPi = std::bit_cast<double>(0x400921FB54442D18ull);
const double kDPiErr = std::bit_cast<double>(0x3CA1A62633145C07ull);
const double kDInexactNaN = std::bit_cast<double>(0x7FF0000080000000ull);  // mathhdr.inc
const Const<double> kR[8] = {
    Const<double>{2.7204790957888846175E-15}, Const<double>{-7.6429178068910467734E-13},
    Const<double>{1.6058936490371589114E-10}, Const<double>{-2.5052106798274584544E-8},
    Const<double>{2.7557319210152756119E-6},  Const<double>{-1.9841269841201840457E-4},
    Const<double>{8.3333333333331650314E-3},  Const<double>{-1.6666666666666665052E-1}};

void seq(Workspace& ws, std::initializer_list<Instr> instrs) {
  for (Instr i : instrs) ws.op(i);
}

// The Cody & Waite polynomial and the clamp, common to DSIN and DCOS.
void primary_range(Workspace& ws, Real64& rwork, Real64& xwork, Real64& g) {
  const bool clamp = t800::greater(ws, abs(xwork), kNearlyDPiBy2);
  ws.cj(!clamp);
  if (clamp) {
    const bool positive = t800::greater(ws, xwork, kDZero);
    ws.cj(!positive);
    t800::assign_constant(rwork, positive ? 1.0 : -1.0);
    if (positive) ws.op(Instr::j);
    ws.op(Instr::j);
    return;
  }
  g = xwork * xwork;  // VAL REAL64 G IS XWork * XWork
  rwork = ((((((((((((((((g * kR[0]) + kR[1]) * g) + kR[2]) * g) + kR[3]) * g) + kR[4]) * g) +
                  kR[5]) * g) + kR[6]) * g) + kR[7]) * g) * xwork) + xwork;
}

void set_sign(Workspace& ws, Real64& rwork, const Int32& n) {
  n.load();  // IF ((N /\ one) = one)
  ws.op(Instr::ldc, 1);
  ws.op(Instr::and_);
  ws.op(Instr::eqc, 1);
  const bool odd = (n.value() & 1) == 1;
  ws.cj(!odd);
  if (odd) {
    rwork = -rwork;
    ws.op(Instr::j);
  }
}

// RealIDiv (Guard, Xfrac[hi], Xfrac[lo], Yfrac): a 96-by-64-bit step of long division.
void real_idiv(Workspace& ws) {
  ws.op(Instr::call, kLibraryCallOffset);
  ws.op(Instr::ajw, -8);
  for (int step = 0; step < 2; ++step) {
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiv, Instr::stl,   // q := hi,mid / y.hi
             Instr::ldl, Instr::ldl, Instr::lmul, Instr::stl, Instr::stl,   // q * y.lo
             Instr::ldl, Instr::ldl, Instr::ldc, Instr::ldiff, Instr::stl,  // subtract
             Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::cj_not_taken});
  }
  seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ajw, Instr::ret});
}

// IEEE64QUOTREM (X, Y) along its normal path: both normal, 0 <= Xexp - Yexp < 32.
void ieee64_quotrem(Workspace& ws) {
  ws.op(Instr::call, kLibraryCallOffset);
  ws.op(Instr::ajw, -14);
  for (int operand = 0; operand < 2; ++operand) {
    // Xfrac[hi], Xfrac[lo] := SHIFTLEFT (X[hi], X[lo], DRealShift)
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::ldnl, Instr::ldc, Instr::stl, Instr::stl});
    ws.op_plus(Instr::lshl_base, 11);
    // Xexp := (X [hi] >> DRealExpSh) /\ DRealExp
    seq(ws, {Instr::ldl, Instr::ldnl});
    ws.op_plus(Instr::shr_base, 20);
    ws.op(Instr::ldc, 0x7FF);
    seq(ws, {Instr::and_, Instr::stl});
  }
  // Quotient := 0; Ans[lo] := 0; Carry := 0; Error := FALSE
  for (int i = 0; i < 4; ++i) seq(ws, {Instr::ldc, Instr::stl});
  // IF (Xexp <> DRealExp) AND (Yexp <> DRealExp): (Xexp <> 0) AND (Yexp <> 0)
  for (int i = 0; i < 4; ++i) seq(ws, {Instr::ldl, Instr::eqc, Instr::cj_not_taken});
  ws.op(Instr::eqc, 0x7FF);
  // Carry := 1; Xfrac[hi] := Xfrac[hi] \/ Sign; Yfrac[hi] := Yfrac[hi] \/ Sign
  seq(ws, {Instr::ldc, Instr::stl, Instr::ldl, Instr::mint, Instr::or_, Instr::stl,
           Instr::ldl, Instr::mint, Instr::or_, Instr::stl});
  // IF Carry = 0 ... TRUE: Ans[hi] := X[hi] /\ Sign; Places := Xexp - Yexp; IF Places >= 0
  seq(ws, {Instr::ldl, Instr::cj_taken, Instr::ldl, Instr::ldnl, Instr::mint, Instr::and_, Instr::stl,
           Instr::ldl, Instr::ldl, Instr::sub, Instr::stl, Instr::ldl, Instr::ldc, Instr::gt, Instr::cj_not_taken});
  // Carry := Places /\ (BitsPerWord - 1); two SHIFTLEFTs by Carry (one place, typically)
  seq(ws, {Instr::ldl, Instr::ldc, Instr::and_, Instr::stl});
  for (int i = 0; i < 2; ++i) {
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::stl, Instr::stl});
    ws.op_plus(Instr::lshl_base, 1);
  }
  real_idiv(ws);
  // Places := Places - Carry; WHILE Places > 0 (not entered)
  seq(ws, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl, Instr::ldl, Instr::ldc, Instr::gt, Instr::cj_taken});
  // IF (Xfrac[hi] \/ Xfrac[lo]) = 0 ... TRUE
  seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::eqc, Instr::cj_taken});
  // Ans := SHIFTRIGHT (Yfrac, 1); two LONGDIFFs; the rounding test
  seq(ws, {Instr::ldl, Instr::ldl, Instr::stl, Instr::stl});
  ws.op_plus(Instr::lshr_base, 1);
  for (int i = 0; i < 2; ++i) seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
  seq(ws, {Instr::ldl, Instr::cj_not_taken, Instr::ldl, Instr::ldl, Instr::or_, Instr::eqc, Instr::cj_taken});
  // TRUE: Ans[hi] := X[hi] /\ Sign; Quotient := Guard; Xexp := Yexp
  seq(ws, {Instr::ldl, Instr::ldnl, Instr::mint, Instr::and_, Instr::stl, Instr::ldl, Instr::stl,
           Instr::ldl, Instr::stl, Instr::j});
  // Guard := 0; Places, Xfrac := NORMALISE (Xfrac); Xexp := Xexp - Places; IF Xexp <= 0
  seq(ws, {Instr::ldc, Instr::stl, Instr::ldl, Instr::ldl, Instr::stl, Instr::stl, Instr::stl});
  ws.op_plus(Instr::norm_base, 2);
  seq(ws, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl, Instr::ldl, Instr::ldc, Instr::gt, Instr::cj_taken});
  // pack result: Places := Xfrac[lo]; SHIFTRIGHT (Xfrac[hi] /\ (~Sign), Xfrac[lo], DRealShift)
  seq(ws, {Instr::ldl, Instr::stl, Instr::ldl, Instr::mint, Instr::not_, Instr::and_, Instr::ldl,
           Instr::stl, Instr::stl});
  ws.op_plus(Instr::lshr_base, 11);
  // Carry, Xexp := SHIFTRIGHT (Xexp, 0, DRealShift + 1); Xfrac[hi] := Xfrac[hi] \/ Xexp
  seq(ws, {Instr::ldl, Instr::ldc, Instr::stl, Instr::stl});
  ws.op_plus(Instr::lshr_base, 12);
  seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::stl});
  // Result[hi] := Ans[hi] \/ Xfrac[hi]; Result[lo] := Xfrac[lo]
  seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::ldl, Instr::stnl, Instr::ldl, Instr::ldl, Instr::stnl});
  // IF ((X[hi] >< Y[hi]) /\ Sign) <> 0
  seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::ldnl, Instr::xor_, Instr::mint, Instr::and_,
           Instr::cj_taken});
  // RESULT Error, Quotient, Result
  seq(ws, {Instr::ldl, Instr::ldl, Instr::ajw, Instr::ret});
}

// DARGUMENT.REDUCE reduces only when the exponent of Y exceeds that of Z by at most Max.Diff = 30
// (exp1 - exp2 <= Max.Diff, both the biased exponents the occam extracts), that is |Y| < 2^32
// for Z = DPi; otherwise it returns b = FALSE.
bool reduction_accurate(double y) {
  constexpr int kMaxDiff = 30;
  const auto biased_exponent = [](double v) {
    return static_cast<int>((std::bit_cast<std::uint64_t>(v) >> 52) & 0x7FF);
  };
  return biased_exponent(y) - biased_exponent(kDPi) <= kMaxDiff;
}

// ok, N, XWork := DARGUMENT.REDUCE (X, DPi, DPi.err), costed; the values by IEEE remainder.
// Returns ok. (For |X| >= 2^32 the first IEEE64QUOTREM is still charged along its normal path:
// its Places loop is not costed.)
bool argument_reduce(Workspace& ws, Real64& xwork, Int32& n, Int32& ok, double x) {
  // Three REAL64 parameters by reference, three results.
  seq(ws, {Instr::ldlp, Instr::ldc, Instr::ldpi, Instr::ldc, Instr::ldpi, Instr::stl});
  ws.op(Instr::call, kLibraryCallOffset);
  ws.op(Instr::ajw, -8);
  for (int i = 0; i < 2; ++i) {  // exp1, frac := SHIFTLEFT (0, (Y.int[hi] << 1), DRealShift)
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldc});
    ws.op_plus(Instr::shl_base, 1);
    ws.op(Instr::ldc);
    ws.op_plus(Instr::lshl_base, 11);
    seq(ws, {Instr::stl, Instr::stl});
  }
  ieee64_quotrem(ws);  // b, N, X := IEEE64QUOTREM (Y, Z)
  seq(ws, {Instr::stl, Instr::stl});
  // IF (exp1 - exp2) <= Max.Diff
  const bool accurate = reduction_accurate(x);
  seq(ws, {Instr::ldl, Instr::ldl, Instr::sub, Instr::ldc, Instr::gt});
  ws.cj(!accurate);
  std::int32_t quotient_value = 0;
  double reduced = std::remainder(x, kDPi);
  if (accurate) {
    // X := X - ((REAL64 ROUND N) * Z.err)
    Int32 quotient(ws, static_cast<std::int32_t>(std::nearbyint(x / kDPi)));
    Real64 z_err = Real64::by_reference(ws, kDPiErr);
    Real64 rem(ws, reduced);
    rem = rem - (t800::round_from_int32<double>(ws, quotient) * z_err);
    ieee64_quotrem(ws);  // bprimed, Nprimed, X := IEEE64QUOTREM (X, Z)
    seq(ws, {Instr::stl, Instr::stl});
    // b := NOT (b OR bprimed); N := N + Nprimed
    seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::eqc, Instr::stl,
             Instr::ldl, Instr::ldl, Instr::add, Instr::stl});
    reduced = std::remainder(rem.value(), kDPi);
    quotient_value = quotient.value() +
                     static_cast<std::int32_t>(std::nearbyint((rem.value() - reduced) / kDPi));
  } else {
    // TRUE: b := FALSE; IF DNOTFINITE (Z.err) ... TRUE SKIP (DPi.err is finite)
    seq(ws, {Instr::ldc, Instr::stl});
    Real64 z_err = Real64::by_reference(ws, kDPiErr);
    ws.cj(!t800::not_finite(z_err));
  }
  seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ajw, Instr::ret});  // RESULT b, N, X
  // Results into ok, N, XWork.
  ok.store(accurate ? 1 : 0);
  n.store(quotient_value);
  seq(ws, {Instr::ldlp, Instr::fpldnldb, Instr::ldlp, Instr::fpstnldb});
  xwork.preset(reduced);
  return accurate;
}

Fp<double> dsin_body(Workspace& caller, double X) {
  Frame f(caller);
  Workspace& ws = f.ws;
  Real64 rwork(ws), xwork(ws), g(ws);
  Int32 n(ws), ok(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    t800::assign_constant(rwork, std::isnan(X) ? X : std::bit_cast<double>(0x7FF0000200000000ull));
    ws.op(Instr::j);
  } else {
    const bool accurate = argument_reduce(ws, xwork, n, ok, X);
    ok.load();  // IF ok
    ws.cj(!accurate);
    if (accurate) {
      primary_range(ws, rwork, xwork, g);
      set_sign(ws, rwork, n);
      ws.op(Instr::j);
    } else {
      t800::assign_constant(rwork, kDInexactNaN);  // TRUE: RWork := Dinexact.NaN
    }
  }
  return f.leave(rwork);
}

Fp<double> dcos_body(Workspace& caller, double X) {
  Frame f(caller);
  Workspace& ws = f.ws;
  Real64 rwork(ws), xwork(ws), g(ws), xn(ws);
  Int32 n(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    t800::assign_constant(rwork, std::isnan(X) ? X : std::bit_cast<double>(0x7FF0000200000000ull));
    ws.op(Instr::j);
  } else {
    xwork = abs(x);  // XWork := DABS (X)
    const bool too_large = t800::greater(ws, xwork, kXMax);
    ws.cj(!too_large);
    if (too_large) {
      t800::assign_constant(rwork, kDInexactNaN);
      ws.op(Instr::j);
    } else {
      // N := INT32 ROUND ((X + DPiBy2) * DInvPi)
      t800::round_to_int32((x + kDPiBy2) * kDInvPi, n);
      // VAL XN IS (REAL64 ROUND N) - DHalf :
      xn = t800::round_from_int32<double>(ws, n) - kDHalf;
      // XWork := (X - (XN * C1)) - (XN * C2)
      xwork = (x - (xn * kC1)) - (xn * kC2);
      primary_range(ws, rwork, xwork, g);
      set_sign(ws, rwork, n);
    }
  }
  return f.leave(rwork);
}

// VAL REAL64 parameters are passed by reference: ldlp x. An expression goes to a temporary.
void pass_expression(Workspace& caller) {
  caller.op(Instr::ldlp, caller.size_words());
  caller.op(Instr::fpstnldb);
  caller.op(Instr::ldlp, caller.size_words());
}

}  // namespace

Fp<double> DSIN(Workspace& caller, const Real64& x) {
  caller.op(Instr::ldlp, x.slot());
  return dsin_body(caller, x.value());
}
Fp<double> DCOS(Workspace& caller, const Real64& x) {
  caller.op(Instr::ldlp, x.slot());
  return dcos_body(caller, x.value());
}
Fp<double> DSIN(Workspace& caller, Fp<double> x) {
  pass_expression(caller);
  return dsin_body(caller, x.value());
}
Fp<double> DCOS(Workspace& caller, Fp<double> x) {
  pass_expression(caller);
  return dcos_body(caller, x.value());
}

}  // namespace t800emu::kernels
