// REAL64 DTAN of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/maths/dtanfl.occ,
// "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 9), transliterated into costed
// arithmetic as DSIN is (inmos_maths_real64.cpp): DARGUMENT.REDUCE by pi/2 (dargument_reduce.cpp),
// a 3/4-term rational form, and the quotient by REAL64OP (real64_op.cpp), which the source calls
// by name: on a T800 the division is the compiler library's integer code, not fpdivdb.
// occ21-asm of dtanfl.occ (stubs for DARGUMENT.REDUCE and REAL64OP) shows the instructions around
// the calls: `ldlp XDen; ldc Div; ldlp XNum; call REAL64OP; ldlp RWork; fpstnldb` (no fpchkerr),
// -XDen to a temporary first; DISNAN (X) as `ldl X; fpldnldb; fpnan; cj`; RWork := X word by
// word; XNum = DZero as `fpldzerodb; fpeq`; each branch's `j` to the end of its IF.
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/dargument_reduce.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/real64_op.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Cost;
using t800::Instr;
using t800::Int32;
using inmos_library::Frame;
using inmos_library::Real64Op;

namespace {

// mathhdr.inc
const double kDPiBy2 = std::bit_cast<double>(0x3FF921FB54442D18ull);
const double kDPiBy2Err = std::bit_cast<double>(0x3C91A62633145C07ull);
const double kDUndefinedNaN = std::bit_cast<double>(0x7FF0000200000000ull);
const double kDUnstableNaN = std::bit_cast<double>(0x7FF0000100000000ull);
const double kDInexactNaN = std::bit_cast<double>(0x7FF0000080000000ull);
const Const<double> kDZero{0.0};
// dtanfl.occ: P3 .. P1, Q4 .. Q0
const Const<double> kP3{-1.7861707342254426711E-5}, kP2{3.4248878235890589960E-3}, kP1{-1.3338350006421960681E-1};
const Const<double> kQ4{4.9819433993786512270E-7}, kQ3{-3.1181531907010027307E-4}, kQ2{2.5663832289440112864E-2},
    kQ1{-4.6671683339755294240E-1}, kQ0{1.0};

// RWork := REAL64OP (A, Div, B): ldlp B; ldc Div; ldlp A; the call; ldlp RWork; fpstnldb.
void divide(Workspace& ws, Real64& rwork, const Real64& a, const Real64& b) {
  ws.charge(Cost::of(Instr::ldlp, b.slot()) + Cost::of(Instr::ldc, static_cast<int>(Real64Op::div)) +
            Cost::of(Instr::ldlp, a.slot()));
  const Fp<double> q = inmos_library::real64_op(ws, a.value(), Real64Op::div, b.value());
  ws.charge(Cost::of(Instr::ldlp, rwork.slot()) + Cost::of(Instr::fpstnldb));
  rwork.preset(q.value());
}

Fp<double> dtan_body(Workspace& caller, double X) {
  Frame f(caller, "DTAN");
  Workspace& ws = f.ws;
  // G's slots hold the temporary (-XDen) once G is dead, as occ21 allocates them: 12 words
  Real64 rwork(ws), xwork(ws), g(ws), xnum(ws), xden(ws);
  Int32 n(ws), ok(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    // IF DISNAN (X): RWork := X (transmit NaN)  TRUE RWork := Dundefined.NaN
    ws.charge(x.operand().push + Cost::of(Instr::fpnan));
    const bool nan = std::isnan(X);
    ws.cj(!nan);
    if (nan) {
      ws.charge(Cost::of(Instr::ldl, x.slot()) + Cost::of(Instr::ldnl) + Cost::of(Instr::stl, rwork.slot()) +
                Cost::of(Instr::ldl, x.slot()) + Cost::of(Instr::ldnl, 1) + Cost::of(Instr::stl, rwork.slot() + 1));
      rwork.preset(X);
    } else {
      t800::assign_constant(rwork, kDUndefinedNaN);
    }
    ws.op(Instr::j);
    ws.op(Instr::j);
  } else {
    // ok, N, XWork := DARGUMENT.REDUCE (X, DPiBy2, DPiBy2.err)
    const bool accurate = inmos_library::dargument_reduce(ws, xwork, n, ok, X, kDPiBy2, kDPiBy2Err, inmos_library::ReducedResult::direct);
    ok.load();  // IF ok
    ws.cj(!accurate);
    if (accurate) {
      g = xwork * xwork;  // VAL G IS XWork * XWork
      xnum = (((((((kP3 * g) + kP2) * g) + kP1) * g) * xwork) + xwork);
      xden = ((((((((kQ4 * g) + kQ3) * g) + kQ2) * g) + kQ1) * g) + kQ0);
      // IF ((N /\ one) = 0(INT32)) -- N even
      ws.op(Instr::ldc, 1);
      n.load();
      ws.op(Instr::and_);
      ws.op(Instr::eqc, 0);
      const bool even = (n.value() & 1) == 0;
      ws.cj(!even);
      if (even) {
        divide(ws, rwork, xnum, xden);  // RWork := REAL64OP (XNum, Div, XDen)
        ws.op(Instr::j);
      } else {
        // XNum = DZero: fpldzerodb; fpeq
        ws.charge(xnum.operand().push + kDZero.operand().push + Cost::of(Instr::fpeq));
        const bool zero = xnum.value() == 0.0;
        ws.cj(!zero);
        if (zero) {
          t800::assign_constant(rwork, kDUnstableNaN);  // RWork := Dunstable.NaN
          ws.op(Instr::j);
        } else {
          Real64& minus_xden = g;
          minus_xden = -xden;                   // (-XDen), a temporary
          divide(ws, rwork, minus_xden, xnum);  // RWork := REAL64OP ((-XDen), Div, XNum)
          ws.op(Instr::j);
        }
      }
      ws.op(Instr::j);
    } else {
      t800::assign_constant(rwork, kDInexactNaN);  // TRUE: RWork := Dinexact.NaN
      ws.op(Instr::j);
    }
    ws.op(Instr::j);
  }
  return f.leave(rwork);
}

}  // namespace

Fp<double> DTAN_body(Workspace& caller, double x) { return dtan_body(caller, x); }

}  // namespace t800emu::kernels
