#include "occam_kernels/maths/inmos_real32_support.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels::inmos_library {

using t800::Cost;
using t800::Fp;
using t800::Instr;
using t800::Int32;
using t800::Real32;
using t800::Workspace;

Fp<float> square_root(Fp<float> x) {
  Workspace& ws = x.workspace();
  ws.fpu_selector(Instr::fpusqrtfirst);
  ws.fpu_selector(Instr::fpusqrtstep);
  ws.fpu_selector(Instr::fpusqrtstep);
  ws.fpu_selector(Instr::fpusqrtlast);
  return Fp<float>(ws, std::sqrt(x.value()), x.depth());  // IEEE 754's correctly rounded root
}

Fp<float> multiply_by_2(Fp<float> x) {
  x.workspace().fpu_selector(Instr::fpumulby2);
  return Fp<float>(x.workspace(), x.value() * 2, x.depth());
}

void pass_word(Workspace& caller, const Fp<float>& x) {
  (void)x;  // on the FPU stack: its code is charged already
  caller.op(Instr::ldlp, caller.size_words());
  caller.op(Instr::fpstnlsn);
  caller.op(Instr::ldl, caller.size_words());
}

namespace {

// BOOL FUNCTION REAL32GT / REAL32EQ (VAL REAL32 X, Y), the T8 versions: ASM LD ADDRESSOF X;
// FPLDNLSN; LD ADDRESSOF Y; FPLDNLSN; FPGT (FPEQ); ST result; RESULT result. Called with
// (Y, X) by IEEECOMPARE: its X is IEEECOMPARE's Y, loaded last (ldl X; ldl Y; call).
bool real32_predicate(Workspace& caller, const char* name, Instr op, float x_value, float y_value,
                      std::uint16_t caller_x_slot, std::uint16_t caller_y_slot) {
  caller.op(Instr::ldl, caller_x_slot);
  caller.op(Instr::ldl, caller_y_slot);
  Frame f(caller, name);
  Workspace& ws = f.ws;
  Int32 result(ws);
  f.enter();
  const Real32 x(ws, y_value), y(ws, x_value);  // the parameters, in order
  ws.op(Instr::ldlp, x.slot());
  ws.op(Instr::fpldnlsn);
  ws.op(Instr::ldlp, y.slot());
  ws.op(Instr::fpldnlsn);
  ws.op(op);
  const bool r = op == Instr::fpgt ? y_value > x_value : y_value == x_value;
  result.store(r ? 1 : 0);
  result.load();
  f.leave();
  return r;
}

}  // namespace

int ieee_compare_with_zero(Workspace& caller, const Real32& arg) {
  // IEEECOMPARE (X, Zero): Zero's bit pattern is 0 (ldc 0), then ldl X; call.
  caller.op(Instr::ldc, 0);
  caller.op(Instr::ldl, arg.slot());
  Frame f(caller, "IEEECOMPARE");
  Workspace& ws = f.ws;
  Int32 result(ws);
  f.enter();
  const Real32 x(ws, arg.value()), y(ws, 0.0f);
  // IF ORDERED (X, Y): both pushed, fpordered
  ws.charge(x.operand().push + y.operand().push + Cost::of(Instr::fpordered));
  const bool ordered = !std::isnan(x.value());
  ws.cj(!ordered);
  int r = 2;
  if (ordered) {
    // REAL32GT (Y, X) -- X < Y
    const bool less = real32_predicate(ws, "REAL32GT", Instr::fpgt, x.value(), y.value(), x.slot(), y.slot());
    ws.cj(!less);
    if (less) {
      r = -1;
      ws.op(Instr::ldc, -1);
      result.store(r);
      ws.op(Instr::j);
    } else {
      // REAL32EQ (Y, X) -- X = Y
      const bool eq = real32_predicate(ws, "REAL32EQ", Instr::fpeq, x.value(), y.value(), x.slot(), y.slot());
      ws.cj(!eq);
      r = eq ? 0 : 1;
      ws.op(Instr::ldc, r);
      result.store(r);
      if (eq) ws.op(Instr::j);
    }
    ws.op(Instr::j);  // over TRUE result := UN
  } else {
    ws.op(Instr::ldc, 2);
    result.store(2);
  }
  result.load();  // RESULT result
  f.leave();
  return r;
}

Fp<float> scaleb(Workspace& caller, Fp<float> y, const Int32& n_word, std::int32_t n_add) {
  // The REAL32 argument first to a temporary, then n (ldl N; adc 1), then Y in A: ldl t; call.
  const std::uint16_t t = caller.size_words();
  caller.op(Instr::ldlp, t);
  caller.op(Instr::fpstnlsn);
  n_word.load();
  if (n_add != 0) caller.op(Instr::adc, n_add);
  caller.op(Instr::ldl, t);
  return scaleb_body(caller, y.value(), n_word.value() + n_add);
}

Fp<float> scaleb_body(Workspace& caller, float y, std::int32_t n) {
  // occ21-asm on rscaleb.occ (T8, HALT), instruction by instruction. Frame: m 0, X 1,
  // constptr 2, Z.int 3, Iptr 4, Y 5, n 6, temp 7 (the call's saved C).
  caller.op(Instr::call, kLibraryCallOffset);
  Workspace ws(Workspace::SameProcess{}, caller);
  const t800::CodeOnce once(ws, "SCALEB");
  constexpr std::int32_t kBias = 127, kMaxExp = 126, kMinExp = -126;
  constexpr float kTwoToMaxExp = std::bit_cast<float>(0x7E800000u), kTwoToMinExp = std::bit_cast<float>(0x00800000u);
  ws.op(Instr::ajw, -4);
  ws.charge(t800::detail::kConstantAddress + Cost::of(Instr::stl, 2));  // constptr: ldc L0 - L2; ldpi; stl
  ws.charge(Cost::of(Instr::ldl, 5) + Cost::of(Instr::stl, 1) +          // X := Y
            Cost::of(Instr::ldl, 6) + Cost::of(Instr::stl, 0));          // m := n
  float x = y;
  std::int32_t m = n;
  // X := X * K: ldlp X; fpldnlsn; (K's address); fpldnlmulsn; ldlp X; fpchkerr; fpstnlsn
  const auto multiply = [&ws, &x](Cost address, float k) {
    ws.charge(Cost::of(Instr::ldlp, 1) + Cost::of(Instr::fpldnlsn) + address + Cost::of(Instr::fpldnlmulsn));
    ws.fpu_started(Instr::fpldnlmulsn);
    ws.charge(Cost::of(Instr::ldlp, 1) + Cost::of(Instr::fpchkerr) + Cost::of(Instr::fpstnlsn));
    x *= k;
  };
  for (;;) {
    // WHILE m <> 0: ldl m; cj
    ws.op(Instr::ldl, 0);
    ws.cj(m == 0);
    if (m == 0) break;
    // IF m > maxexp: ldl m; ldc 126; gt; cj
    ws.charge(Cost::of(Instr::ldl, 0) + Cost::of(Instr::ldc, kMaxExp) + Cost::of(Instr::gt));
    ws.cj(!(m > kMaxExp));
    if (m > kMaxExp) {
      multiply(Cost::of(Instr::ldl, 2) + Cost::of(Instr::ldnlp, 1), kTwoToMaxExp);
      ws.charge(Cost::of(Instr::ldl, 0) + Cost::of(Instr::adc, -kMaxExp) + Cost::of(Instr::stl, 0));  // m := m - maxexp
      m -= kMaxExp;
    } else {
      // m < minexp: ldc -126; ldl m; gt; cj
      ws.charge(Cost::of(Instr::ldc, kMinExp) + Cost::of(Instr::ldl, 0) + Cost::of(Instr::gt));
      ws.cj(!(m < kMinExp));
      if (m < kMinExp) {
        multiply(Cost::of(Instr::ldl, 2), kTwoToMinExp);
        ws.charge(Cost::of(Instr::ldl, 0) + Cost::of(Instr::adc, -kMinExp) + Cost::of(Instr::stl, 0));
        m -= kMinExp;
      } else {
        // temp, Z.int := SHIFTRIGHT ((m + Bias), 0, RealShift + 1): ldl m; adc 127; ldc 0; ldc 9;
        // lshr; stl Z.int (A, the low word); stl temp. Then X := X * Z (ldlp Z.int), m := 0.
        ws.charge(Cost::of(Instr::ldl, 0) + Cost::of(Instr::adc, kBias) + Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldc, 9));
        ws.op_plus(Instr::lshr_base, t800::long_shift_extra(9));
        ws.charge(Cost::of(Instr::stl, 3) + Cost::of(Instr::stl, 7));
        const std::uint64_t wide = static_cast<std::uint64_t>(static_cast<std::uint32_t>(m + kBias)) << 32;
        multiply(Cost::of(Instr::ldlp, 3), std::bit_cast<float>(static_cast<std::uint32_t>(wide >> 9)));
        ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::stl, 0));
        m = 0;
      }
    }
    ws.op(Instr::j);  // to the IF's end
    ws.op(Instr::j);  // back to the WHILE test
  }
  // RESULT X: ldlp X; fpldnlsn; ajw 4; ret
  ws.charge(Cost::of(Instr::ldlp, 1) + Cost::of(Instr::fpldnlsn) + Cost::of(Instr::ajw, 4) + Cost::of(Instr::ret));
  return Fp<float>(caller, x, 1);
}

void floating_unpack(Workspace& caller, const Real32& arg, Int32& n_out, Real32& x_out) {
  if (!(arg.value() > 0.0f) || !std::isfinite(arg.value())) {
    throw std::logic_error("FLOATING.UNPACK: only the positive finite branch is transliterated");
  }
  caller.op(Instr::ldl, arg.slot());
  Frame f(caller, "FLOATING.UNPACK");
  Workspace& ws = f.ws;
  Int32 n(ws), x(ws), exp(ws), frac(ws);  // X is REAL32, worked on as INT X RETYPES X
  Int32 places_word(ws);                   // INT places of the denormal branch
  f.enter();
  const Int32 y(ws, std::bit_cast<std::int32_t>(arg.value()));
  constexpr std::int32_t kBias = 127, kRealExp = 255;
  const auto bits = static_cast<std::uint32_t>(y.value());
  // exp, frac := SHIFTLEFT (0, Y << 1, RealShift): ldc 0; ldl Y; dup; bsub; ldc 8; lshl;
  // stl frac; stl exp
  ws.op(Instr::ldc, 0);
  y.load();
  ws.op(Instr::dup);
  ws.op(Instr::bsub);
  ws.op(Instr::ldc, 8);
  ws.op_plus(Instr::lshl_base, t800::long_shift_extra(8));
  std::uint32_t frac_v = bits << 9;
  const std::int32_t exp_v = static_cast<std::int32_t>((bits >> 23) & 0xFF);
  frac.store(static_cast<std::int32_t>(frac_v));
  exp.store(exp_v);
  // IF exp = RealExp (not taken: Y is finite)
  exp.load();
  ws.op(Instr::eqc, kRealExp);
  ws.cj(true);
  // (Y << 1) = 0 (not taken: Y > 0)
  y.load();
  ws.op(Instr::dup);
  ws.op(Instr::bsub);
  ws.op(Instr::eqc, 0);
  ws.cj(true);
  // TRUE: IF exp = 0
  exp.load();
  ws.op(Instr::eqc, 0);
  const bool denormal = exp_v == 0;
  ws.cj(!denormal);
  if (denormal) {
    // places, frac, exp := NORMALISE (frac, 0): ldl frac; ldc 0; norm; stl exp; stl frac;
    // stl places (a local of the branch: the frame's next word)
    const int places = std::countl_zero(frac_v);
    frac.load();
    ws.op(Instr::ldc, 0);
    ws.op_plus(Instr::norm_base, t800::norm_extra(static_cast<std::uint32_t>(places)));
    exp.store(0);
    frac_v <<= places;
    frac.store(static_cast<std::int32_t>(frac_v));
    places_word.store(places);
    // n := - (Bias + places): ldl places; adc 127; not; adc 1; stl n
    places_word.load();
    ws.op(Instr::adc, kBias);
    ws.op(Instr::not_);
    ws.op(Instr::adc, 1);
    n.store(-(kBias + places));
    // frac := frac << 1: ldl frac; dup; bsub; stl frac
    frac.load();
    ws.op(Instr::dup);
    ws.op(Instr::bsub);
    frac_v <<= 1;
    frac.store(static_cast<std::int32_t>(frac_v));
    ws.op(Instr::j);
  } else {
    exp.load();  // n := exp - Bias
    ws.op(Instr::adc, -kBias);
    n.store(exp_v - kBias);
  }
  // exp, X := SHIFTRIGHT (Bias, frac, RealShift + 1): ldc 127; ldl frac; ldc 9; lshr; stl X;
  // stl exp
  ws.op(Instr::ldc, kBias);
  frac.load();
  ws.op(Instr::ldc, 9);
  ws.op_plus(Instr::lshr_base, t800::long_shift_extra(9));
  const std::uint64_t wide = static_cast<std::uint64_t>(kBias) << 32 | frac_v;
  x.store(static_cast<std::int32_t>(static_cast<std::uint32_t>(wide >> 9)));
  exp.store(static_cast<std::int32_t>(wide >> 41));
  // RESULT n, X: the REAL32 onto the FPU stack (ldlp X; fpldnlsn), the INT in A (ldl n)
  ws.op(Instr::ldlp, x.slot());
  ws.op(Instr::fpldnlsn);
  n.load();
  f.leave();
  // N, XWork := ...: stl N; ldlp XWork; fpstnlsn (fpchkerr)
  n_out.store(n.value());
  x_out = Fp<float>(caller, std::bit_cast<float>(x.value()), 1);
}

void not_finite_result(t800::Workspace& ws, t800::Real32& result, const t800::Real32& x, float infinite) {
  load(x);  // IF ISNAN (X)
  ws.op(t800::Instr::fpnan);
  const bool nan = std::isnan(x.value());
  ws.cj(!nan);
  if (nan) {
    result = x;
    ws.op(t800::Instr::j);
  } else {
    t800::assign_constant(result, infinite);
  }
}

int compare_with_zero_case(t800::Workspace& ws, t800::Int32& order, const t800::Real32& x) {
  const int o = ieee_compare_with_zero(ws, x);
  order.store(o);
  for (int k : {-1, 1, 2}) {
    order.load();
    ws.op(t800::Instr::eqc, k);
    ws.cj(o != k);
    if (o == k) break;
  }
  return o;
}

}  // namespace t800emu::kernels::inmos_library
