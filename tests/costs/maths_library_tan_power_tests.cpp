// REAL32 TAN, ATAN2 and POWER (occam_kernels/maths/inmos_maths_tan.cpp, inmos_maths_atan.cpp,
// inmos_maths_power.cpp): their values against the C++ library within a stated ulp bound (the
// bound measured is printed), the special cases each occam source defines, and one path of each
// summed by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "ieee32_op_paths.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::Fp;
using t800::Instr;
using t800::MemoryConfig;
using t800::Real32;
using t800::Workspace;

namespace {

struct Call {
  float value;
  std::uint64_t cycles;
};

// One argument at slot 0 of a fresh caller: ldl x; the body.
Call call1(Fp<float> (*body)(Workspace&, float), float x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real32 v(ws, x);
  ws.op(Instr::ldl, v.slot());
  const Fp<float> r = body(ws, x);
  return {r.value(), m.p.pending()};
}
// Two arguments a, b at slots 0 and 1: ldl b; ldl a (a in A, b in B); the body.
Call call2(Fp<float> (*body)(Workspace&, float, float), float a, float b) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real32 va(ws, a), vb(ws, b);
  ws.op(Instr::ldl, vb.slot());
  ws.op(Instr::ldl, va.slot());
  const Fp<float> r = body(ws, a, b);
  return {r.value(), m.p.pending()};
}

double ulps(float r, double exact) {
  const float e = static_cast<float>(exact);
  const float ulp = std::nextafter(std::fabs(e), std::numeric_limits<float>::infinity()) - std::fabs(e);
  return std::fabs(static_cast<double>(r) - exact) / ulp;
}

constexpr double kUlpBound = 4.0;  // as maths_library_real32_tests.cpp

std::vector<float> grid(float lo, float hi, int n) {
  std::vector<float> out;
  for (int i = 0; i <= n; ++i) out.push_back(lo + (hi - lo) * static_cast<float>(i) / static_cast<float>(n));
  return out;
}

bool bits_equal(float a, std::uint32_t bits) { return std::bit_cast<std::uint32_t>(a) == bits; }
constexpr std::uint32_t kUndefinedNaN = 0x7F800010u, kInexactNaN = 0x7F800004u, kUnstableNaN = 0x7F800008u;
const float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::bit_cast<float>(0x7FC00001u);
const float kPi = std::bit_cast<float>(0x40490FDBu), kPiBy2 = std::bit_cast<float>(0x3FC90FDBu);

}  // namespace

// ---- values ----------------------------------------------------------------------------------

TEST_CASE("maths library: TAN matches std::tan within 4 ulp", "[maths][real32][tan]") {
  double worst = 0;
  float worst_x = 0;
  for (const auto& xs : {grid(-1.5f, 1.5f, 3001), grid(-100.0f, 100.0f, 4001), grid(-1e4f, 1e4f, 2001)}) {
    for (float x : xs) {
      const double u = ulps(call1(&kernels::TAN_body, x).value, std::tan(static_cast<double>(x)));
      if (u > worst) {
        worst = u;
        worst_x = x;
      }
    }
  }
  INFO("worst " << worst << " ulp at x = " << worst_x);
  CHECK(worst <= kUlpBound);
}

TEST_CASE("maths library: ATAN2 (U, V) matches std::atan2 (V, U) within 4 ulp in all four quadrants", "[maths][real32][atan2]") {
  double worst = 0;
  float wu = 0, wv = 0;
  const std::vector<float> axis = grid(-20.0f, 20.0f, 160);
  for (float u : axis) {
    for (float v : axis) {
      if (u == 0.0f) continue;  // U = 0: the constants, below
      const double u_ulp = ulps(call2(&kernels::ATAN2_body, u, v).value, std::atan2(static_cast<double>(v), u));
      if (u_ulp > worst) {
        worst = u_ulp;
        wu = u;
        wv = v;
      }
    }
  }
  for (float u : {1e-30f, -1e-30f, 3e30f, -3e30f, 1e-40f}) {
    for (float v : {1e-30f, -2e-25f, 5e30f, -1.0f, 1e-41f}) {
      worst = std::max(worst, ulps(call2(&kernels::ATAN2_body, u, v).value, std::atan2(static_cast<double>(v), u)));
    }
  }
  INFO("worst " << worst << " ulp at U = " << wu << ", V = " << wv);
  CHECK(worst <= kUlpBound);
}

// ---- special cases, as the occam source defines them ------------------------------------------

TEST_CASE("maths library: TAN of a NaN is the NaN, of an infinity undefined.NaN, beyond TMax inexact.NaN", "[maths][real32][tan]") {
  CHECK(bits_equal(call1(&kernels::TAN_body, kNaN).value, 0x7FC00001u));
  CHECK(bits_equal(call1(&kernels::TAN_body, kInf).value, kUndefinedNaN));
  CHECK(bits_equal(call1(&kernels::TAN_body, -kInf).value, kUndefinedNaN));
  CHECK(bits_equal(call1(&kernels::TAN_body, 1e6f).value, kInexactNaN));  // ABS (X) > TMax (102943.7)
  CHECK(bits_equal(call1(&kernels::TAN_body, -103000.0f).value, kInexactNaN));
  CHECK(ulps(call1(&kernels::TAN_body, 102000.0f).value, std::tan(102000.0)) <= kUlpBound);
  CHECK(bits_equal(call1(&kernels::TAN_body, 0.0f).value, 0u));
  // XNum = Zero with N odd (unstable.NaN, tanfl.occ:80-81) needs XWork = 0 with X = N pi/2,
  // N odd: no REAL32 is an odd multiple of pi/2, so no argument reaches it.
  CHECK(kUnstableNaN == 0x7F800008u);
}

TEST_CASE("maths library: ATAN2 passes NaNs on through REAL32OP (U, Add, V)", "[maths][real32][atan2]") {
  CHECK(bits_equal(call2(&kernels::ATAN2_body, kNaN, 1.0f).value, 0x7FC00001u));
  CHECK(bits_equal(call2(&kernels::ATAN2_body, -2.0f, kNaN).value, 0x7FC00001u));
  // both NaN: IEEE32OP returns the one with the larger fraction
  CHECK(bits_equal(call2(&kernels::ATAN2_body, std::bit_cast<float>(0x7F800003u), std::bit_cast<float>(0x7FC00000u)).value,
                   0x7FC00000u));
  CHECK(bits_equal(call2(&kernels::ATAN2_body, std::bit_cast<float>(0x7FC00005u), std::bit_cast<float>(0x7F800001u)).value,
                   0x7FC00005u));
}

TEST_CASE("maths library: ATAN2's zeros, infinities and quadrants as atanfl.occ defines them", "[maths][real32][atan2]") {
  // both infinite, both zero: undefined.NaN (C's atan2 gives +-pi/4, +-3pi/4, +-0, +-pi)
  for (float u : {kInf, -kInf}) {
    for (float v : {kInf, -kInf}) CHECK(bits_equal(call2(&kernels::ATAN2_body, u, v).value, kUndefinedNaN));
  }
  for (float u : {0.0f, -0.0f}) {
    for (float v : {0.0f, -0.0f}) CHECK(bits_equal(call2(&kernels::ATAN2_body, u, v).value, kUndefinedNaN));
    CHECK(call2(&kernels::ATAN2_body, u, 3.0f).value == kPiBy2);
    CHECK(call2(&kernels::ATAN2_body, u, kInf).value == kPiBy2);
    CHECK(call2(&kernels::ATAN2_body, u, -1e-30f).value == -kPiBy2);
  }
  // the four quadrants' signs
  CHECK(call2(&kernels::ATAN2_body, 1.0f, 1.0f).value > 0.0f);
  CHECK(call2(&kernels::ATAN2_body, -1.0f, 1.0f).value > kPiBy2);
  CHECK(call2(&kernels::ATAN2_body, -1.0f, -1.0f).value < -kPiBy2);
  CHECK(call2(&kernels::ATAN2_body, 1.0f, -1.0f).value < 0.0f);
  // U < 0 and V = +-0: Pi + ATAN (+-0 / U) = Pi for both zeros (C: +pi, -pi); U > 0: ATAN of the
  // quotient's zero, whose sign ATAN does not keep (C: +0, -0)
  CHECK(call2(&kernels::ATAN2_body, -2.0f, 0.0f).value == kPi);
  CHECK(call2(&kernels::ATAN2_body, -2.0f, -0.0f).value == kPi);
  CHECK(bits_equal(call2(&kernels::ATAN2_body, 2.0f, -0.0f).value, 0u));
  // an infinite U with a finite V, a finite U with an infinite V
  CHECK(bits_equal(call2(&kernels::ATAN2_body, kInf, -5.0f).value, 0u));
  CHECK(call2(&kernels::ATAN2_body, -kInf, 5.0f).value == kPi);
  CHECK(call2(&kernels::ATAN2_body, -kInf, -5.0f).value == -kPi);
  CHECK(call2(&kernels::ATAN2_body, 7.0f, -kInf).value == -kPiBy2);
  CHECK(call2(&kernels::ATAN2_body, -7.0f, kInf).value == kPiBy2);  // Pi + ATAN (-Inf)
  // V / U overflows to infinity, unchecked (atanfl.occ:175): ATAN (Inf) = PiBy2
  CHECK(call2(&kernels::ATAN2_body, 1e-30f, 1e30f).value == kPiBy2);
}

// ---- cycles, summed by hand ------------------------------------------------------------------

namespace {

using ieee32_op_paths::Path;
using ieee32_op_paths::sum;

// The model's pieces (maths_library_real32_tests.cpp; docs/cost-model.md rules 1-19), all slots
// below 16.
const Path kLoadLocal = {{Instr::ldlp, 0}, {Instr::fpldnlsn, 0}};
const Path kLoadConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlsn, 0}};
const Path kAddConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladdsn, 0}};
const Path kMulConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmulsn, 0}};
const Path kMulLocal = {{Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0}};
const Path kAddLocal = {{Instr::ldlp, 0}, {Instr::fpldnladdsn, 0}};
const Path kStore = {{Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::fpchkerr, 0}};
const Path kAbs = {{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}};
const Path kFarCall = {{Instr::call, 2}};
const Path kNearCall = {{Instr::call, 1}};
const Path kEnter = {{Instr::ajw, 1}};
const Path kLeave = {{Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};
const Path kNotFinite = kLoadLocal + Path{{Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}};
const Path kGreaterConstFalse = kLoadLocal + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};
const Path kNegativeFalse = Path{{Instr::fpldzerosn, 0}} + kLoadLocal + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};

// IEEE32OP (+0, Div, 1.0): X is zero, Y is not: Ans := (X >< Y) /\ Sign; Carry = 0, so
// Result := Ans (ie32op.occ:111-131, 233-236; occ21-asm).
Path ieee32_zero_divided() {
  using namespace ieee32_op_paths;
  const Path cases = {{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},   // Xexp <> RealExp
                      {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},   // Yexp <> RealExp
                      {Instr::ldl, 0}, {Instr::cj_taken, 0},                                          // Xexp <> 0: no
                      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::or_, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},  // X zero
                      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::or_, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},      // Y not zero
                      {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::cj_taken, 0},         // Op < Mul: no
                      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::xor_, 0}, {Instr::mint, 0}, {Instr::and_, 0},
                      {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}, {Instr::j, 0}};                  // j L14; L14: j L11; L11: j L9
  const Path answer = {{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},                    // Carry = 0
                       {Instr::ldl, 0}, {Instr::stl, 0}, {Instr::j, 0},                               // Result := Ans
                       {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};
  return kEntry + kRangeCheck + kUnpack + cases + answer;
}

}  // namespace

// TAN (0.0): finite, below TMax, N = 0 (even): RWork := REAL32OP (XNum, Div, XDen) with XNum = 0.
// TAN frame: RWork 0, XWork 1, XNum 2, XDen 3, G 4, Even 5, N 6, Iptr 7, X 8.
TEST_CASE("maths library: TAN (0.0) costs the hand-summed instruction sequence of its path", "[maths][real32][tan][costs]") {
  const Path reduce = kLoadLocal + kMulConst +                                           // X * TwoOverPi
                      Path{{Instr::fprtoi32, 0}, {Instr::ldlp, 0}, {Instr::fpstnli32, 0}} +  // N := INT32 ROUND
                      kLoadLocal + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur32tor64, 0},
                                        {Instr::ldlp, 0}, {Instr::fpi32tor64, 0},
                                        {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0}, {Instr::fpsub, 0},
                                        {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur64tor32, 0}} +
                      kStore;                                                            // XWork :=
  const Path even = {{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::eqc, 0}, {Instr::stl, 0}};
  const Path g = kLoadLocal + kMulLocal + kStore;                                        // G := XWork * XWork
  const Path xnum = kLoadConst + kMulLocal + kMulLocal + kAddLocal + kStore;             // ((P1*G) * XWork) + XWork
  const Path xden = kLoadConst + kMulLocal + kAddConst + kMulLocal + kAddConst + kStore; // (((Q2*G) + Q1) * G) + One
  const Path divide = Path{{Instr::ldl, 0}, {Instr::cj_not_taken, 0},                    // IF Even
                           {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0}} +          // ldl XDen; ldc Div; ldl XNum
                      ieee32_op_paths::kReal32OpBefore + ieee32_zero_divided() + ieee32_op_paths::kReal32OpAfter +
                      kStore + Path{{Instr::j, 0}};
  const Path path = Path{{Instr::ldl, 0}} + kFarCall + kEnter + kNotFinite +
                    kLoadLocal + kAbs + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +  // ABS(X) > TMax
                    reduce + even + g + xnum + xden + divide + kLeave;
  const Call c = call1(&kernels::TAN_body, 0.0f);
  INFO("hand-summed: " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(c.value == 0.0f);
}

// ATAN2 (5.0, 1.0): both compare greater than zero; U > 0: ATAN (REAL32OP (V, Div, U)), 1/5 on
// IEEE32OP's divide-and-round-up path, then ATAN (0.2) as maths_library_real32_tests.cpp sums it,
// called near. ATAN2 frame: Result 0, U.order 1, V.order 2, Iptr 3, U 4, V 5.
TEST_CASE("maths library: ATAN2 (5.0, 1.0) costs the hand-summed instruction sequence of its path", "[maths][real32][atan2][costs]") {
  // IEEECOMPARE (X, Zero) of X > 0 (inmos_real32_support.cpp): ldc 0; ldl X; call; ORDERED;
  // REAL32GT (Zero, X) false; REAL32EQ false; result := 1; RESULT
  const Path predicate = Path{{Instr::ldl, 0}, {Instr::ldl, 0}} + kFarCall + kEnter + kLoadLocal + kLoadLocal;
  const Path result_word = {{Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};
  const Path compare = Path{{Instr::ldc, 0}, {Instr::ldl, 0}} + kFarCall + kEnter + kLoadLocal + kLoadLocal +
                       Path{{Instr::fpordered, 0}, {Instr::cj_not_taken, 0}} +
                       predicate + Path{{Instr::fpgt, 0}} + result_word + Path{{Instr::cj_taken, 0}} +
                       predicate + Path{{Instr::fpeq, 0}} + result_word + Path{{Instr::cj_taken, 0}} +
                       Path{{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}} +   // result := greater.than
                       Path{{Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}} +
                       Path{{Instr::stl, 0}};                                     // the VAL's temporary
  const Path reduced_atan =
      Path{{Instr::ldl, 0}} + kNearCall + kEnter +
      kLoadLocal + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +        // X > TwoSubR3
      Path{{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::stl, 0}} +      // Reduced; XWork := X
      kLoadLocal + kMulLocal + kStore +                                               // G
      kLoadConst + kMulLocal + kAddConst + kMulLocal + kLoadLocal + kAddConst + Path{{Instr::fpdivsn, 0}} +
      kMulLocal + kAddLocal + kStore +
      Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} + kLeave;                           // IF Reduced
  const Path atan = Path{{Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::ldl, 0}} +  // the quotient passed
                    kNearCall + kEnter + kNotFinite + kLoadLocal + kAbs + kStore +
                    kGreaterConstFalse + kGreaterConstFalse + kNegativeFalse + reduced_atan + kStore + kLeave;
  const Path path = Path{{Instr::ldl, 0}, {Instr::ldl, 0}} + kFarCall + kEnter + compare + compare +
                    Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},  // U is NaN
                         {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +                      // V is NaN
                    kNotFinite +                                                                        // NOTFINITE (U)
                    Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},                        // U = 0
                         {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},                    // U > 0
                         {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0}} +                           // ldl U; ldc Div; ldl V
                    ieee32_op_paths::kReal32OpBefore + ieee32_op_paths::divide_round_up_path() +
                    ieee32_op_paths::kReal32OpAfter + atan + kStore + Path{{Instr::j, 0}} + kLeave;
  const Call c = call2(&kernels::ATAN2_body, 5.0f, 1.0f);
  INFO("hand-summed: " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(ulps(c.value, std::atan2(1.0, 5.0)) <= kUlpBound);
}

TEST_CASE("maths library: POWER matches std::pow within 4 ulp", "[maths][real32][power]") {
  double worst = 0;
  float wb = 0, we = 0;
  for (float b : grid(0.01f, 10.0f, 120)) {
    for (float e : grid(-20.0f, 20.0f, 80)) {
      const double exact = std::pow(static_cast<double>(b), static_cast<double>(e));
      if (exact > 3e38 || exact < 1e-37) continue;  // overflow, underflow and denormal results: below
      const double u = ulps(call2(&kernels::POWER_body, b, e).value, exact);
      if (u > worst) {
        worst = u;
        wb = b;
        we = e;
      }
    }
  }
  INFO("worst " << worst << " ulp at Base.r = " << wb << ", Expn.r = " << we);
  CHECK(worst <= kUlpBound);
}

TEST_CASE("maths library: POWER's special cases as powfl.occ defines them", "[maths][real32][power]") {
  const auto p = [](float b, float e) { return call2(&kernels::POWER_body, b, e).value; };
  // NaNs: REAL32OP (Base.r, Add, Expn.r) passes a NaN on, the larger fraction of two
  CHECK(bits_equal(p(kNaN, 2.0f), 0x7FC00001u));
  CHECK(bits_equal(p(2.0f, std::bit_cast<float>(0xFF800005u)), 0xFF800005u));
  CHECK(bits_equal(p(std::bit_cast<float>(0x7F800002u), std::bit_cast<float>(0x7F800009u)), 0x7F800009u));
  // Base.r < Zero: undefined.NaN, even for an integral exponent (C's pow (-2, 2) is 4)
  CHECK(bits_equal(p(-2.0f, 2.0f), kUndefinedNaN));
  CHECK(bits_equal(p(-kInf, 3.0f), kUndefinedNaN));
  // Base.r = Zero: Expn.r <= 0 undefined.NaN; Expn.r = +Inf unstable.NaN; otherwise Base.r
  CHECK(bits_equal(p(0.0f, 0.0f), kUndefinedNaN));
  CHECK(bits_equal(p(0.0f, -3.0f), kUndefinedNaN));
  CHECK(bits_equal(p(0.0f, kInf), kUnstableNaN));
  CHECK(bits_equal(p(-0.0f, 2.5f), 0x80000000u));
  // 0 < Base.r < 1 and Expn.r infinite; Base.r = 1
  CHECK(p(0.5f, kInf) == 0.0f);
  CHECK(p(0.5f, -kInf) == kInf);
  CHECK(bits_equal(p(1.0f, kInf), kUnstableNaN));
  CHECK(bits_equal(p(1.0f, -kInf), kUnstableNaN));
  CHECK(p(1.0f, 123.0f) == 1.0f);
  // Base.r = +Inf: Expn.r >= 1 RInf, Expn.r <= -1 Zero, between undefined.NaN (C: Inf, 0)
  CHECK(p(kInf, 1.0f) == kInf);
  CHECK(p(kInf, 7.0f) == kInf);
  CHECK(p(kInf, -1.0f) == 0.0f);
  CHECK(bits_equal(p(kInf, 0.5f), kUndefinedNaN));
  CHECK(bits_equal(p(kInf, -0.5f), kUndefinedNaN));
  // Expn.r = 1: Base.r exactly; 1 < Base.r and Expn.r infinite
  CHECK(p(3.7f, 1.0f) == 3.7f);
  CHECK(p(2.0f, kInf) == kInf);
  CHECK(p(2.0f, -kInf) == 0.0f);
  // Expn.r = 0 comes out exactly (powfl.occ:102); over- and underflow by MaxLog and MinLog
  CHECK(p(3.0f, 0.0f) == 1.0f);
  CHECK(p(10.0f, 39.0f) == kInf);     // ln = 89.8 > MaxLog
  CHECK(p(10.0f, -46.0f) == 0.0f);    // ln = -105.9 < MinLog
}

TEST_CASE("maths library: POWER's denormal results and its largest finite ones, against std::pow", "[maths][real32][power]") {
  // A denormal result: SCALEB multiplies by 2^-126 and then by 2^m, each product rounded, and
  // the exp kernel's own error is scaled down to the denormal grid: measured within 1 unit of
  // it (2^-149) for 2^e and 1.7^e there
  double worst = 0;
  for (float e : grid(-148.0f, -127.0f, 84)) {
    const double got = call2(&kernels::POWER_body, 2.0f, e).value;
    worst = std::max(worst, std::fabs(got - std::pow(2.0, static_cast<double>(e))) / 0x1p-149);
  }
  for (float e : grid(-182.0f, -165.0f, 68)) {  // 1.7^-164.6 = 2^-126
    const double got = call2(&kernels::POWER_body, 1.7f, e).value;
    worst = std::max(worst, std::fabs(got - std::pow(static_cast<double>(1.7f), static_cast<double>(e))) / 0x1p-149);
  }
  INFO("worst " << worst << " units of 2^-149");
  CHECK(worst <= 1.0);
  double big = 0;
  for (float e : grid(120.0f, 127.9f, 80)) big = std::max(big, ulps(call2(&kernels::POWER_body, 2.0f, e).value, std::pow(2.0, static_cast<double>(e))));
  INFO("worst " << big << " ulp for 2^e, e in [120, 127.9]");
  CHECK(big <= kUlpBound);
}

// POWER (2.0, 1.0): the special cases tested in turn down to Expn.r = 1: Result := Base.r. POWER
// frame (declaration order): Result 0, ExpnNotFinite 1, the four orders 2-5, XWork 6, RWork 8,
// N1 10, Z 11, ZNum 13, W 15, RealN 17, N 19, XWork 20, Z 21, GPZ 22, the REAL64 temporary 23:
// 25 words, ajw -26 (one nfix); Iptr 25, Base.r 26, Expn.r 27: one pfix on every access to a
// parameter and on ajw 26.
TEST_CASE("maths library: POWER (2.0, 1.0) costs the hand-summed instruction sequence of its path", "[maths][real32][power][costs]") {
  // IEEECOMPARE (X, K), X a parameter (ldl: one pfix), K's bit pattern with `k_prefixes`:
  // greater (REAL32GT and REAL32EQ false) or equal (REAL32EQ true)
  const auto compare = [](int k_prefixes, bool equal) {
    const Path predicate = Path{{Instr::ldl, 0}, {Instr::ldl, 0}} + kFarCall + kEnter + kLoadLocal + kLoadLocal;
    const Path result_word = {{Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};
    Path p = Path{{Instr::ldc, k_prefixes}, {Instr::ldl, 1}} + kFarCall + kEnter + kLoadLocal + kLoadLocal +
             Path{{Instr::fpordered, 0}, {Instr::cj_not_taken, 0}} +
             predicate + Path{{Instr::fpgt, 0}} + result_word + Path{{Instr::cj_taken, 0}} +
             predicate + Path{{Instr::fpeq, 0}} + result_word;
    p = p + (equal ? Path{{Instr::cj_not_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}}
                   : Path{{Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}});
    return p + Path{{Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}, {Instr::stl, 0}};  // RESULT; stl order
  };
  constexpr int kOnePrefixes = 7;  // ldc #3F800000: seven pfix
  const Path test = {{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}};  // ldl order; eqc k; cj (false)
  const Path path =
      Path{{Instr::ldl, 0}, {Instr::ldl, 0}} + kFarCall + kEnter +
      Path{{Instr::ldlp, 1}, {Instr::fpldnlsn, 0}, {Instr::fpnotfinite, 0}, {Instr::stl, 0}} +  // ExpnNotFinite
      compare(0, false) + compare(0, false) + compare(kOnePrefixes, false) + compare(kOnePrefixes, true) +
      Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},         // a NaN
           {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},
           {Instr::ldl, 0}, {Instr::eqc, 1}, {Instr::cj_taken, 0}} +                             // Base.r < Zero (eqc -1: nfix)
      test +                                                                                      // Base.r = Zero
      Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} +                                               // ExpnNotFinite AND ...
      test +                                                                                      // Base.r = 1
      Path{{Instr::ldlp, 1}, {Instr::fpldnlsn, 0}, {Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}} +  // NOTFINITE (Base.r)
      Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},                           // Expn.r = 1
           {Instr::ldl, 1}, {Instr::stl, 0}, {Instr::j, 0}} +                                     // Result := Base.r
      Path{{Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ajw, 1}, {Instr::ret, 0}};             // RESULT; ajw 26
  const Call c = call2(&kernels::POWER_body, 2.0f, 1.0f);
  INFO("hand-summed: " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(c.value == 2.0f);
}
