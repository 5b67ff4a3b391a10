// REAL64 DPOWER of the INMOS dblmath library (KRoC modules/inmoslibs/libsrc/maths/dpowfl.occ,
// "Floating point maths library, V1.2 13/07/90"; Cody & Waite ch. 7), transliterated into
// costed arithmetic as POWER is (inmos_maths_power.cpp): the special cases in source order
// (DIEEECOMPARE against DZero and DOne, NaNs through REAL64OP (Base.r, Add, Expn.r),
// real64_op.cpp), then M, G := DFLOATING.UNPACK (Base.r), the binary chop over the table A1 of
// 2^(-j/16), U1 + U2 = log2 Base.r, the pseudo-extended product U * Expn.r with DFPINT, and
// DSCALEB (2^(-P/16) * 2^W2, M) (inmos_real64_support.cpp).
//
// The code around each line follows occ21-asm of dpowfl.occ (stubs for DSCALEB,
// DFLOATING.UNPACK, DIEEECOMPARE and REAL64OP): each DIEEECOMPARE's result stored; the table
// entries addressed `ldl P; adc k; ldc 17; csub0; <table address>; fpldnldbi` (a VAL A IS A1[P]:
// `... wsubdb; stl A`, then `ldl A; fpldnldb` where it is used); the VALs V, R and L stored to
// temporaries; INT TRUNC as `fpurz; fprtoi32; ldlp IW1; fpstnli32`. Two instructions occ21 emits
// are not in emulator/t800/cost_table.hpp and are charged as their equivalents: fpldnldbi as
// `wsubdb; fpldnldb` (the same address arithmetic and load) and fpurz (set round-to-zero) as
// fpint, the interpreter's TRUNC convention (emulator/occam2run/expression.cpp). Constants are
// addressed by the model's rule (docs/cost-model.md), not occ21's constant pointer, and a
// comparison is `fpgt` without occ21's following fpchkerr, as t800::greater charges it.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "occam_kernels/maths/inmos_maths_dpower.hpp"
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

// mathhdr.inc
const double kDUndefinedNaN = std::bit_cast<double>(0x7FF0000200000000ull);
const double kDUnstableNaN = std::bit_cast<double>(0x7FF0000100000000ull);
const double kDRInf = std::bit_cast<double>(0x7FF0000000000000ull);
const Const<double> kDZero{0.0}, kDOne{1.0}, kMinusDOne{-1.0};

// dpowfl.occ:43-73: A1 [j] = 2^(-j/16) rounded, A2 the low parts of the odd entries
constexpr std::array<std::uint64_t, 17> kA1Bits = {
    0x3FF0000000000000, 0x3FEEA4AFA2A490DA, 0x3FED5818DCFBA487, 0x3FEC199BDD85529C, 0x3FEAE89F995AD3AD,
    0x3FE9C49182A3F090, 0x3FE8ACE5422AA0DB, 0x3FE7A11473EB0187, 0x3FE6A09E667F3BCD, 0x3FE5AB07DD485429,
    0x3FE4BFDAD5362A27, 0x3FE3DEA64C123422, 0x3FE306FE0A31B715, 0x3FE2387A6E756238, 0x3FE172B83C7D517B,
    0x3FE0B5586CF9890F, 0x3FE0000000000000};
constexpr std::array<std::uint64_t, 8> kA2Bits = {0xBC8E9C23179C2893, 0x3C711065895048DD, 0x3C6C7C46B071F2BE,
                                                  0xBC741577EE04992F, 0x3C86324C054647AD, 0x3C7ADA0911F09EBC,
                                                  0x3C89B07EB6C70573, 0x3C88A62E4ADC610B};
double a1(std::int32_t j) { return std::bit_cast<double>(kA1Bits.at(static_cast<std::size_t>(j))); }
double a2(std::int32_t j) { return std::bit_cast<double>(kA2Bits.at(static_cast<std::size_t>(j))); }

constexpr std::int32_t kBMax = 16382;  // dpowfl.occ:41
const Const<double> kSixteen{16.0}, kOneOverSixteen{0.0625}, kMinusOneOverSixteen{-0.0625};
const Const<double> kA1At8{std::bit_cast<double>(kA1Bits[8])};
// dpowfl.occ:157-161 (the log2 polynomial) and 220-226 (the 2^x polynomial)
const Const<double> kP1{8.3333333333333211405E-002}, kP2{1.2500000000503799174E-002};
const Const<double> kP3{2.2321421285924258967E-003}, kP4{4.3445775672163119635E-004};
const Const<double> kK{4.4269504088896340736E-001};
const Const<double> kQ0{0.69314718055994529629}, kQ1{0.24022650695909537056}, kQ2{5.5504108664085595326E-2};
const Const<double> kQ3{9.6181290595172416964E-3}, kQ4{1.3333541313585784703E-3};
const Const<double> kQ5{1.5400290440989764601E-4}, kQ6{1.4928852680595608186E-5};
// dpowfl.occ:172-176: MAXREAL, One/MAXREAL (2^-128, a REAL32 denormal), DMAXREAL, Limit
const float kMaxReal = std::bit_cast<float>(0x7F7FFFFFu);
const Const<float> kLimit{1076.0f};
const Const<float> kLimitTimesInvMaxReal{1076.0f * (1.0f / kMaxReal)};  // folded by occ21: #04868000
const double kDMaxReal = std::bit_cast<double>(0x7FEFFFFFFFFFFFFFull);

constexpr int kLess = -1, kEqual = 0, kGreater = 1, kNaN = 2;  // mathhdr.inc

// `ldl v; eqc k; cj`: a CASE-like test of a stored order, true when it is k.
bool order_is(Workspace& ws, const Int32& v, int k) {
  v.load();
  ws.op(Instr::eqc, k);
  ws.cj(v.value() != k);
  return v.value() == k;
}

// v := DIEEECOMPARE (x, c); stl v
void store_compare(Workspace& ws, Int32& v, const Real64& x, Const<double> c) {
  const int o = inmos_library::dieee_compare(ws, x, c);
  ws.op(Instr::stl, v.slot());
  v.set(o);
}

// The address of table [index] (`<index in A>; ldc size; csub0` in the default error mode; the
// table's address; wsubdb), the index already in A.
Cost table_address(const Workspace& ws, std::int32_t size) {
  Cost c{};
  if (ws.error_checks()) c += Cost::of(Instr::ldc, size) + Cost::of(Instr::csub0);
  return c + t800::detail::kConstantAddress + Cost::of(Instr::wsubdb);
}

// IF G <= A1 [P + k]: ldlp G; fpldnldb; ldl P; adc k; <address>; fpldnldbi (charged wsubdb;
// fpldnldb); fpgt; eqc 0; cj. True when G <= the entry.
bool at_most_entry(Workspace& ws, const Real64& g, const Int32& p, std::int32_t k) {
  const double entry = a1(p.value() + k);
  ws.charge(g.operand().push + Cost::of(Instr::ldl, p.slot()) + Cost::of(Instr::adc, k) + table_address(ws, 17) +
            Cost::of(Instr::fpldnldb) + Cost::of(Instr::fpgt) + Cost::of(Instr::eqc, 0));
  const bool at_most = !(g.value() > entry);
  ws.cj(!at_most);
  return at_most;
}

// DFPINT (e): fpint, to an integral value in the FPU's mode (round to nearest).
Fp<double> fp_int(Fp<double> e) {
  e.workspace().charge(Cost::of(Instr::fpint));
  return Fp<double>(e.workspace(), std::nearbyint(e.value()), e.depth());
}

Fp<double> dpower_body(Workspace& caller, double base_value, double expn_value) {
  Frame f(caller, "DPOWER");
  Workspace& ws = f.ws;
  // in the order of the declarations (dpowfl.occ:34-238)
  Real64 result(ws);
  Int32 expn_not_finite(ws), base_zero(ws), expn_zero(ws), base_one(ws), expn_one(ws);
  Int32 p(ws), m(ws), iw1(ws);
  Real64 g(ws), u1(ws), u2(ws), w(ws), w2(ws);
  Int32 int_temp(ws);  // the INT temporary of REAL64 ROUND ((M * 16) - P)
  Real64 a_ref = Real64::by_reference(ws, 0.0);   // VAL A IS A1 [P] (an address)
  Real64 lo_ref = Real64::by_reference(ws, 0.0);  // VAL a IS A2 [P/2]
  Real64 z(ws), v(ws), r(ws), y1(ws), y2(ws), w1(ws);
  t800::Real32 l(ws);
  f.enter();
  Real64 base = Real64::by_reference(ws, base_value);
  Real64 expn = Real64::by_reference(ws, expn_value);

  // VAL ExpnNotFinite IS DNOTFINITE (Expn.r), and the four DIEEECOMPAREs, each stored
  expn_not_finite.store(t800::not_finite(expn) ? 1 : 0);
  store_compare(ws, base_zero, base, kDZero);
  store_compare(ws, expn_zero, expn, kDZero);
  store_compare(ws, base_one, base, kDOne);
  store_compare(ws, expn_one, expn, kDOne);
  const bool enf = expn_not_finite.value() != 0;

  // (base.compared.with.zero = is.nan) OR (expn.compared.with.zero = is.nan)
  ws.op(Instr::ldc, kNaN);
  base_zero.load();
  ws.op(Instr::diff);
  ws.cj(base_zero.value() == kNaN);
  if (base_zero.value() != kNaN) {
    expn_zero.load();
    ws.op(Instr::eqc, kNaN);
    ws.cj(expn_zero.value() != kNaN);
  }
  if (base_zero.value() == kNaN || expn_zero.value() == kNaN) {
    // Result := REAL64OP (Base.r, Add, Expn.r): ldl Expn.r; ldc Add; ldl Base.r; the call;
    // ldlp Result; fpstnldb; j
    ws.charge(Cost::of(Instr::ldl, expn.slot()) + Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldl, base.slot()));
    const double s = inmos_library::real64_op(ws, base_value, Real64Op::add, expn_value).value();
    ws.charge(Cost::of(Instr::ldlp, result.slot()) + Cost::of(Instr::fpstnldb) + Cost::of(Instr::j));
    result.preset(s);
    return f.leave(result);
  }
  if (order_is(ws, base_zero, kLess)) {  // Base.r < Zero
    t800::assign_constant(result, kDUndefinedNaN);
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, base_zero, kEqual)) {  // Base.r = Zero
    // IF expn.compared.with.zero <= equal.to: ldl; ldc 0; gt; eqc 0; cj
    expn_zero.load();
    ws.op(Instr::ldc, kEqual);
    ws.op(Instr::gt);
    ws.op(Instr::eqc, 0);
    const bool not_positive = expn_zero.value() <= kEqual;
    ws.cj(!not_positive);
    if (not_positive) {
      t800::assign_constant(result, kDUndefinedNaN);
      ws.op(Instr::j);
    } else {
      expn_not_finite.load();  // ExpnNotFinite
      ws.cj(!enf);
      if (enf) {
        t800::assign_constant(result, kDUnstableNaN);
        ws.op(Instr::j);
      } else {
        inmos_library::assign_by_reference(ws, result, base);  // Result := Base.r
        ws.op(Instr::j);
      }
    }
    ws.op(Instr::j);
    return f.leave(result);
  }
  // ExpnNotFinite AND (base.compared.with.one = less.than)
  expn_not_finite.load();
  ws.cj(!enf);
  bool small_base = false;
  if (enf) small_base = order_is(ws, base_one, kLess);
  if (enf && small_base) {
    const bool plus = order_is(ws, expn_zero, kGreater);  // Expn.r = +Inf
    t800::assign_constant(result, plus ? 0.0 : kDRInf);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, base_one, kEqual)) {  // Base.r = 1
    expn_not_finite.load();
    ws.cj(!enf);
    t800::assign_constant(result, enf ? kDUnstableNaN : 1.0);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool base_inf = t800::not_finite(base);  // DNOTFINITE (Base.r): Base.r = +Inf
  ws.cj(!base_inf);
  if (base_inf) {
    // IF expn.compared.with.one >= equal.to: ldc 0; ldl; gt; eqc 0; cj
    ws.op(Instr::ldc, kEqual);
    expn_one.load();
    ws.op(Instr::gt);
    ws.op(Instr::eqc, 0);
    const bool at_least_one = expn_one.value() >= kEqual;
    ws.cj(!at_least_one);
    if (at_least_one) {
      t800::assign_constant(result, kDRInf);
    } else {
      // DIEEECOMPARE (Expn.r, -DOne) <= equal.to: the order in A; ldc 0; gt; eqc 0; cj
      const int o = inmos_library::dieee_compare(ws, expn, kMinusDOne);
      ws.op(Instr::ldc, kEqual);
      ws.op(Instr::gt);
      ws.op(Instr::eqc, 0);
      ws.cj(!(o <= kEqual));
      t800::assign_constant(result, o <= kEqual ? 0.0 : kDUndefinedNaN);
    }
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  if (order_is(ws, expn_one, kEqual)) {  // Expn.r = 1
    inmos_library::assign_by_reference(ws, result, base);
    ws.op(Instr::j);
    return f.leave(result);
  }
  expn_not_finite.load();  // ExpnNotFinite: 1 < Base.r < Inf
  ws.cj(!enf);
  if (enf) {
    const bool plus = order_is(ws, expn_zero, kGreater);
    t800::assign_constant(result, plus ? kDRInf : 0.0);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }

  // TRUE. M, G := DFLOATING.UNPACK (Base.r); G := DDIVBY2 (G); M := M + 1
  inmos_library::dfloating_unpack(ws, base, m, g);
  g = t800::divide_by_2(load(g));
  m.load();
  ws.op(Instr::adc, 1);
  m.store(m.value() + 1);
  // find P by binary chop. IF G <= A1 [8] (a constant index: the entry's own address)
  const bool low8 = !t800::greater(ws, g, kA1At8);
  ws.op(Instr::eqc, 0);
  ws.cj(!low8);
  ws.op(Instr::ldc, low8 ? 8 : 0);
  p.store(low8 ? 8 : 0);
  ws.op(Instr::j);
  if (at_most_entry(ws, g, p, 4)) {  // IF G <= A1 [P + 4]  P := P + 4
    p.load();
    ws.op(Instr::adc, 4);
    p.store(p.value() + 4);
    ws.op(Instr::j);
  }
  const bool low2 = at_most_entry(ws, g, p, 2);  // IF G <= A1 [P + 2]  P := P + 3  TRUE P := P + 1
  p.load();
  ws.op(Instr::adc, low2 ? 3 : 1);
  p.store(p.value() + (low2 ? 3 : 1));
  ws.op(Instr::j);

  // U1 := (REAL64 ROUND ((M * 16) - P)) * one.over.sixteen: ldc 16; ldl M; mul; ldl P; sub;
  // stl t; ldlp t; fpi32tor64; the constant; fpldnlmuldb; ldlp U1; fpstnldb
  ws.op(Instr::ldc, 16);
  m.load();
  ws.op(Instr::mul);
  p.load();
  ws.op(Instr::sub);
  int_temp.store(m.value() * 16 - p.value());
  u1 = t800::round_from_int32<double>(ws, int_temp) * kOneOverSixteen;
  // VAL A IS A1[P]: ldl P; <address>; wsubdb; stl A. VAL a IS A2[P/2]: ldl P; ldc 2; div; ...
  ws.charge(Cost::of(Instr::ldl, p.slot()) + table_address(ws, 17) + Cost::of(Instr::stl, a_ref.slot()));
  a_ref.preset(a1(p.value()));
  ws.charge(Cost::of(Instr::ldl, p.slot()) + Cost::of(Instr::ldc, 2) + Cost::of(Instr::div) + table_address(ws, 8) +
            Cost::of(Instr::stl, lo_ref.slot()));
  lo_ref.preset(a2(p.value() / 2));
  // Z := DMULBY2 ((G - A) - a) / (G + A)
  z = inmos_library::multiply_by_2((g - a_ref) - lo_ref) / (g + a_ref);
  v = z * z;  // VAL V IS Z * Z
  r = (((((((kP4 * v) + kP3) * v) + kP2) * v) + kP1) * v) * z;  // VAL R IS ...
  u2 = ((r + (kK * r)) + (z * kK)) + z;

  // VAL L IS (REAL32 ROUND U1) + (REAL32 ROUND U2)
  l = t800::round_to_real32(load(u1)) + t800::round_to_real32(load(u2));
  // IF ABS(L) < (Limit * INVMAXREAL)  W := DMAXREAL  TRUE W2 := REAL64 ROUND (Limit/L); W := DABS (W2)
  const bool tiny = t800::greater(ws, kLimitTimesInvMaxReal, t800::abs(l));
  ws.cj(!tiny);
  if (tiny) {
    t800::assign_constant(w, kDMaxReal);
    ws.op(Instr::j);
  } else {
    w2 = t800::to_real64(kLimit / l);
    w = t800::abs(w2);
    ws.op(Instr::j);
  }

  const bool out_of_range = t800::greater(ws, t800::abs(expn), w);  // DABS (Expn.r) > W
  ws.cj(!out_of_range);
  if (out_of_range) {
    const bool expn_positive = t800::greater(ws, expn, kDZero);  // Expn.r > DZero
    ws.cj(!expn_positive);
    const bool w2_positive = t800::greater(ws, w2, kDZero);  // W2 > DZero
    ws.cj(!w2_positive);
    // both positive: +Inf; one positive: 0; both negative: +Inf
    t800::assign_constant(result, expn_positive == w2_positive ? kDRInf : 0.0);
    // occ21 jumps out through each IF's end: j (one more in the nested IF); j; j
    ws.op(Instr::j);
    if (expn_positive) ws.op(Instr::j);
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  // pseudo-extended product U*Y using DFPINT
  y1 = kOneOverSixteen * fp_int(expn * kSixteen);
  y2 = expn - y1;
  w = (u1 * y2) + (u2 * expn);
  w1 = kOneOverSixteen * fp_int(w * kSixteen);
  w2 = w - w1;
  w = w1 + (u1 * y1);
  w1 = kOneOverSixteen * fp_int(w * kSixteen);
  w2 = (w - w1) + w2;  // W2 := W2 + (W - W1): occ21 evaluates W - W1 first, then fpldnladddb W2
  w = kOneOverSixteen * fp_int(w2 * kSixteen);
  w2 = w2 - w;
  // IW1 := INT TRUNC ((W1 + W) * sixteen): fpurz (charged fpint); fprtoi32; ldlp IW1; fpstnli32
  {
    const Fp<double> e = (w1 + w) * kSixteen;
    ws.charge(Cost::of(Instr::fpint) + Cost::of(Instr::fprtoi32) + Cost::of(Instr::ldlp, iw1.slot()) +
              Cost::of(Instr::fpstnli32));
    iw1.set(static_cast<std::int32_t>(std::trunc(e.value())));
  }
  // IF IW1 > BMax: ldl IW1; ldc 16382; gt; cj
  iw1.load();
  ws.op(Instr::ldc, kBMax);
  ws.op(Instr::gt);
  const bool overflow = iw1.value() > kBMax;
  ws.cj(!overflow);
  if (overflow) {
    t800::assign_constant(result, kDRInf);
    ws.op(Instr::j);  // to the end of this IF, of the one around it, of the outer one
    ws.op(Instr::j);
    ws.op(Instr::j);
    return f.leave(result);
  }
  const bool w2_positive = t800::greater(ws, w2, kDZero);  // IF W2 > DZero
  ws.cj(!w2_positive);
  if (w2_positive) {
    iw1.load();  // IW1 := IW1 + 1
    ws.op(Instr::adc, 1);
    iw1.store(iw1.value() + 1);
    w2 = w2 + kMinusOneOverSixteen;  // W2 := W2 - one.over.sixteen (the folded -1/16 added)
    ws.op(Instr::j);
  }
  // IF IW1 < 0  M := IW1 / 16  TRUE M := (IW1 / 16) + 1: ldc 0; ldl IW1; gt; cj
  ws.op(Instr::ldc, 0);
  iw1.load();
  ws.op(Instr::gt);
  const bool negative = iw1.value() < 0;
  ws.cj(!negative);
  iw1.load();
  ws.op(Instr::ldc, 16);
  ws.op(Instr::div);
  if (!negative) ws.op(Instr::adc, 1);
  m.store(iw1.value() / 16 + (negative ? 0 : 1));  // occam's / truncates toward zero, as C++'s
  ws.op(Instr::j);
  // P := (M * 16) - IW1: ldc 16; ldl M; mul; ldl IW1; sub; stl P
  ws.op(Instr::ldc, 16);
  m.load();
  ws.op(Instr::mul);
  iw1.load();
  ws.op(Instr::sub);
  p.store(m.value() * 16 - iw1.value());
  // VAL A IS A1 [P]: ldl P; <address>; wsubdb; stl A
  ws.charge(Cost::of(Instr::ldl, p.slot()) + table_address(ws, 17) + Cost::of(Instr::stl, a_ref.slot()));
  a_ref.preset(a1(p.value()));
  // Result := DSCALEB (A+(A*(((((((((((((W2*Q6)+Q5)*W2)+Q4)*W2)+Q3)*W2)+Q2)*W2)+Q1)*W2)+Q0)*W2)), M)
  const Fp<double> poly =
      (((((((((((((w2 * kQ6) + kQ5) * w2) + kQ4) * w2) + kQ3) * w2) + kQ2) * w2) + kQ1) * w2) + kQ0) * w2);
  const Fp<double> scaled = inmos_library::dscaleb(ws, a_ref + (a_ref * poly), m, 0);
  // ldlp Result; fpstnldb; j; j; j (out through the three IFs' ends, as occ21-asm shows)
  ws.charge(Cost::of(Instr::ldlp, result.slot()) + Cost::of(Instr::fpstnldb) + Cost::of(Instr::j) +
            Cost::of(Instr::j) + Cost::of(Instr::j));
  result.preset(scaled.value());
  return f.leave(result);
}

}  // namespace

Fp<double> DPOWER_body(Workspace& caller, double base, double expn) { return dpower_body(caller, base, expn); }

}  // namespace t800emu::kernels
