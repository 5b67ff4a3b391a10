// REAL64OP (occam_kernels/maths/real64_op.cpp, forall/r64op.occ): its results bit for bit
// against the host's IEEE double arithmetic (round to nearest) for all four operations over many
// operand pairs, its NaNs as r64op.occ defines them, and one Add and one Div path summed by hand.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/real64_op.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using kernels::inmos_library::Real64Op;
using t800::Instr;
using t800::MemoryConfig;
using t800::Workspace;

namespace {

struct Call {
  std::uint64_t bits;
  std::uint64_t cycles;
};

Call run(double x, Real64Op op, double y) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const auto r = kernels::inmos_library::real64_op(ws, x, op, y);
  return {std::bit_cast<std::uint64_t>(r.value()), m.p.pending()};
}

constexpr std::uint64_t kSignBit = 0x8000'0000'0000'0000ull;
constexpr std::uint64_t kExpMask = 0x7FF0'0000'0000'0000ull;
constexpr std::uint64_t kFracMask = 0x000F'FFFF'FFFF'FFFFull;
bool is_inf_or_nan(std::uint64_t b) { return (b & kExpMask) == kExpMask; }
bool is_nan(std::uint64_t b) { return is_inf_or_nan(b) && (b & kFracMask) != 0; }

// nan32.inc: the T800's NaNs.
constexpr std::uint64_t kZeroZeroDivNaN = 0x7FF8'0000'0000'0000ull;
constexpr std::uint64_t kInfInfDivNaN = 0x7FF4'0000'0000'0000ull;
constexpr std::uint64_t kZeroInfMulNaN = 0x7FF2'0000'0000'0000ull;
constexpr std::uint64_t kAddSubInfInfNaN = 0x7FF1'0000'0000'0000ull;

// What r64op.occ:99-259 returns when an operand is a NaN or the result is invalid, written from
// the source's guards (not from the transliteration): Y is -Y for Sub; a NaN operand comes back
// unchanged for Add/Sub (the larger fraction if both are NaNs), with the product's sign for
// Mul/Div; the invalid operations give the T800's NaNs.
std::uint64_t source_nan(std::uint64_t x, Real64Op op, std::uint64_t y) {
  if (op == Real64Op::sub) y ^= kSignBit;
  const bool add_sub = op == Real64Op::add || op == Real64Op::sub;
  const std::uint64_t sign = (x ^ y) & kSignBit;
  if (is_nan(x) || is_nan(y)) {
    std::uint64_t a;
    if (is_nan(x) && is_nan(y)) a = (x & kFracMask) < (y & kFracMask) ? y : x;
    else if (is_inf_or_nan(x) && is_inf_or_nan(y)) a = (x & kFracMask) < (y & kFracMask) ? y : x;  // a NaN and an inf
    else a = is_nan(x) ? x : y;
    return add_sub ? a : (a & ~kSignBit) | sign;
  }
  if (is_inf_or_nan(x) && is_inf_or_nan(y)) return op == Real64Op::div ? kInfInfDivNaN : kAddSubInfInfNaN;  // inf - inf, inf / inf
  if (op == Real64Op::mul) return kZeroInfMulNaN;                                                          // 0 * inf
  return kZeroZeroDivNaN;                                                                                   // 0 / 0
}

// The host's IEEE double arithmetic, round to nearest (the x86-64 SSE2 default; nothing in the
// tests changes the rounding mode), for a result that is not a NaN.
std::uint64_t host(std::uint64_t xb, Real64Op op, std::uint64_t yb) {
  volatile double x = std::bit_cast<double>(xb), y = std::bit_cast<double>(yb);
  double r = 0;
  switch (op) {
    case Real64Op::add: r = x + y; break;
    case Real64Op::sub: r = x - y; break;
    case Real64Op::mul: r = x * y; break;
    case Real64Op::div: r = x / y; break;
  }
  return std::bit_cast<std::uint64_t>(r);
}

std::uint64_t expected(std::uint64_t x, Real64Op op, std::uint64_t y) {
  const std::uint64_t h = host(x, op, y);
  if (is_nan(x) || is_nan(y) || is_nan(h)) return source_nan(x, op, y);
  return h;
}

// Operands: random bit patterns (all exponents, so NaNs and infinities about 1 in 2048), small
// exponents (denormals, underflow), exponents close together (cancellation, exponent
// differences across the alignment branches 0, 1-32, 33-42, 43-54, > 54), exponents near the
// ends (overflow, results denormal or lost), and a list of special values.
std::vector<std::uint64_t> special_values() {
  std::vector<std::uint64_t> v = {0, 1, 2, 0x000F'FFFF'FFFF'FFFFull, 0x0008'0000'0000'0000ull, 0x0010'0000'0000'0000ull,
                                  0x0010'0000'0000'0001ull, 0x3FF0'0000'0000'0000ull, 0x3FF0'0000'0000'0001ull,
                                  0x3FEF'FFFF'FFFF'FFFFull, 0x4000'0000'0000'0000ull, 0x7FEF'FFFF'FFFF'FFFFull,
                                  0x7FE0'0000'0000'0000ull, 0x3CA0'0000'0000'0000ull, 0x7FF0'0000'0000'0000ull,
                                  0x7FF8'0000'0000'0000ull, 0x7FF0'0000'0000'0001ull, 0x7FF4'0000'1234'5678ull,
                                  0x7FFF'FFFF'FFFF'FFFFull, 0x0000'0000'FFFF'FFFFull, 0x0000'0001'0000'0000ull};
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) v.push_back(v[i] | kSignBit);
  return v;
}

std::uint64_t with_exponent(std::uint64_t frac_and_sign, std::uint64_t exp) {
  return (frac_and_sign & (kSignBit | kFracMask)) | (exp << 52);
}

struct Mismatch {
  std::uint64_t x, y, got, want;
  int op;
};

void check_pairs(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& pairs, int& checked,
                 std::vector<Mismatch>& bad) {
  for (const auto& [x, y] : pairs) {
    for (int o = 0; o < 4; ++o) {
      const auto op = static_cast<Real64Op>(o);
      const std::uint64_t got = run(std::bit_cast<double>(x), op, std::bit_cast<double>(y)).bits;
      const std::uint64_t want = expected(x, op, y);
      ++checked;
      if (got != want && bad.size() < 10) bad.push_back({x, y, got, want, o});
    }
  }
}

void report(const std::vector<Mismatch>& bad) {
  for (const Mismatch& m : bad)
    UNSCOPED_INFO(std::hex << "op " << m.op << " x " << m.x << " y " << m.y << " got " << m.got << " want " << m.want);
}

struct Step {
  Instr op;
  int prefixes = 0;
  std::uint64_t extra = 0;  // the n of a shift or norm (t800-timing.md §2b)
};
using Path = std::vector<Step>;
std::uint64_t sum(const Path& p) {
  std::uint64_t s = 0;
  for (const Step& st : p) s += cyc(st.op) + static_cast<std::uint64_t>(st.prefixes) * kPrefix + st.extra;
  return s;
}
Path operator+(Path a, const Path& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("maths library: REAL64OP: Add, Sub, Mul, Div are the host's IEEE double results bit for bit", "[maths][real64op]") {
  std::mt19937_64 rng(20261218);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;
  for (int i = 0; i < 3000; ++i) pairs.emplace_back(rng(), rng());
  for (int i = 0; i < 1500; ++i) {  // denormals and tiny normals against anything small
    pairs.emplace_back(with_exponent(rng(), rng() % 3), with_exponent(rng(), rng() % 60));
    pairs.emplace_back(with_exponent(rng(), rng() % 60), with_exponent(rng(), rng() % 3));
  }
  for (int i = 0; i < 3000; ++i) {  // exponent differences 0 .. 70, either way round
    const std::uint64_t e = 100 + rng() % 1800, d = rng() % 71;
    const std::uint64_t a = with_exponent(rng(), e), b = with_exponent(rng(), e + d);
    pairs.emplace_back(a, b);
    pairs.emplace_back(b, a);
  }
  for (int i = 0; i < 1000; ++i) {  // cancellation: y = x with its last bits changed
    const std::uint64_t x = with_exponent(rng(), 1 + rng() % 2046);
    pairs.emplace_back(x, (x ^ (rng() % 0x1'0000'0000ull)) ^ ((rng() & 1) ? kSignBit : 0));
    pairs.emplace_back(x, (x ^ (rng() & 0xF)));
  }
  for (int i = 0; i < 2000; ++i) {  // products and quotients overflowing, underflowing, denormal
    const std::uint64_t ex = rng() % 2047, ey = (rng() & 1) ? 2046 - (rng() % 1100) : rng() % 1100;
    pairs.emplace_back(with_exponent(rng(), ex), with_exponent(rng(), ey));
  }
  for (int i = 0; i < 1000; ++i) {  // results near the denormal boundary: exponents summing to ~1023
    const std::uint64_t ex = 1 + rng() % 1022, ey = 1023 - ex + 1 + (rng() % 60) - 30;
    pairs.emplace_back(with_exponent(rng(), ex), with_exponent(rng(), ey % 2047));
    pairs.emplace_back(with_exponent(rng(), ex + 1000), with_exponent(rng(), (ex + 1000 + 1023 + (rng() % 60) - 30) % 2047));
  }
  const auto special = special_values();
  for (std::uint64_t a : special)
    for (std::uint64_t b : special) pairs.emplace_back(a, b);
  int checked = 0;
  std::vector<Mismatch> bad;
  check_pairs(pairs, checked, bad);
  INFO(checked << " operations checked");
  report(bad);
  CHECK(bad.empty());
  CHECK(checked > 60000);
}

TEST_CASE("maths library: REAL64OP: NaNs and infinities as r64op.occ defines them", "[maths][real64op]") {
  const double inf = std::numeric_limits<double>::infinity();
  const auto bits = [](double x, Real64Op op, double y) { return run(x, op, y).bits; };
  CHECK(bits(inf, Real64Op::sub, inf) == kAddSubInfInfNaN);
  CHECK(bits(inf, Real64Op::add, -inf) == kAddSubInfInfNaN);
  CHECK(bits(-inf, Real64Op::div, inf) == kInfInfDivNaN);
  CHECK(bits(0.0, Real64Op::mul, -inf) == kZeroInfMulNaN);
  CHECK(bits(inf, Real64Op::mul, 0.0) == kZeroInfMulNaN);
  CHECK(bits(-0.0, Real64Op::div, 0.0) == kZeroZeroDivNaN);
  CHECK(bits(-1.0, Real64Op::div, 0.0) == 0xFFF0'0000'0000'0000ull);  // signed infinity
  CHECK(bits(5.0, Real64Op::div, -inf) == kSignBit);                  // -0
  // A signalling NaN is not quieted (the host would set its quiet bit): passed on, with the
  // product's sign for Mul/Div, -Y for Sub.
  const double snan = std::bit_cast<double>(0x7FF0'0000'0000'0001ull);
  CHECK(bits(snan, Real64Op::add, 1.0) == 0x7FF0'0000'0000'0001ull);
  CHECK(bits(1.0, Real64Op::sub, snan) == 0xFFF0'0000'0000'0001ull);
  CHECK(bits(-2.0, Real64Op::mul, snan) == 0xFFF0'0000'0000'0001ull);
  const double big = std::bit_cast<double>(0x7FF8'0000'0000'0005ull), small = std::bit_cast<double>(0x7FF0'0000'0000'0007ull);
  CHECK(bits(small, Real64Op::add, big) == 0x7FF8'0000'0000'0005ull);  // the larger fraction
  CHECK(bits(big, Real64Op::div, -small) == 0xFFF8'0000'0000'0005ull);
  CHECK(bits(0x1p1023, Real64Op::mul, 2.0) == 0x7FF0'0000'0000'0000ull);  // overflow to infinity
}

// Common to both paths: the call, the unpacking, the operand tests of two normal operands.
// Slots above 15 (X 18, Op 19, Yp 20, Result[hi] 16, ajw 17) take one pfix; ldc 20 one, ldc
// 2047 and ldc 1024 two, negative operands one nfix.
namespace {
Path entry_and_unpack(bool sub) {
  Path p = {{Instr::call, 2}, {Instr::ajw, 1}, {Instr::ldc, 1}, {Instr::ldpi}, {Instr::stl},  // call #400; ajw -17; ldc L4-L6; ldpi; stl 14
            // IF (Op < 0) OR (3 < Op): ldc 0; ldl Op; gt; eqc 0; cj; ldl Op; ldc 3; gt; cj taken
            {Instr::ldc}, {Instr::ldl, 1}, {Instr::gt}, {Instr::eqc}, {Instr::cj_not_taken}, {Instr::ldl, 1}, {Instr::ldc},
            {Instr::gt}, {Instr::cj_taken},
            // IF Op = Sub
            {Instr::ldl, 1}, {Instr::eqc}};
  if (sub) p = p + Path{{Instr::cj_not_taken}, {Instr::mint}, {Instr::ldl, 1}, {Instr::ldnl}, {Instr::xor_}, {Instr::stl}, {Instr::j}};
  else p = p + Path{{Instr::cj_taken}, {Instr::ldl, 1}, {Instr::ldnl}, {Instr::stl}, {Instr::j}};
  return p + Path{
                 {Instr::ldl, 1}, {Instr::ldnl}, {Instr::stl},  // Y [lo] := Yp [lo]
                 // Xfrac := SHIFTLEFT (X [hi], X [lo], 11); Yfrac := SHIFTLEFT (Y [hi], Yp [lo], 11)
                 {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldc}, {Instr::lshl_base, 0, 11},
                 {Instr::stl}, {Instr::stl},
                 {Instr::ldl}, {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldc}, {Instr::lshl_base, 0, 11}, {Instr::stl}, {Instr::stl},
                 // Xexp := (X [hi] >> 20) /\ #7FF; Yexp
                 {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldc, 1}, {Instr::shr_base, 0, 20}, {Instr::ldc, 2}, {Instr::and_},
                 {Instr::stl},
                 {Instr::ldl}, {Instr::ldc, 1}, {Instr::shr_base, 0, 20}, {Instr::ldc, 2}, {Instr::and_}, {Instr::stl},
                 {Instr::ldc}, {Instr::stl}, {Instr::ldc}, {Instr::stl},  // Ans [lo] := 0; Carry := 0
                 // (Xexp <> DRealExp) AND (Yexp <> DRealExp): ldc #7FF; ldl; diff; cj, twice
                 {Instr::ldc, 2}, {Instr::ldl}, {Instr::diff}, {Instr::cj_not_taken}, {Instr::ldc, 2}, {Instr::ldl},
                 {Instr::diff}, {Instr::cj_not_taken},
                 // (Xexp <> 0) AND (Yexp <> 0)
                 {Instr::ldl}, {Instr::cj_not_taken}, {Instr::ldl}, {Instr::cj_not_taken},
                 // Carry := 1; the two implicit MSBs; j L14; L14: j L12
                 {Instr::ldc}, {Instr::stl}, {Instr::mint}, {Instr::ldl}, {Instr::or_}, {Instr::stl}, {Instr::mint},
                 {Instr::ldl}, {Instr::or_}, {Instr::stl}, {Instr::j}, {Instr::j},
                 // IF Carry = 0: ldl; eqc 0; cj taken (work to do); Op < Mul: ldc 2; ldl Op; gt
                 {Instr::ldl}, {Instr::eqc}, {Instr::cj_taken}, {Instr::ldc}, {Instr::ldl, 1}, {Instr::gt}};
}
// Round (round bit clear) and pack, the result, the return.
Path pack_round_bit_clear() {
  return {{Instr::ldc, 2}, {Instr::ldl}, {Instr::gt}, {Instr::cj_not_taken},  // IF Xexp < DRealExp
          // Places := Xfrac [lo]; Xfrac := SHIFTRIGHT (Xfrac [hi] /\ (~Sign), Xfrac [lo], 11)
          {Instr::ldl}, {Instr::stl}, {Instr::mint}, {Instr::not_}, {Instr::ldl}, {Instr::and_}, {Instr::ldl}, {Instr::ldc},
          {Instr::lshr_base, 0, 11}, {Instr::stl}, {Instr::stl},
          // Carry, Xexp := SHIFTRIGHT (Xexp, 0, 12); Xfrac [hi] := Xfrac [hi] \/ Xexp
          {Instr::ldl}, {Instr::ldc}, {Instr::ldc}, {Instr::lshr_base, 0, 12}, {Instr::stl}, {Instr::stl}, {Instr::ldl},
          {Instr::ldl}, {Instr::or_}, {Instr::stl},
          // IF (Places /\ DRealRBit) = 0: ldc #400; ldl; and; cj taken
          {Instr::ldc, 2}, {Instr::ldl}, {Instr::and_}, {Instr::cj_taken},
          // Result := Ans [hi] \/ Xfrac [hi], Xfrac [lo]; j L104; L104: j L61
          {Instr::ldl}, {Instr::ldl}, {Instr::or_}, {Instr::stl, 1}, {Instr::ldl}, {Instr::stl}, {Instr::j}, {Instr::j},
          // RESULT Result: ldlp 15; fpldnldb; ajw 17; ret
          {Instr::ldlp}, {Instr::fpldnldb}, {Instr::ajw, 1}, {Instr::ret}};
}
}  // namespace

TEST_CASE("maths library: REAL64OP: 1.5 + 0.25 and 1.0 / 2.0 cost the hand-summed sequences of their paths", "[maths][real64op][costs]") {
  // 1.5 + 0.25: Places = 1023 - 1021 = 2, shift Y by 2 (the short branch), same signs, no carry.
  const Path add = entry_and_unpack(false) + Path{
      {Instr::cj_not_taken},                                                                       // Op < Mul
      {Instr::ldl}, {Instr::ldl}, {Instr::sub}, {Instr::stl},                                       // Places := Xexp - Yexp
      {Instr::ldl}, {Instr::eqc}, {Instr::cj_taken},                                                // Places = 0
      {Instr::ldl}, {Instr::ldc}, {Instr::gt}, {Instr::cj_not_taken},                               // Places > 0
      {Instr::ldl}, {Instr::ldc, 1}, {Instr::gt}, {Instr::cj_taken},                                // Places > 42
      {Instr::ldl}, {Instr::ldc}, {Instr::ldl}, {Instr::lshr_base, 0, 2}, {Instr::stl}, {Instr::stl},  // Carry, Guard := SHIFTRIGHT (Yfrac [lo], 0, 2)
      {Instr::ldl}, {Instr::ldc, 1}, {Instr::gt}, {Instr::cj_taken},                                // Places > 32
      {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::lshr_base, 0, 2}, {Instr::stl}, {Instr::stl}, {Instr::j},  // Yfrac >> 2
      {Instr::j},                                                                                  // L68: j L65
      {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldl}, {Instr::xor_}, {Instr::mint}, {Instr::and_}, {Instr::eqc},
      {Instr::cj_not_taken},                                                                       // same signs
      {Instr::mint}, {Instr::ldl, 1}, {Instr::ldnl}, {Instr::and_}, {Instr::stl},                   // Ans [hi] := X [hi] /\ Sign
      {Instr::ldc}, {Instr::ldl}, {Instr::ldl}, {Instr::lsum}, {Instr::stl}, {Instr::stl},          // LONGSUM lo
      {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::lsum}, {Instr::stl}, {Instr::stl},          // LONGSUM hi
      {Instr::ldl}, {Instr::cj_taken},                                                              // Carry <> 0
      {Instr::ldl}, {Instr::eqc}, {Instr::cj_taken},                                                // Xexp = 1
      {Instr::j}, {Instr::j}} + pack_round_bit_clear();                                             // L82: j L80; L80: j L63
  // RealIDiv as real_idiv.cpp's caller and body: the parameters, call #400, ajw -8, the digit's
  // test and LONGDIV, then either the products and differences (quotient 2^31, no add-back) or
  // the zero digit, the results.
  const Path idiv_head = {{Instr::ldlp}, {Instr::stl}, {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::call, 2},
                          {Instr::ajw, 1}, {Instr::ldl}, {Instr::ldnl}, {Instr::ldl}, {Instr::diff}, {Instr::eqc},
                          {Instr::cj_taken}, {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::ldnl}, {Instr::ldiv},
                          {Instr::stl}, {Instr::stl}, {Instr::j}, {Instr::ldl}};
  const Path idiv_tail = {{Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::ajw}, {Instr::ret}, {Instr::stl}, {Instr::stl}, {Instr::stl}};
  const Path idiv_digit = idiv_head + Path{
      {Instr::cj_not_taken}, {Instr::ldc}, {Instr::ldl}, {Instr::ldnl}, {Instr::ldl}, {Instr::lmul}, {Instr::stl}, {Instr::stl},
      {Instr::ldl}, {Instr::ldl}, {Instr::ldnl}, {Instr::ldl}, {Instr::lmul}, {Instr::stl}, {Instr::stl},
      {Instr::ldc}, {Instr::ldl}, {Instr::ldl}, {Instr::ldiff}, {Instr::stl}, {Instr::stl},
      {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::ldiff}, {Instr::stl}, {Instr::stl},
      {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::ldiff}, {Instr::stl}, {Instr::stl},
      {Instr::ldl}, {Instr::mint}, {Instr::and_}, {Instr::cj_taken}, {Instr::j}} + idiv_tail;
  const Path idiv_zero = idiv_head + Path{{Instr::cj_taken}, {Instr::ldl}, {Instr::stl}, {Instr::ldl}, {Instr::stl}, {Instr::j}} + idiv_tail;
  // 1.0 / 2.0: quotient digit 2^31, remainder 0; normalise by 0 places; in range.
  const Path div = entry_and_unpack(false) + Path{
      {Instr::cj_taken},                                                                           // Op < Mul: no
      {Instr::ldl, 1}, {Instr::ldnl}, {Instr::ldl}, {Instr::xor_}, {Instr::mint}, {Instr::and_}, {Instr::stl},  // Ans [hi]
      {Instr::ldl, 1}, {Instr::eqc}, {Instr::cj_taken},                                             // Op = Mul: no
      {Instr::ldl}, {Instr::ldl}, {Instr::sub}, {Instr::adc, 2}, {Instr::stl},                      // Xexp - Yexp + 1023
      {Instr::ldl}, {Instr::ldl}, {Instr::ldc}, {Instr::lshr_base, 0, 1}, {Instr::stl}, {Instr::stl},  // Xfrac >> 1
      {Instr::ldc}, {Instr::stl}} +                                                                // Guard := 0
      idiv_digit + Path{{Instr::ldc}, {Instr::stl}} + idiv_zero + Path{                           // Carry := 0
      {Instr::ldl}, {Instr::cj_taken}, {Instr::j},                                                  // Carry = 0; L96: j L94
      {Instr::ldl}, {Instr::ldl}, {Instr::norm_base, 0, 0}, {Instr::stl}, {Instr::stl}, {Instr::stl},  // NORMALISE: 0 places
      {Instr::ldl}, {Instr::ldc, 1}, {Instr::gt}, {Instr::cj_taken},                                // Places > 32
      {Instr::ldl}, {Instr::ldl}, {Instr::ldl}, {Instr::lshl_base, 0, 0}, {Instr::stl}, {Instr::stl},  // SHIFTLEFT by 0
      {Instr::ldl}, {Instr::ldl}, {Instr::sub}, {Instr::stl},                                       // Xexp := Xexp - Places
      {Instr::ldc, 2}, {Instr::ldl}, {Instr::gt}, {Instr::eqc}, {Instr::cj_taken},                  // Xexp >= DRealExp
      {Instr::ldl}, {Instr::ldc}, {Instr::gt}, {Instr::eqc}, {Instr::cj_taken},                     // Xexp > 0
      {Instr::j}} + pack_round_bit_clear();                                                         // L99: j L63
  const Call a = run(1.5, Real64Op::add, 0.25);
  const Call d = run(1.0, Real64Op::div, 2.0);
  INFO("Add " << sum(add) << ", Div " << sum(div) << " cycles");
  CHECK(std::bit_cast<double>(a.bits) == 1.75);
  CHECK(std::bit_cast<double>(d.bits) == 0.5);
  CHECK(a.cycles == sum(add));
  CHECK(d.cycles == sum(div));
}
