// IEEE32OP and REAL32OP (occam_kernels/maths/ieee32_op.cpp, forall/ie32op.occ V1.3): the
// results bit for bit against the host's IEEE 754 float arithmetic in each of the four round
// modes, over random bit patterns and the special operands (zeros of both signs, denormals,
// infinities, NaNs, overflow, underflow to a denormal); NaN results as ie32op.occ builds them;
// the Error flag; and the cycles of one Add and one Div path summed by hand from the
// instructions occ21-asm shows for ie32op.occ.
#include <catch2/catch.hpp>

#include <bit>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/ieee32_op.hpp"
#include "ieee32_op_paths.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using kernels::inmos_library::Ieee32Operation;
using kernels::inmos_library::RoundMode;
using t800::Instr;
using t800::MemoryConfig;
using t800::Workspace;

namespace {

using Bits = std::uint32_t;

struct Outcome {
  bool error;
  Bits result;
  std::uint64_t cycles;
};

Outcome run_op(Bits x, RoundMode mode, Ieee32Operation op, Bits y) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const auto r = kernels::inmos_library::ieee32_op(ws, x, mode, op, y);
  return {r.error, r.result, m.p.pending()};
}

// The host's float arithmetic in a round mode (IEEE 754; x86-64 SSE honours fesetround). The
// operands pass through volatile so that nothing is folded at compile time.
[[gnu::noinline]] Bits host_op(Bits xb, Ieee32Operation op, Bits yb, RoundMode mode) {
  const int saved = std::fegetround();
  int fe = FE_TONEAREST;
  switch (mode) {
    case RoundMode::zero: fe = FE_TOWARDZERO; break;
    case RoundMode::nearest: fe = FE_TONEAREST; break;
    case RoundMode::plus: fe = FE_UPWARD; break;
    case RoundMode::minus: fe = FE_DOWNWARD; break;
  }
  std::fesetround(fe);
  volatile float x = std::bit_cast<float>(xb), y = std::bit_cast<float>(yb);
  volatile float r = 0;
  switch (op) {
    case Ieee32Operation::add: r = x + y; break;
    case Ieee32Operation::sub: r = x - y; break;
    case Ieee32Operation::mul: r = x * y; break;
    case Ieee32Operation::div: r = x / y; break;
  }
  const float out = r;
  std::fesetround(saved);
  return std::bit_cast<Bits>(out);
}

constexpr Bits kSign = 0x8000'0000u;
bool is_nan(Bits b) { return (b & 0x7F80'0000u) == 0x7F80'0000u && (b & 0x007F'FFFFu) != 0; }
bool is_inf(Bits b) { return (b & 0x7FFF'FFFFu) == 0x7F80'0000u; }
bool is_zero(Bits b) { return (b & 0x7FFF'FFFFu) == 0; }
bool finite(Bits b) { return (b & 0x7F80'0000u) != 0x7F80'0000u; }

// nan32.inc
constexpr Bits kZeroZeroDivNaN = 0x7FC0'0000u, kInfInfDivNaN = 0x7FA0'0000u;
constexpr Bits kZeroInfMulNaN = 0x7F90'0000u, kAddSubInfInfNaN = 0x7F88'0000u;

// The NaN ie32op.occ defines for operands whose IEEE result is a NaN (its comments, lines
// 126, 166-228): the invalid operations give nan32.inc's NaN of that case; a NaN operand is
// passed on as it is (not made quiet, unlike the host), the one with the larger fraction if
// both are; * and / give it the sign of the product (X >< Y); - subtracts by flipping Y's sign
// first, so X - NaN passes on the NaN with its sign flipped.
Bits library_nan(Bits x, Ieee32Operation op, Bits y) {
  const bool mul_div = op == Ieee32Operation::mul || op == Ieee32Operation::div;
  if (op == Ieee32Operation::sub) y ^= kSign;
  const Bits product_sign = (x ^ y) & kSign;
  const Bits fx = x & 0x007F'FFFFu, fy = y & 0x007F'FFFFu;
  if (is_nan(x) && is_nan(y)) {
    const Bits larger = fy > fx ? y : x;
    return mul_div ? (larger & ~kSign) | product_sign : larger;
  }
  if (is_nan(x)) return mul_div ? x ^ (y & kSign) : x;
  if (is_nan(y)) return mul_div ? y ^ (x & kSign) : y;
  if (op == Ieee32Operation::div) return is_zero(x) ? kZeroZeroDivNaN : kInfInfDivNaN;
  if (op == Ieee32Operation::mul) return kZeroInfMulNaN;
  return kAddSubInfInfNaN;
}

// x op y in double: exact for + - * of floats; a float quotient below 2^128 stays below it
// (it differs from 2^128 by far more than double's rounding). So |result| >= 2^128 is overflow
// whatever the round mode.
double exact_in_double(Bits xb, Ieee32Operation op, Bits yb) {
  const double x = std::bit_cast<float>(xb), y = std::bit_cast<float>(yb);
  switch (op) {
    case Ieee32Operation::add: return x + y;
    case Ieee32Operation::sub: return x - y;
    case Ieee32Operation::mul: return x * y;
    case Ieee32Operation::div: return x / y;
  }
  return 0;
}

// Error (ie32op.occ): an operand infinite or NaN, a division by zero, or overflow; not
// underflow or an inexact result.
bool expected_error(Bits x, Ieee32Operation op, Bits y, Bits host) {
  if (!finite(x) || !finite(y)) return true;
  if (op == Ieee32Operation::div && is_zero(y)) return true;
  return is_inf(host) || std::fabs(exact_in_double(x, op, y)) >= 0x1p128;
}

struct Tally {
  int checked = 0, mismatched = 0, nans = 0;
};

void check_pair(Bits x, Ieee32Operation op, Bits y, RoundMode mode, Tally& t) {
  const Outcome o = run_op(x, mode, op, y);
  const Bits host = host_op(x, op, y, mode);
  ++t.checked;
  bool ok = true;
  if (is_nan(host)) {
    ++t.nans;
    ok = is_nan(o.result) && o.result == library_nan(x, op, y);
  } else {
    ok = o.result == host;
  }
  ok = ok && o.error == expected_error(x, op, y, host);
  if (!ok) {
    ++t.mismatched;
    if (t.mismatched <= 5) {
      UNSCOPED_INFO("x " << std::hex << x << " op " << static_cast<int>(op) << " y " << y << " mode "
                         << static_cast<int>(mode) << ": library " << o.result << " error " << o.error
                         << ", host " << host << std::dec);
    }
  }
}

// Operands that reach every branch: zeros, the smallest and largest denormals, the smallest
// and largest normals, ones and near-ones, infinities, quiet and signalling NaNs.
std::vector<Bits> special_operands() {
  const std::vector<Bits> magnitudes = {
      0x0000'0000u, 0x0000'0001u, 0x0000'0002u, 0x0000'0003u, 0x0040'0000u, 0x007F'FFFFu, 0x0080'0000u,
      0x0080'0001u, 0x0100'0000u, 0x0C00'0000u, 0x3F80'0000u, 0x3F80'0001u, 0x3F7F'FFFFu, 0x3FC0'0000u,
      0x4040'0000u, 0x4B80'0000u, 0x5F00'0000u, 0x7E80'0000u, 0x7F00'0000u, 0x7F7F'FFFFu, 0x7F80'0000u,
      0x7F80'0001u, 0x7FC0'0000u, 0x7FFF'FFFFu, 0x7FA0'0000u, 0x3380'0000u, 0x3300'0000u, 0x0B80'0000u};
  std::vector<Bits> out;
  for (Bits m : magnitudes) {
    out.push_back(m);
    out.push_back(m | kSign);
  }
  return out;
}

constexpr Ieee32Operation kOps[] = {Ieee32Operation::add, Ieee32Operation::sub, Ieee32Operation::mul,
                                    Ieee32Operation::div};
constexpr RoundMode kModes[] = {RoundMode::nearest, RoundMode::zero, RoundMode::plus, RoundMode::minus};

}  // namespace

TEST_CASE("IEEE32OP: the host oracle honours the round mode", "[ieee32op]") {
  const Bits one = 0x3F80'0000u, tiny = 0x3000'0000u;  // 1 + 2^-31
  CHECK(host_op(one, Ieee32Operation::add, tiny, RoundMode::nearest) == one);
  CHECK(host_op(one, Ieee32Operation::add, tiny, RoundMode::plus) == one + 1);
  CHECK(host_op(one, Ieee32Operation::sub, tiny, RoundMode::minus) == 0x3F7F'FFFFu);
  CHECK(host_op(one, Ieee32Operation::sub, tiny, RoundMode::zero) == 0x3F7F'FFFFu);
}

TEST_CASE("IEEE32OP: every pair of special operands, all ops and round modes, bit for bit", "[ieee32op]") {
  Tally t;
  const std::vector<Bits> ops = special_operands();
  for (RoundMode mode : kModes) {
    for (Ieee32Operation op : kOps) {
      for (Bits x : ops) {
        for (Bits y : ops) check_pair(x, op, y, mode, t);
      }
    }
  }
  INFO(t.checked << " checked, " << t.nans << " NaN results");
  CHECK(t.mismatched == 0);
  CHECK(t.nans > 1000);
}

TEST_CASE("IEEE32OP: random bit patterns, all ops and round modes, bit for bit", "[ieee32op]") {
  std::mt19937 rng(20261218);
  std::uniform_int_distribution<Bits> any;
  // Random words, and words whose exponents lie close, so that additions cancel, products
  // underflow to denormals and overflow.
  std::uniform_int_distribution<int> exp_near(-3, 3);
  Tally t;
  for (RoundMode mode : kModes) {
    for (Ieee32Operation op : kOps) {
      for (int i = 0; i < 2500; ++i) {
        const Bits x = any(rng);
        Bits y = any(rng);
        check_pair(x, op, y, mode, t);
        // y with x's exponent +-3 (cancellation in add/sub)
        const int e = static_cast<int>((x >> 23) & 0xFF) + exp_near(rng);
        if (e > 0 && e < 255) y = (y & 0x807F'FFFFu) | static_cast<Bits>(e) << 23;
        check_pair(x, op, y, mode, t);
        // small exponents: denormal results; large: overflow
        check_pair(x & 0x87FF'FFFFu, op, y & 0x87FF'FFFFu, mode, t);
        check_pair(x | 0x7000'0000u, op, (y | 0x7000'0000u) & 0xFF7F'FFFFu, mode, t);
      }
    }
  }
  INFO(t.checked << " checked, " << t.nans << " NaN results");
  CHECK(t.mismatched == 0);
  CHECK(t.checked == 4 * 4 * 2500 * 4);
}

TEST_CASE("IEEE32OP: the invalid operations give nan32.inc's NaNs and set Error", "[ieee32op]") {
  const Bits inf = 0x7F80'0000u, zero = 0, one = 0x3F80'0000u;
  const auto r = [](Bits x, Ieee32Operation op, Bits y) { return run_op(x, RoundMode::nearest, op, y); };
  CHECK(r(zero, Ieee32Operation::div, zero).result == 0x7FC0'0000u);
  CHECK(r(zero, Ieee32Operation::div, zero).error);
  CHECK(r(inf, Ieee32Operation::div, inf | kSign).result == 0x7FA0'0000u);
  CHECK(r(zero, Ieee32Operation::mul, inf).result == 0x7F90'0000u);
  CHECK(r(inf, Ieee32Operation::mul, zero | kSign).result == 0x7F90'0000u);
  CHECK(r(inf, Ieee32Operation::sub, inf).result == 0x7F88'0000u);
  CHECK(r(inf, Ieee32Operation::add, inf | kSign).result == 0x7F88'0000u);
  // x / 0 is a signed infinity with Error; overflow sets Error, underflow does not
  CHECK(r(one | kSign, Ieee32Operation::div, zero).result == (inf | kSign));
  CHECK(r(one, Ieee32Operation::div, zero).error);
  CHECK(r(0x7F7F'FFFFu, Ieee32Operation::add, 0x7F7F'FFFFu).result == inf);
  CHECK(r(0x7F7F'FFFFu, Ieee32Operation::add, 0x7F7F'FFFFu).error);
  CHECK(r(0x0080'0000u, Ieee32Operation::mul, 0x3F00'0000u).result == 0x0040'0000u);
  CHECK_FALSE(r(0x0080'0000u, Ieee32Operation::mul, 0x3F00'0000u).error);
  // a signalling NaN is passed on as it is; the host makes it quiet
  CHECK(r(0x7F80'0001u, Ieee32Operation::add, one).result == 0x7F80'0001u);
  CHECK(host_op(0x7F80'0001u, Ieee32Operation::add, one, RoundMode::nearest) == 0x7FC0'0001u);
}

// ---- cycles summed by hand (the paths: ieee32_op_paths.hpp) --------------------------------

using namespace ieee32_op_paths;

TEST_CASE("IEEE32OP: 1.0 + 0.5 costs the add-magnitudes path summed by hand", "[ieee32op][cycles]") {
  const Path add = {
      {Instr::cj_not_taken, 0},                                                   // Op < Mul
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::sub, 0}, {Instr::stl, 0},         // Places := Xexp - Yexp (1)
      {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},                     // Places = 0
      {Instr::ldl, 0}, {Instr::ldc, 1}, {Instr::gt, 0}, {Instr::cj_taken, 0},     // Places > BitsPerWord
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::gt, 0}, {Instr::cj_not_taken, 0}, // Places > 0
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::lshr_base, 0, 1},
      {Instr::stl, 0}, {Instr::stl, 0}, {Instr::j, 0},                            // Yfrac, Guard := SHIFTRIGHT
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::xor_, 0}, {Instr::mint, 0}, {Instr::and_, 0},
      {Instr::eqc, 0}, {Instr::cj_not_taken, 0},                                  // same signs
      {Instr::mint, 0}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::stl, 0},       // Ans := X /\ Sign
      {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::lsum, 0},
      {Instr::stl, 0}, {Instr::stl, 0},                                           // LONGSUM
      {Instr::ldl, 0}, {Instr::cj_taken, 0},                                      // Carry <> 0: no
      {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},                     // Xexp = 1: no
      {Instr::j, 0}, {Instr::j, 0}};                                              // L67: j L65; L65: j L58
  const Path round = {{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::cj_taken, 0},  // round bit 0
                      {Instr::j, 0}};                                                             // L92: j L90
  const std::uint64_t expected = sum(kEntry + kRangeCheck + kUnpack + kBothNormal + kEvaluate + add + kPack + round + kFinish);
  const Outcome o = run_op(0x3F80'0000u, RoundMode::nearest, Ieee32Operation::add, 0x3F00'0000u);
  CHECK(o.result == 0x3FC0'0000u);
  CHECK_FALSE(o.error);
  CHECK(o.cycles == expected);
}

TEST_CASE("IEEE32OP: 1.0 / 3.0 costs the divide path summed by hand", "[ieee32op][cycles]") {
  const std::uint64_t expected = sum(divide_round_up_path());
  const Outcome o = run_op(0x3F80'0000u, RoundMode::nearest, Ieee32Operation::div, 0x4040'0000u);
  CHECK(o.result == 0x3EAA'AAABu);
  CHECK(o.cycles == expected);
}

TEST_CASE("REAL32OP: IEEE32OP with RN, called through its own frame", "[ieee32op][cycles]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const t800::Real32 x(ws, 1.0f), y(ws, 3.0f);
  const t800::Fp<float> r = kernels::inmos_library::real32_op(ws, x, Ieee32Operation::div, y);
  CHECK(std::bit_cast<Bits>(r.value()) == 0x3EAA'AAABu);
  // The caller: ldl Y; ldc 3; ldl X; call (two pfix). REAL32OP (occ21-asm on r32op.occ): ajw -3 (nfix);
  // ldl Y; stl 0; ldl Op; ldc RN; ldl X; IEEE32OP; stl dummy; stl answer; ldlp answer;
  // fpldnlsn; ajw 3; ret.
  const Path real32op = {{Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::call, 2}, {Instr::ajw, 1},
                         {Instr::ldl, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0},
                         {Instr::stl, 0}, {Instr::stl, 0}, {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
                         {Instr::ajw, 0}, {Instr::ret, 0}};
  const std::uint64_t ieee = run_op(0x3F80'0000u, RoundMode::nearest, Ieee32Operation::div, 0x4040'0000u).cycles;
  CHECK(m.p.pending() == sum(real32op) + ieee);
}
