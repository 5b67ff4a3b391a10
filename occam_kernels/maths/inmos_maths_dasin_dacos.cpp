// REAL64 DASIN and DACOS of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/maths/
// dasinfl.occ, dacosfl.occ, "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 10),
// transliterated into costed arithmetic: ASIN and ACOS's structure with a 5/5-term rational form
// and the FPU's REAL64 square root. VAL REAL64 X is passed by reference.
#include <bit>
#include <cmath>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using inmos_library::Frame;

namespace {

const Const<double> kDZero{0.0}, kDHalf{0.5}, kDOne{1.0};
const Const<double> kDPi{std::bit_cast<double>(0x400921FB54442D18ull)};
const Const<double> kDPiBy2{std::bit_cast<double>(0x3FF921FB54442D18ull)};
const double kDUndefinedNaN = std::bit_cast<double>(0x7FF0000200000000ull);  // mathhdr.inc
// VAL P, Q: constant tables; a constant subscript loads the element from the code.
const Const<double> kP[5] = {Const<double>{-6.9674573447350646411E-1}, Const<double>{1.0152522233806463645E+1},
                             Const<double>{-3.9688862997504877339E+1}, Const<double>{5.7208227877891731407E+1},
                             Const<double>{-2.7368494524164255994E+1}};
const Const<double> kQ[5] = {Const<double>{-2.3823859153670238830E+1}, Const<double>{1.5095270841030604719E+2},
                             Const<double>{-3.8186303361750149284E+2}, Const<double>{4.1714430248260412556E+2},
                             Const<double>{-1.6421096714498560795E+2}};

// Y + (Y * ((((((((((P[0]*G)+P[1])*G)+P[2])*G)+P[3])*G)+P[4])*G) /
//           (((((((((G+Q[0])*G)+Q[1])*G)+Q[2])*G)+Q[3])*G)+Q[4])))
Fp<double> rational(const Real64& y, const Real64& g) {
  const Fp<double> num = ((((((((((kP[0] * g) + kP[1]) * g) + kP[2]) * g) + kP[3]) * g) + kP[4]) * g));
  const Fp<double> den = (((((((((g + kQ[0]) * g) + kQ[1]) * g) + kQ[2]) * g) + kQ[3]) * g) + kQ[4]);
  return y + (y * (num / den));
}

// DSQRT (x) on the stack: fpusqrtfirst, five fpusqrtstep, fpusqrtlast (as the occam
// interpreter charges DSQRT).
Fp<double> square_root(Fp<double> x) {
  Workspace& ws = x.workspace();
  ws.fpu_selector(Instr::fpusqrtfirst);
  for (int i = 0; i < 5; ++i) ws.fpu_selector(Instr::fpusqrtstep);
  ws.fpu_selector(Instr::fpusqrtlast);
  return Fp<double>(ws, std::sqrt(x.value()), x.depth());
}

Fp<double> multiply_by_2(Fp<double> x) {
  x.workspace().fpu_selector(Instr::fpumulby2);
  return Fp<double>(x.workspace(), x.value() * 2, x.depth());
}

enum class Which { asin, acos };

Fp<double> body(Workspace& caller, double X, Which which) {
  const bool is_asin = which == Which::asin;
  Frame f(caller, is_asin ? "DASIN" : "DACOS");
  Workspace& ws = f.ws;
  Real64 result(ws), xwork(ws), y(ws), g(ws);
  f.enter();
  Real64 x = Real64::by_reference(ws, X);
  const bool nf = t800::not_finite(x);  // IF DNOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    load(x);  // IF DISNAN (X)
    ws.op(Instr::fpnan);
    const bool nan = std::isnan(X);
    ws.cj(!nan);
    if (nan) {
      result = load(x);  // Result := X: through the FPU (the parameter is a reference)
      ws.op(Instr::j);
    } else {
      t800::assign_constant(result, kDUndefinedNaN);
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL XWork IS DABS (X)
  const bool domain = t800::greater(ws, xwork, kDOne);  // XWork > DOne
  ws.cj(!domain);
  if (domain) {
    t800::assign_constant(result, kDUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool unit = inmos_library::equal(ws, xwork, kDOne);  // XWork = DOne
  ws.cj(!unit);
  if (unit) {
    const bool neg = t800::greater(ws, kDZero, x);  // IF X < DZero
    ws.cj(!neg);
    const double negative = is_asin ? -kDPiBy2.value() : kDPi.value();
    const double positive = is_asin ? kDPiBy2.value() : 0.0;
    t800::assign_constant(result, neg ? negative : positive);
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool upper = t800::greater(ws, xwork, kDHalf);  // XWork > DHalf
  ws.cj(!upper);
  if (upper) {
    g = t800::divide_by_2(kDOne - xwork);  // G := DDIVBY2 (DOne - XWork)
    const Fp<double> root2 = multiply_by_2(square_root(load(g)));
    if (is_asin) y = -root2;  // Y := - DMULBY2 (DSQRT (G))
    else y = root2;           // Y := DMULBY2 (DSQRT (G))
    y = rational(y, g);
    const bool neg = t800::greater(ws, kDZero, x);  // IF X < DZero
    ws.cj(!neg);
    if (is_asin) {
      if (neg) result = -(y + kDPiBy2);
      else result = y + kDPiBy2;
    } else {
      if (neg) result = kDPi - y;
      else result = y;
    }
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  g = x * x;  // TRUE: VAL G IS X * X
  if (is_asin) result = rational(x, g);
  else result = kDPiBy2 - rational(x, g);
  return f.leave(result);
}

}  // namespace

Fp<double> DASIN_body(Workspace& caller, double x) { return body(caller, x, Which::asin); }
Fp<double> DACOS_body(Workspace& caller, double x) { return body(caller, x, Which::acos); }

}  // namespace t800emu::kernels
