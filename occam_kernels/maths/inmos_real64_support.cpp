// DSCALEB, DFLOATING.UNPACK, DIEEECOMPARE (with REAL64GT and REAL64EQ), transliterated line by
// line. The instruction sequences are occ21's: each library file compiled with
// `/work/shared/tools/occ21-asm` (KRoC HEAD 4676039, `-t800`, HALT mode; dfunpack.occ also in
// STOP mode for its error branches; ie64comp.occ with one-line stubs for REAL64GT/REAL64EQ,
// r64gt.occ with TARGET.HAS.FPU defined). Kept from the model instead of occ21 (docs/
// cost-model.md): slots in declaration order and a constant's address `ldc #40; ldpi` (occ21
// keeps a constant pointer, `ldc table; ldpi; stl cp` at entry, not charged).
#include "occam_kernels/maths/inmos_real64_support.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "emulator/t800/run_time_error.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels::inmos_library {

using t800::Const;
using t800::Cost;
using t800::Fp;
using t800::Instr;
using t800::Int32;
using t800::Real64;
using t800::Workspace;

namespace {

// realvals.inc: DRealShift, DRealExp; the routines' VAL Bias.
constexpr std::uint32_t kDRealShift = 11;
constexpr std::int32_t kDRealExp = 0x7FF;
constexpr std::int32_t kBias = 1023;

constexpr std::uint64_t join(std::uint32_t hi, std::uint32_t lo) { return std::uint64_t{hi} << 32 | lo; }
constexpr std::uint32_t high(std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); }
constexpr std::uint32_t low(std::uint64_t v) { return static_cast<std::uint32_t>(v); }
std::int32_t word(std::uint32_t w) { return static_cast<std::int32_t>(w); }

// A double-length shift by a constant count: ldc k; lshl/lshr (k + 3 cycles, §2b).
void long_shift(Workspace& ws, Instr op, std::uint32_t places) {
  ws.op(Instr::ldc, places);
  ws.op_plus(op, t800::long_shift_extra(places));
}

// Word w of a VAL REAL64 passed by reference: ldl Y; ldnl w.
void load_word(Workspace& ws, std::uint16_t pointer_slot, int w) {
  ws.op(Instr::ldl, pointer_slot);
  ws.op(Instr::ldnl, w);
}

}  // namespace

Fp<double> multiply_by_2(Fp<double> x) {
  x.workspace().fpu_selector(Instr::fpumulby2);
  return Fp<double>(x.workspace(), x.value() * 2, x.depth());
}

// ---- DSCALEB -----------------------------------------------------------------------------------

Fp<double> dscaleb(Workspace& caller, Fp<double> y, const Int32& n_word, std::int32_t n_add) {
  // occ21 for DSCALEB (expression, (INT N) + 1): expression; ldlp t; fpchkerr; fpstnldb;
  // ldl N; adc 1; ldlp t; call (a stub DSCALEB compiled with a dexpfl.occ-like caller).
  const std::uint16_t t = caller.size_words();
  caller.op(Instr::ldlp, t);
  caller.op(Instr::fpstnldb);
  if (caller.error_checks()) caller.op(Instr::fpchkerr);
  n_word.load();
  const std::int64_t n = std::int64_t{n_word.value()} + n_add;
  if (n_add != 0) {
    caller.op(Instr::adc, n_add);
    if (n < std::numeric_limits<std::int32_t>::min() || n > std::numeric_limits<std::int32_t>::max()) {
      throw t800::RunTimeError("INT arithmetic overflow");  // adc's check
    }
  }
  caller.op(Instr::ldlp, t);
  return dscaleb_body(caller, y.value(), static_cast<std::int32_t>(n));
}

Fp<double> dscaleb_body(Workspace& caller, double y_value, std::int32_t n_value) {
  Frame f(caller, "DSCALEB");
  Workspace& ws = f.ws;
  Real64 x(ws);
  Int32 m(ws), temp(ws);
  Real64 z(ws);  // [2]INT Z.int, PLACE Z.int IN WORKSPACE; REAL64 Z RETYPES Z.int ([lo] first: endian.inc)
  f.enter();
  const Real64 y = Real64::by_reference(ws, y_value);
  const Int32 n(ws, n_value);
  constexpr std::int32_t kMaxExp = 1022, kMinExp = -1022;
  const Const<double> kTwoToMaxExp{std::bit_cast<double>(0x7FD0000000000000ull)};
  const Const<double> kTwoToMinExp{std::bit_cast<double>(0x0010000000000000ull)};
  // X := X * factor: ldlp X; fpldnldb; (the factor's address); fpldnlmuldb; ldlp X; fpchkerr;
  // fpstnldb. The FPU's overflow of a finite X is the error fpchkerr raises (HALT mode), as the
  // occam interpreter treats a REAL operation's (emulator/occam2run/expression.cpp).
  auto multiply = [&](const auto& factor) {
    const double before = x.value();
    x = x * factor;
    if (ws.error_checks() && std::isfinite(before) && !std::isfinite(x.value())) {
      throw t800::RunTimeError("REAL arithmetic overflow");
    }
  };
  // dscaleb.occ:54 X := Y, word by word through the reference: ldl Y; ldnl 0; stl X; ldl Y;
  // ldnl 1; stl X + 1
  for (int w = 0; w < 2; ++w) {
    load_word(ws, y.slot(), w);
    ws.op(Instr::stl, x.slot() + w);
  }
  x.preset(y_value);
  n.load();  // :55 m := n
  m.store(n.value());
  for (;;) {
    // :56 WHILE m <> 0: ldl m; cj (occ21 tests the word itself)
    m.load();
    ws.cj(m.value() == 0);
    if (m.value() == 0) break;
    // :58 m > maxexp: ldl m; ldc 1022; gt; cj
    m.load();
    ws.op(Instr::ldc, kMaxExp);
    ws.op(Instr::gt);
    const bool above = m.value() > kMaxExp;
    ws.cj(!above);
    if (above) {
      multiply(kTwoToMaxExp);  // :60
      m.load();                // :61 m := m - maxexp: ldl m; adc -1022; stl m
      ws.op(Instr::adc, -kMaxExp);
      m.store(m.value() - kMaxExp);
    } else {
      // :62 m < minexp: ldc -1022; ldl m; gt; cj
      ws.op(Instr::ldc, kMinExp);
      m.load();
      ws.op(Instr::gt);
      const bool below = m.value() < kMinExp;
      ws.cj(!below);
      if (below) {
        multiply(kTwoToMinExp);  // :64
        m.load();                // :65 m := m - minexp: ldl m; adc 1022; stl m
        ws.op(Instr::adc, -kMinExp);
        m.store(m.value() - kMinExp);
      } else {
        // :70 Z.int [lo] := 0: ldc 0; stl Z
        ws.op(Instr::ldc, 0);
        ws.op(Instr::stl, z.slot());
        // :71 temp, Z.int [hi] := SHIFTRIGHT ((m + Bias), 0, DRealShift + 1): ldl m; adc 1023;
        // ldc 0; ldc 12; lshr; stl Z + 1 (A, the low word); stl temp
        m.load();
        ws.op(Instr::adc, kBias);
        ws.op(Instr::ldc, 0);
        long_shift(ws, Instr::lshr_base, kDRealShift + 1);
        const std::uint64_t wide = join(static_cast<std::uint32_t>(m.value() + kBias), 0) >> (kDRealShift + 1);
        ws.op(Instr::stl, z.slot() + 1);
        temp.store(word(high(wide)));
        z.preset(std::bit_cast<double>(join(low(wide), 0)));  // 2^m
        multiply(z);  // :73 X := X * Z: ldlp X; fpldnldb; ldlp Z; fpldnlmuldb; store
        ws.op(Instr::ldc, 0);  // :74 m := 0
        m.store(0);
      }
    }
    ws.op(Instr::j);  // the branch's end (j past the IF)
    ws.op(Instr::j);  // back to the WHILE test
  }
  return f.leave(x);  // :75 RESULT X: ldlp X; fpldnldb; ajw; ret
}

// ---- DFLOATING.UNPACK --------------------------------------------------------------------------

DUnpacked dfloating_unpack_body(Workspace& caller, double y_value) {
  Frame f(caller, "DFLOATING.UNPACK");
  Workspace& ws = f.ws;
  Int32 n(ws);
  Int32 x_lo(ws), x_hi(ws);  // REAL64 X, worked on as [2]INT X RETYPES X ([lo] first)
  Int32 exp(ws), frac(ws);
  Int32 places(ws);  // INT places of the denormal branch
  f.enter();
  const Int32 result(ws);  // the hidden address of the REAL64 result (first, in A at the call)
  const Int32 y(ws);       // VAL REAL64 Y: its address
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(y_value);
  const std::uint32_t y_hi = high(bits), y_lo = low(bits);
  // dfunpack.occ:59 exp, frac := SHIFTLEFT (0, (Y [hi] << 1), DRealShift): ldc 0; ldl Y; ldnl 1;
  // dup; bsub; ldc 11; lshl; stl frac; stl exp
  ws.op(Instr::ldc, 0);
  load_word(ws, y.slot(), 1);
  ws.op(Instr::dup);
  ws.op(Instr::bsub);
  long_shift(ws, Instr::lshl_base, kDRealShift);
  std::uint64_t wide = join(0, y_hi << 1) << kDRealShift;
  frac.store(word(low(wide)));
  exp.store(word(high(wide)));
  // :60 X[hi], X[lo] := SHIFTLEFT (Y[hi], Y[lo], DRealShift + 1): ldl Y; ldnl 1; ldl Y; ldnl 0;
  // ldc 12; lshl; stl X; stl X + 1
  load_word(ws, y.slot(), 1);
  load_word(ws, y.slot(), 0);
  long_shift(ws, Instr::lshl_base, kDRealShift + 1);
  wide = join(y_hi, y_lo) << (kDRealShift + 1);
  x_lo.store(word(low(wide)));
  x_hi.store(word(high(wide)));
  // :62 IF exp = DRealExp: ldl exp; eqc 2047; cj
  exp.load();
  ws.op(Instr::eqc, kDRealExp);
  const bool not_finite = exp.value() == kDRealExp;
  ws.cj(!not_finite);
  // :64 CAUSEERROR (): seterr, which stops the processor (HALT; `seterr; stoperr` in STOP mode)
  if (not_finite) throw t800::RunTimeError("DFLOATING.UNPACK of an infinity or a NaN (CAUSEERROR)");
  // :73 ((Y [hi] << 1) \/ Y[lo]) = 0: ldl Y; ldnl 1; dup; bsub; ldl Y; ldnl 0; or; eqc 0; cj
  load_word(ws, y.slot(), 1);
  ws.op(Instr::dup);
  ws.op(Instr::bsub);
  load_word(ws, y.slot(), 0);
  ws.op(Instr::or_);
  ws.op(Instr::eqc, 0);
  const bool zero = ((y_hi << 1) | y_lo) == 0;
  ws.cj(!zero);
  if (zero) throw t800::RunTimeError("DFLOATING.UNPACK of zero (CAUSEERROR)");  // :75
  // :82 IF exp = 0: ldl exp; eqc 0; cj
  exp.load();
  ws.op(Instr::eqc, 0);
  const bool denormal = exp.value() == 0;
  ws.cj(!denormal);
  std::uint64_t x = join(static_cast<std::uint32_t>(x_hi.value()), static_cast<std::uint32_t>(x_lo.value()));
  if (denormal) {
    // :85 places, X[hi], X[lo] := NORMALISE (X[hi], X[lo]): ldl X + 1; ldl X; norm; stl X;
    // stl X + 1; stl places (X is not zero: the zero branch is above)
    x_hi.load();
    x_lo.load();
    const auto p = static_cast<std::uint32_t>(std::countl_zero(x));
    ws.op_plus(Instr::norm_base, t800::norm_extra(p));
    x <<= p;
    x_lo.store(word(low(x)));
    x_hi.store(word(high(x)));
    places.store(static_cast<std::int32_t>(p));
    // :86 n := - (Bias + places): ldc 0; ldl places; adc 1023; sub; stl n
    ws.op(Instr::ldc, 0);
    places.load();
    ws.op(Instr::adc, kBias);
    ws.op(Instr::sub);
    n.store(-(kBias + places.value()));
    // :87 X[hi], X[lo] := SHIFTLEFT (X[hi], X[lo], 1): ldl X + 1; ldl X; ldc 1; lshl; stl X;
    // stl X + 1
    x_hi.load();
    x_lo.load();
    long_shift(ws, Instr::lshl_base, 1);
    x <<= 1;
    x_lo.store(word(low(x)));
    x_hi.store(word(high(x)));
  } else {
    exp.load();  // :89 n := exp - Bias: ldl exp; adc -1023; stl n
    ws.op(Instr::adc, -kBias);
    n.store(exp.value() - kBias);
  }
  ws.op(Instr::j);  // past the IF
  // :90 exp, X[lo] := SHIFTRIGHT (X[hi], X[lo], DRealShift + 1): ldl X + 1; ldl X; ldc 12; lshr;
  // stl X; stl exp
  x_hi.load();
  x_lo.load();
  long_shift(ws, Instr::lshr_base, kDRealShift + 1);
  wide = x >> (kDRealShift + 1);
  x_lo.store(word(low(wide)));
  exp.store(word(high(wide)));
  // :91 exp, X[hi] := SHIFTRIGHT (Bias, X[hi], DRealShift + 1): ldc 1023; ldl X + 1; ldc 12;
  // lshr; stl X + 1; stl exp
  ws.op(Instr::ldc, kBias);
  x_hi.load();
  long_shift(ws, Instr::lshr_base, kDRealShift + 1);
  wide = join(static_cast<std::uint32_t>(kBias), high(x)) >> (kDRealShift + 1);
  x_hi.store(word(low(wide)));
  exp.store(word(high(wide)));
  ws.op(Instr::j);  // the IF's TRUE branch ends
  // :92 RESULT n, X: the REAL64 through the result's address (ldl X; ldl result; stnl 0; ldl
  // X + 1; ldl result; stnl 1), the INT in A (ldl n); ajw; ret
  for (const Int32* w : {&x_lo, &x_hi}) {
    w->load();
    result.load();
    ws.op(Instr::stnl, w == &x_lo ? 0 : 1);
  }
  n.load();
  f.leave();
  const double x_value = std::bit_cast<double>(join(static_cast<std::uint32_t>(x_hi.value()), static_cast<std::uint32_t>(x_lo.value())));
  return {n.value(), x_value};
}

void dfloating_unpack(Workspace& caller, const Real64& y, Int32& n, Real64& x) {
  // occ21 for N, XWork := DFLOATING.UNPACK (X): ldl X (Y's address); ldlp XWork (the result's);
  // call; stl N
  caller.charge(y.operand().address + Cost::of(Instr::ldlp, x.slot()));
  const DUnpacked r = dfloating_unpack_body(caller, y.value());
  n.store(r.n);
  x.preset(r.x);  // written by the routine's stnl
}

// ---- DIEEECOMPARE ------------------------------------------------------------------------------

namespace {

// The frameless routines below keep their result in the word the call leaves above the
// parameters (occ21: no ajw; `stl 3`): X's address at slot 1, Y's at 2.
constexpr std::uint16_t kFirst = 1, kSecond = 2, kResult = 3;

// BOOL FUNCTION REAL64GT / REAL64EQ (VAL REAL64 X, Y), the T8 versions (r64gt.occ, r64eq.occ
// V1.3): ASM LD ADDRESSOF X; FPLDNLDB; LD ADDRESSOF Y; FPLDNLDB; FPGT (FPEQ); ST result;
// RESULT result. occ21: ldl 1; fpldnldb; ldl 2; fpldnldb; fpgt; stl 3; ldl 3; ret (its
// `ldc 0; stl 3` first, KRoC's initialisation of a variable an ASM writes, is left out).
// DIEEECOMPARE calls them with (Y, X): ldl X; ldl Y; call.
bool real64_predicate(Workspace& ws, const char* name, Instr op, double x, double y) {
  ws.op(Instr::ldl, kFirst);
  ws.op(Instr::ldl, kSecond);
  ws.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(ws, name);
  ws.op(Instr::ldl, kFirst);
  ws.op(Instr::fpldnldb);
  ws.op(Instr::ldl, kSecond);
  ws.op(Instr::fpldnldb);
  ws.op(op);
  ws.op(Instr::stl, kResult);
  ws.op(Instr::ldl, kResult);
  ws.op(Instr::ret);
  // fpgt: the first loaded (REAL64GT's X, here Y) greater than the second
  return op == Instr::fpgt ? y > x : y == x;
}

}  // namespace

int dieee_compare_body(Workspace& caller, double x, double y) {
  caller.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(caller, "DIEEECOMPARE");
  Workspace& ws = caller;
  // ie64comp.occ:43 DORDERED (X, Y): ldl 1; fpldnldb; ldl 2; fpldnldb; fpordered; cj
  ws.op(Instr::ldl, kFirst);
  ws.op(Instr::fpldnldb);
  ws.op(Instr::ldl, kSecond);
  ws.op(Instr::fpldnldb);
  ws.op(Instr::fpordered);
  const bool ordered = !std::isnan(x) && !std::isnan(y);
  ws.cj(!ordered);
  int r = 2;
  if (ordered) {
    const bool less = real64_predicate(ws, "REAL64GT", Instr::fpgt, x, y);  // :45 REAL64GT (Y, X)
    ws.cj(!less);
    if (less) {
      r = -1;  // :46 result := LT
    } else {
      const bool eq = real64_predicate(ws, "REAL64EQ", Instr::fpeq, x, y);  // :47 REAL64EQ (Y, X)
      ws.cj(!eq);
      r = eq ? 0 : 1;  // :48 result := EQ; :50 result := GT
    }
    ws.op(Instr::ldc, r);
    ws.op(Instr::stl, kResult);
    ws.op(Instr::j);  // the inner IF's branch ends (its last branch too)
    ws.op(Instr::j);  // the outer IF's
  } else {
    ws.op(Instr::ldc, 2);  // :52 result := UN
    ws.op(Instr::stl, kResult);
    ws.op(Instr::j);
  }
  ws.op(Instr::ldl, kResult);  // :53 RESULT result
  ws.op(Instr::ret);
  return r;
}

int dieee_compare(Workspace& caller, const Real64& x, Const<double> y) {
  // Y's address, then X's (X in A): occ21 for DIEEECOMPARE (X, DZero): ldl cp; ldnlp 2; ldl X
  caller.charge(y.operand().address + x.operand().address);
  return dieee_compare_body(caller, x.value(), y.value());
}

int dieee_compare(Workspace& caller, const Real64& x, const Real64& y) {
  caller.charge(y.operand().address + x.operand().address);
  return dieee_compare_body(caller, x.value(), y.value());
}

int dieee_compare_with_zero_case(Workspace& ws, Int32& order, const Real64& x) {
  const int o = dieee_compare(ws, x, Const<double>{0.0});
  order.store(o);
  // CASE order: -1 and 1 by `ldc k; ldl order; diff; cj` (taken when they match), 2 by
  // `ldl order; eqc 2; cj; j`
  for (int k : {-1, 1}) {
    ws.op(Instr::ldc, k);
    order.load();
    ws.op(Instr::diff);
    ws.cj(o == k);
    if (o == k) return o;
  }
  order.load();
  ws.op(Instr::eqc, 2);
  ws.cj(o != 2);
  if (o != 2) throw std::logic_error("DIEEECOMPARE's CASE: X is finite (order 0 has no selection)");
  ws.op(Instr::j);
  return o;
}

}  // namespace t800emu::kernels::inmos_library
