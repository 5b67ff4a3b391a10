// The REAL64 DASIN and DACOS (occam_kernels/maths/inmos_maths_dasin_dacos.cpp): values against
// the C++ library within a stated ulp bound, the special cases of the occam source, and one
// path of each summed by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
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
using t800::Real64;
using t800::Workspace;

namespace {

using Body = Fp<double> (*)(Workspace&, double);

struct Call {
  double value;
  std::uint64_t cycles;
};

// The routine called on a variable at slots 0-1 of a fresh caller: ldlp x, then the body.
Call call(Body body, double x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real64 v(ws, x);
  ws.op(Instr::ldlp, v.slot());
  const Fp<double> r = body(ws, x);
  return {r.value(), m.p.pending()};
}

// |r - exact| in ulps of the result's magnitude (std::asin/acos as the exact value: they are
// correctly rounded or within 1 ulp in glibc, a bound the check's 8 covers).
double ulps(double r, double exact) {
  const double ulp = std::nextafter(std::fabs(exact), std::numeric_limits<double>::infinity()) - std::fabs(exact);
  return std::fabs(r - exact) / ulp;
}

// Cody & Waite's REAL64 rational forms: a few ulp; the bound allows 8 (the approximation's
// error, the rounding of the dozen operations after it, and the reference's own ulp).
constexpr double kUlpBound = 8.0;

struct Step {
  Instr op;
  int prefixes;
};
using Path = std::vector<Step>;
std::uint64_t sum(const Path& p) {
  std::uint64_t s = 0;
  for (const Step& st : p) s += cyc(st.op) + static_cast<std::uint64_t>(st.prefixes) * kPrefix;
  return s;
}
Path operator+(Path a, const Path& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
Path times(int n, const Path& p) {
  Path out;
  for (int i = 0; i < n; ++i) out = out + p;
  return out;
}

}  // namespace

TEST_CASE("maths library: DASIN and DACOS match std::asin and std::acos within 8 ulp", "[maths][real64]") {
  double worst_asin = 0, worst_acos = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double x = -1.0 + i / 2000.0;
    worst_asin = std::max(worst_asin, x == 0 ? 0 : ulps(call(&kernels::DASIN_body, x).value, std::asin(x)));
    // DACOS near 1 is near 0: relative error there is not the library's claim; checked below
    if (x < 0.5) worst_acos = std::max(worst_acos, ulps(call(&kernels::DACOS_body, x).value, std::acos(x)));
  }
  INFO("worst DASIN " << worst_asin << " ulp, DACOS " << worst_acos << " ulp on [-1, 0.5)");
  CHECK(worst_asin <= kUlpBound);
  CHECK(worst_acos <= kUlpBound);
  double worst_abs = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = 0.5 + i / 2000.0;
    worst_abs = std::max(worst_abs, std::fabs(call(&kernels::DACOS_body, x).value - std::acos(x)));
  }
  INFO("worst |DACOS - acos| on [0.5, 1] = " << worst_abs);
  CHECK(worst_abs <= kUlpBound * 0x1p-52);  // 8 ulp of pi/2's binade, [1, 2)
}

TEST_CASE("maths library: DASIN and DACOS outside [-1, 1] are Dundefined.NaN; at +-1 the constants", "[maths][real64]") {
  constexpr std::uint64_t kDUndefinedNaN = 0x7FF0000200000000ull;
  for (double x : {1.0000000000000002, -3.0, std::numeric_limits<double>::infinity()}) {
    CHECK(std::bit_cast<std::uint64_t>(call(&kernels::DASIN_body, x).value) == kDUndefinedNaN);
    CHECK(std::bit_cast<std::uint64_t>(call(&kernels::DACOS_body, x).value) == kDUndefinedNaN);
  }
  const double pi_by_2 = std::bit_cast<double>(0x3FF921FB54442D18ull);
  CHECK(call(&kernels::DASIN_body, -1.0).value == -pi_by_2);
  CHECK(call(&kernels::DACOS_body, 1.0).value == 0.0);
  CHECK(call(&kernels::DACOS_body, -1.0).value == std::bit_cast<double>(0x400921FB54442D18ull));
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  CHECK(std::bit_cast<std::uint64_t>(call(&kernels::DASIN_body, nan).value) == 0x7FF8000000000123ull);
}

// DASIN (0.3) and DACOS (0.3): the TRUE branch. Frame: Result 0-1, XWork 2-3, Y 4-5, G 6-7,
// Iptr 8, the address of X 9.
TEST_CASE("maths library: DASIN (0.3) and DACOS (0.3) cost the hand-summed sequence of their path", "[maths][real64][costs]") {
  const Path load_x = {{Instr::ldl, 0}, {Instr::fpldnldb, 0}};  // X by reference: ldl; fpldnldb
  const Path load_local = {{Instr::ldlp, 0}, {Instr::fpldnldb, 0}};
  const Path load_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnldb, 0}};
  const Path add_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladddb, 0}};
  const Path mul_g = {{Instr::ldlp, 0}, {Instr::fpldnlmuldb, 0}};
  const Path store = {{Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}};
  const Path compare_const_false = load_local + load_const;
  const Path head =
      Path{{Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}} +                    // ldlp x; call #400; ajw -9
      load_x + Path{{Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}} +                 // DNOTFINITE (X)
      load_x + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}} + store +  // XWork := DABS (X)
      compare_const_false + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +           // XWork > DOne
      compare_const_false + Path{{Instr::fpeq, 0}, {Instr::cj_taken, 0}} +           // XWork = DOne
      compare_const_false + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +           // XWork > DHalf
      load_x + Path{{Instr::ldl, 0}, {Instr::fpldnlmuldb, 0}} + store;               // G := X * X
  const Path numerator = load_const + times(4, mul_g + add_const) + mul_g;           // ((P[0]*G)+P[1])*G ... *G
  const Path denominator = load_local + add_const + times(4, mul_g + add_const);     // ((G+Q[0])*G)+Q[1] ... +Q[4]
  const Path rational = numerator + denominator + Path{{Instr::fpdivdb, 0}} +
                        Path{{Instr::ldl, 0}, {Instr::fpldnlmuldb, 0}, {Instr::ldl, 0}, {Instr::fpldnladddb, 0}};  // X + (X * ...)
  const Path leave = load_local + Path{{Instr::ajw, 0}, {Instr::ret, 0}};
  const Path dasin = head + rational + store + leave;
  // DPiBy2 - (...): the right operand fills the stack, goes first, then the constant and fprev
  const Path dacos = head + rational + load_const + Path{{Instr::fprev, 0}, {Instr::fpsub, 0}} + store + leave;
  const Call a = call(&kernels::DASIN_body, 0.3);
  const Call b = call(&kernels::DACOS_body, 0.3);
  INFO("DASIN " << sum(dasin) << ", DACOS " << sum(dacos) << " cycles");
  CHECK(a.cycles == sum(dasin));
  CHECK(b.cycles == sum(dacos));
}
