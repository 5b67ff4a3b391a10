// The INMOS maths library calls (occam_kernels/inmos_maths.cpp, inmos_maths_real64.cpp): their
// values against the C++ library, their non-finite cases, and their cycle costs — one path of
// REAL32 SIN summed by hand instruction by instruction, and the cost of a typical call against
// the estimate of t800-timing.md §7.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::Fp;
using t800::Instr;
using t800::MemoryConfig;
using t800::Real32;
using t800::Real64;
using t800::Workspace;

namespace {

struct Call {
  double value;
  std::uint64_t cycles;
};

// Calls one library function on a variable at slot 0 of a fresh caller workspace.
template <class F, class Fn>
Call call(Fn fn, F x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  t800::Real<F> v(ws, x);
  const Fp<F> r = fn(ws, v);
  return {static_cast<double>(r.value()), m.p.pending()};
}

Call sin32(float x) { return call<float>([](Workspace& ws, const Real32& v) { return kernels::SIN(ws, v); }, x); }
Call cos32(float x) { return call<float>([](Workspace& ws, const Real32& v) { return kernels::COS(ws, v); }, x); }
Call sin64(double x) { return call<double>([](Workspace& ws, const Real64& v) { return kernels::DSIN(ws, v); }, x); }
Call cos64(double x) { return call<double>([](Workspace& ws, const Real64& v) { return kernels::DCOS(ws, v); }, x); }

// Tolerances of the value checks (absolute; |sin|, |cos| <= 1): REAL32 about 2 ulp of 1.0,
// REAL64 about 50 ulp of 1.0.
constexpr double kReal32Tolerance = 2e-7;
constexpr double kReal64Tolerance = 1e-14;

// 4001 angles evenly over [-pi, pi], both ends included.
std::vector<double> angles_in_pi_range() {
  std::vector<double> out;
  constexpr int n = 4000;
  for (int i = 0; i <= n; ++i) out.push_back(-std::numbers::pi + 2 * std::numbers::pi * i / n);
  // and the points where the reduction or the clamp changes branch
  for (double k : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const double c = k * std::numbers::pi;
    for (double d : {-1e-7, -1e-12, 0.0, 1e-12, 1e-7}) out.push_back(c + d);
  }
  return out;
}

// |x| well above 2 pi but below the libraries' limits (SIN/COS: SMax = 65536 pi; DCOS: XMax =
// pi 2^26; DSIN: DARGUMENT.REDUCE's exponent difference <= 30, |x| < 2^32).
const std::vector<double> kLargeAngles = {7.0, -10.0, 33.3, 100.0, -1000.0, 12345.678, 1e5, -2e5};
const std::vector<double> kLargeAngles64 = {1e6, -3.5e7, 1e9};

}  // namespace

TEST_CASE("SIN and COS (REAL32) match std::sin and std::cos over [-pi, pi]", "[maths][real32]") {
  double worst_sin = 0, worst_cos = 0;
  for (double a : angles_in_pi_range()) {
    const float x = static_cast<float>(a);
    const double ref_s = std::sin(static_cast<double>(x)), ref_c = std::cos(static_cast<double>(x));
    const double s = sin32(x).value, c = cos32(x).value;
    worst_sin = std::max(worst_sin, std::abs(s - ref_s));
    worst_cos = std::max(worst_cos, std::abs(c - ref_c));
    INFO("x = " << x);
    CHECK(std::abs(s - ref_s) <= kReal32Tolerance);
    CHECK(std::abs(c - ref_c) <= kReal32Tolerance);
  }
  INFO("worst |SIN - sin| = " << worst_sin << ", worst |COS - cos| = " << worst_cos);
  CHECK(worst_sin > 0);  // REAL32 results are not the double ones: the check is not vacuous
}

TEST_CASE("SIN and COS (REAL32) of large angles", "[maths][real32]") {
  for (double a : kLargeAngles) {
    const float x = static_cast<float>(a);
    INFO("x = " << x);
    CHECK(std::abs(sin32(x).value - std::sin(static_cast<double>(x))) <= kReal32Tolerance);
    CHECK(std::abs(cos32(x).value - std::cos(static_cast<double>(x))) <= kReal32Tolerance);
  }
  // Above SMax = #48490FDB (65536 pi) both return inexact.NaN.
  CHECK(std::isnan(sin32(3e5f).value));
  CHECK(std::isnan(cos32(-3e5f).value));
}

TEST_CASE("DSIN and DCOS (REAL64) match std::sin and std::cos over [-pi, pi]", "[maths][real64]") {
  double worst_sin = 0, worst_cos = 0;
  for (double x : angles_in_pi_range()) {
    const double s = sin64(x).value, c = cos64(x).value;
    worst_sin = std::max(worst_sin, std::abs(s - std::sin(x)));
    worst_cos = std::max(worst_cos, std::abs(c - std::cos(x)));
    INFO("x = " << x);
    CHECK(std::abs(s - std::sin(x)) <= kReal64Tolerance);
    CHECK(std::abs(c - std::cos(x)) <= kReal64Tolerance);
  }
  INFO("worst |DSIN - sin| = " << worst_sin << ", worst |DCOS - cos| = " << worst_cos);
  SUCCEED();
}

TEST_CASE("DSIN and DCOS (REAL64) of large angles", "[maths][real64]") {
  for (double x : kLargeAngles) {
    INFO("x = " << x);
    CHECK(std::abs(sin64(x).value - std::sin(x)) <= kReal64Tolerance);
    CHECK(std::abs(cos64(x).value - std::cos(x)) <= kReal64Tolerance);
  }
  for (double x : kLargeAngles64) {
    INFO("x = " << x);
    CHECK(std::abs(sin64(x).value - std::sin(x)) <= kReal64Tolerance);
  }
  // DCOS: above XMax = #41A921FB54442D18 (pi 2^26) the result is Dinexact.NaN.
  CHECK(std::isnan(cos64(3e8).value));
}

// DARGUMENT.REDUCE (forall/dargred.occ) only reduces when the exponent of X exceeds that of pi by
// at most Max.Diff = 30, i.e. |X| < 2^32; otherwise it returns ok = FALSE and DSIN returns
// Dinexact.NaN (#7FF0000080000000, mathhdr.inc).
TEST_CASE("DSIN of |X| >= 2^32 is Dinexact.NaN, as DARGUMENT.REDUCE returns not ok", "[maths][real64]") {
  const auto dinexact_nan = std::bit_cast<double>(0x7FF0000080000000ull);
  for (double x : {4294967296.0, -4294967296.0, 5e9, 1e10, -1e12, 1e300}) {
    INFO("x = " << x);
    const double r = sin64(x).value;
    CHECK(std::isnan(r));
    CHECK(std::bit_cast<std::uint64_t>(r) == std::bit_cast<std::uint64_t>(dinexact_nan));
  }
  // just below 2^32 the reduction is accurate
  const double below = std::nextafter(4294967296.0, 0.0);
  CHECK(std::abs(sin64(below).value - std::sin(below)) <= 1e-6);
}

// The not-ok path skips the correction X - N * Z.err, the second IEEE64QUOTREM and the
// polynomial: after the first IEEE64QUOTREM it is only (dargred.occ, dsinfl.occ)
//   cj (taken); ldc 0; stl b; ldl Z.err; fpldnldb; fpnotfinite; cj (taken); RESULT ...;
//   IF ok: cj (taken); RWork := Dinexact.NaN (ldc; stl per word)
// so it costs less than a normal call (a bound, not a hand sum: the shared part is long).
TEST_CASE("DSIN of a huge angle charges the not-ok path, cheaper than a normal call", "[maths][real64][costs]") {
  const Call huge = sin64(1e10);
  const Call normal = sin64(1e9);
  INFO("DSIN(1e10) " << huge.cycles << " cycles, DSIN(1e9) " << normal.cycles);
  CHECK(huge.cycles > 0);
  CHECK(huge.cycles < normal.cycles);
}

TEST_CASE("non-finite arguments give NaN", "[maths]") {
  const float inf32 = std::numeric_limits<float>::infinity(), nan32 = std::numeric_limits<float>::quiet_NaN();
  const double inf64 = std::numeric_limits<double>::infinity(), nan64 = std::numeric_limits<double>::quiet_NaN();
  for (float x : {inf32, -inf32, nan32}) {
    INFO("x = " << x);
    CHECK(std::isnan(sin32(x).value));
    CHECK(std::isnan(cos32(x).value));
  }
  for (double x : {inf64, -inf64, nan64}) {
    INFO("x = " << x);
    CHECK(std::isnan(sin64(x).value));
    CHECK(std::isnan(cos64(x).value));
  }
}

// REAL32 SIN (0.5) along its path in inmos_maths.cpp (sin_body), instruction by instruction.
// Caller: the argument is a variable at slot 0. Callee frame: RWork 0, XWork 1, G 2, N 3, the
// Iptr saved by call 4, X 5. N = INT32 ROUND (0.5 / pi) = 0, XWork = 0.5: no clamp, no sign flip.
TEST_CASE("SIN (0.5) costs the hand-summed instruction sequence of its path", "[maths][real32][costs]") {
  struct Step {
    Instr op;
    int prefixes;  // pfix/nfix bytes of the operand
  };
  const std::vector<Step> path = {
      // caller: SIN (x)
      {Instr::ldl, 0},   // ldl x                      VAL REAL32 X is passed in a word
      {Instr::call, 2},  // pfix 4; pfix 0; call 0     library offset #400
      // callee
      {Instr::ajw, 1},  // nfix 0; ajw -5
      // IF NOTFINITE (X)
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::fpnotfinite, 0},
      {Instr::cj_taken, 0},  // finite: to the next guard
      // ABS(X) > SMax
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
      {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0},  // ldc #0B; fpentry: fpuabs
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlsn, 0},   // SMax from the constant table
      {Instr::fpgt, 0}, {Instr::cj_taken, 0},
      // N := INT32 ROUND (X * InvPi)
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmulsn, 0},  // * InvPi
      {Instr::fprtoi32, 0}, {Instr::ldlp, 0}, {Instr::fpstnli32, 0},  // ldlp N; fpstnli32
      // XWork := REAL32 ROUND ((REAL64 X) - ((REAL64 ROUND N) * DPi))
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
      {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur32tor64, 0},  // REAL64 X
      {Instr::ldlp, 0}, {Instr::fpi32tor64, 0},                        // REAL64 ROUND N
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0},      // * DPi
      {Instr::fpsub, 0},
      {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur64tor32, 0},  // REAL32 ROUND
      {Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::fpchkerr, 0},   // XWork :=
      // IF ABS(XWork) > Nearly.PiBy2
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
      {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0},
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlsn, 0},
      {Instr::fpgt, 0}, {Instr::cj_taken, 0},  // not above: to TRUE
      // VAL REAL32 G IS XWork * XWork
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},
      {Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::fpchkerr, 0},
      // RWork := ((((((((R[0]*G)+R[1])*G)+R[2])*G)+R[3])*G)*XWork)+XWork
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlsn, 0},       // R[0]
      {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},                     // * G
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladdsn, 0},    // + R[1]
      {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},                     // * G
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladdsn, 0},    // + R[2]
      {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},                     // * G
      {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladdsn, 0},    // + R[3]
      {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},                     // * G
      {Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0},                     // * XWork
      {Instr::ldlp, 0}, {Instr::fpldnladdsn, 0},                     // + XWork
      {Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::fpchkerr, 0},  // RWork :=
      // IF (N /\ one) = one
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::and_, 0}, {Instr::eqc, 0},
      {Instr::cj_taken, 0},  // N even: to TRUE SKIP
      // RESULT RWork
      {Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ajw, 0}, {Instr::ret, 0},
  };
  std::uint64_t expected = 0;
  for (const Step& s : path) expected += cyc(s.op) + static_cast<std::uint64_t>(s.prefixes) * kPrefix;

  const Call c = sin32(0.5f);
  INFO("hand-summed path: " << expected << " cycles");  // 370 with the current table: 18.5 us at 20 MHz
  CHECK(c.cycles == expected);
  CHECK(c.value == Approx(std::sin(0.5)).margin(kReal32Tolerance));
}

// t800-timing.md §7 estimates the normal path of REAL32 SIN at about 260-330 cycles (13-16 us at
// 20 MHz), confidence L, before FPU/CPU overlap. The estimate is a sum of rounded items, and it
// leaves out things the library code does: an fpchkerr and store after each assignment (XWork,
// G, RWork), the pfix of every constant-table load (8 of them), the second ABS and fpgt of the
// clamp test. The band used here widens the estimate by 25% at each end: [195, 412] cycles.
TEST_CASE("SIN of a typical angle costs what t800-timing.md §7 estimates, widened", "[maths][real32][costs]") {
  constexpr std::uint64_t kEstimateLow = 260, kEstimateHigh = 330;
  constexpr std::uint64_t kBandLow = kEstimateLow * 3 / 4, kBandHigh = kEstimateHigh * 5 / 4;
  STATIC_REQUIRE(kBandLow == 195);
  STATIC_REQUIRE(kBandHigh == 412);
  for (float x : {0.3f, 0.5f, 0.6f, 1.0f, 1.2f, -0.7f, 2.0f, -2.5f, 3.0f}) {
    const std::uint64_t cycles = sin32(x).cycles;
    INFO("SIN(" << x << ") = " << cycles << " cycles");
    CHECK(cycles >= kBandLow);
    CHECK(cycles <= kBandHigh);
  }
}

// case-study-notes.md: COS costs more than SIN in REAL32, because COS reduces its argument in
// REAL64 (and takes ABS, and computes N TIMES two minus one).
TEST_CASE("COS costs more than SIN (REAL32)", "[maths][real32][costs]") {
  for (float x : {0.3f, 0.5f, 0.6f, 1.0f, -0.7f, 2.0f, -2.5f, 3.0f}) {
    INFO("x = " << x << ": SIN " << sin32(x).cycles << ", COS " << cos32(x).cycles << " cycles");
    CHECK(cos32(x).cycles > sin32(x).cycles);
  }
}

TEST_CASE("REAL64 calls cost more than their REAL32 counterparts", "[maths][costs]") {
  for (double x : {0.3, 0.5, 1.0, -2.0}) {
    const auto f = static_cast<float>(x);
    INFO("x = " << x << ": SIN " << sin32(f).cycles << ", DSIN " << sin64(x).cycles << ", COS "
                << cos32(f).cycles << ", DCOS " << cos64(x).cycles << " cycles");
    CHECK(sin64(x).cycles > sin32(f).cycles);
    CHECK(cos64(x).cycles > cos32(f).cycles);
  }
}

// An expression argument is stored to a temporary of the caller first: ldlp tmp; fpstnlsn;
// ldl tmp instead of ldl x.
TEST_CASE("SIN of an expression stores it to a temporary first", "[maths][real32][costs]") {
  const Call by_variable = sin32(0.5f);
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Real32 x(ws, 0.5f);
  const Fp<float> r = kernels::SIN(ws, load(x));
  // load (x): ldlp x; fpldnlsn. Then ldlp 1 (the temporary); fpstnlsn; ldl 1 replaces ldl x.
  CHECK(m.p.pending() == by_variable.cycles + cyc(Instr::ldlp) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp) +
                             cyc(Instr::fpstnlsn));
  CHECK(static_cast<double>(r.value()) == by_variable.value);
}
