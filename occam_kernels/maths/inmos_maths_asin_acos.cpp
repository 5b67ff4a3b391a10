// REAL32 ASIN and ACOS of the INMOS snglmath library (KRoC modules/inmoslibs/libsrc/maths/
// asinfl.occ, acosfl.occ, "Floating point maths library, V1.1 27/03/90"; Cody & Waite ch. 10),
// transliterated into costed arithmetic. Both share the rational approximation; above 1/2 the
// argument is reduced through SQRT ((1 - |X|) / 2), the FPU's square root.
#include <bit>
#include <cmath>
#include <limits>

#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"

namespace t800emu::kernels {

using t800::Const;
using t800::Instr;
using inmos_library::Frame;

namespace {

const Const<float> kZero{0.0f}, kHalf{0.5f}, kOne{1.0f};
const Const<float> kPi{std::bit_cast<float>(0x40490FDBu)};
const Const<float> kPiBy2{std::bit_cast<float>(0x3FC90FDBu)};
const float kUndefinedNaN = std::bit_cast<float>(0x7F800010u);
const Const<float> kP2{-5.04400557E-1f}, kP1{9.33935835E-1f}, kQ1{-5.54846723f}, kQ0{5.60363004f};

// Y + (Y * ((((P2 * G) + P1) * G)/(((G + Q1) * G) + Q0))), for Y and G variables.
Fp<float> rational(const Real32& y, const Real32& g) {
  return y + (y * ((((kP2 * g) + kP1) * g) / (((g + kQ1) * g) + kQ0)));
}

enum class Which { asin, acos };

Fp<float> body(Workspace& caller, float X, Which which) {
  const bool is_asin = which == Which::asin;
  Frame f(caller, is_asin ? "ASIN" : "ACOS");
  Workspace& ws = f.ws;
  Real32 result(ws), xwork(ws), y(ws), g(ws), rwork(ws);
  f.enter();
  Real32 x(ws, X);
  const bool nf = t800::not_finite(x);  // IF NOTFINITE (X)
  ws.cj(!nf);
  if (nf) {
    inmos_library::not_finite_result(ws, result, x, kUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  xwork = abs(x);  // VAL XWork IS ABS (X)
  const bool domain = t800::greater(ws, xwork, kOne);  // XWork > One
  ws.cj(!domain);
  if (domain) {
    t800::assign_constant(result, kUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool unit = inmos_library::equal(ws, xwork, kOne);  // XWork = One
  ws.cj(!unit);
  if (unit) {
    const bool neg = t800::greater(ws, kZero, x);  // IF X < Zero
    ws.cj(!neg);
    const float negative = is_asin ? -kPiBy2.value() : kPi.value();
    const float positive = is_asin ? kPiBy2.value() : 0.0f;
    t800::assign_constant(result, neg ? negative : positive);
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool upper = t800::greater(ws, xwork, kHalf);  // XWork > Half
  ws.cj(!upper);
  if (upper) {
    g = t800::divide_by_2(kOne - xwork);  // G := DIVBY2 (One - XWork)
    // Y := - MULBY2 (SQRT (G)) (ASIN), Y := MULBY2 (SQRT (G)) (ACOS)
    const Fp<float> root2 = inmos_library::multiply_by_2(inmos_library::square_root(load(g)));
    if (is_asin) y = -root2;
    else y = root2;
    rwork = rational(y, g);
    const bool neg = t800::greater(ws, kZero, x);  // IF X < Zero
    ws.cj(!neg);
    if (is_asin) {
      if (neg) result = -(rwork + kPiBy2);  // Result := - (RWork + PiBy2)
      else result = rwork + kPiBy2;
    } else {
      if (neg) result = kPi - rwork;  // Result := Pi - RWork
      else result = rwork;
    }
    if (neg) ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  // TRUE: VAL G IS X * X (a temporary)
  g = x * x;
  if (is_asin) result = rational(x, g);           // Result := X + (X * ...)
  else result = kPiBy2 - rational(x, g);          // Result := PiBy2 - (X + (X * ...))
  return f.leave(result);
}

}  // namespace

Fp<float> ASIN_body(Workspace& caller, float x) { return body(caller, x, Which::asin); }
Fp<float> ACOS_body(Workspace& caller, float x) { return body(caller, x, Which::acos); }

}  // namespace t800emu::kernels
