// DSIN and DCOS of the INMOS dblmath library (dsinfl.occ, dcosfl.occ V1.1; forall/dargred.occ
// V1.4 for DSIN's argument reduction), transliterated into costed arithmetic.
//
// DCOS reduces its argument in floating point (Cody & Waite, two-part pi) and is costed
// operation by operation. DSIN calls DARGUMENT.REDUCE, which calls the integer routine
// IEEE64QUOTREM twice (ieee64_quotrem.cpp, with the RealIDiv it calls), each along the branch the
// argument's bits take: for |X| < 1 its "less than half" branch, no division at all.
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/dargument_reduce.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;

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

Fp<double> dsin_body(Workspace& caller, double X) {
  Frame f(caller, "DSIN");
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
    const bool accurate = inmos_library::argument_reduce(ws, xwork, n, ok, X, kDPi, kDPiErr);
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
  Frame f(caller, "DCOS");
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

Fp<double> DSIN_body(Workspace& caller, double x) { return dsin_body(caller, x); }
Fp<double> DCOS_body(Workspace& caller, double x) { return dcos_body(caller, x); }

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
