// The REAL64 DTAN (occam_kernels/maths/inmos_maths_dtan.cpp, dtanfl.occ): values against
// std::tan within a stated ulp bound, the special cases of the occam source, and one path summed
// by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/dargument_reduce.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/maths/real64_op.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::Fp;
using t800::Instr;
using t800::Int32;
using t800::MemoryConfig;
using t800::Real64;
using t800::Workspace;

namespace {

struct Call {
  double value;
  std::uint64_t cycles;
};

// DTAN called on a variable at slots 0-1 of a fresh caller: ldlp x, then the body.
Call dtan(double x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real64 v(ws, x);
  ws.op(Instr::ldlp, v.slot());
  const Fp<double> r = kernels::DTAN_body(ws, x);
  return {r.value(), m.p.pending()};
}

// |r - exact| in ulps of the exact value's magnitude (std::tan: glibc's is within 1 ulp).
double ulps(double r, double exact) {
  const double ulp = std::nextafter(std::fabs(exact), std::numeric_limits<double>::infinity()) - std::fabs(exact);
  return std::fabs(r - exact) / ulp;
}

// Cody & Waite's REAL64 rational form: a few ulp, and the bound allows 8 (the approximation,
// the dozen roundings after it, the reference's own ulp). Near the poles (N odd, XWork near 0)
// tan is ill-conditioned: the reduced argument's absolute error (about 2^-60 from pi/2's
// two-part reduction) grows as 1/XWork^2 in the result, which no bound in ulp covers; the grid
// keeps 0.01 rad away from the odd multiples of pi/2.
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

constexpr std::uint64_t kDUndefinedNaN = 0x7FF0000200000000ull, kDInexactNaN = 0x7FF0000080000000ull;
const double kDPiBy2 = std::bit_cast<double>(0x3FF921FB54442D18ull);
const double kDPiBy2Err = std::bit_cast<double>(0x3C91A62633145C07ull);

}  // namespace

TEST_CASE("maths library: DTAN matches std::tan within 8 ulp", "[maths][real64][dtan]") {
  double worst = 0, worst_at = 0;
  int n = 0;
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i / 1000.0;  // [-20, 20]
    const double pole_distance = std::fabs(std::remainder(x - kDPiBy2, 2 * kDPiBy2));
    if (pole_distance < 0.01 || x == 0) continue;
    const double u = ulps(dtan(x).value, std::tan(x));
    ++n;
    if (u > worst) worst = u, worst_at = x;
  }
  for (double x : {1e-300, 1e-10, 0.785398163397, 100.5, 1000.25, 1e6 + 0.5, 1e9 + 0.25}) {
    const double u = ulps(dtan(x).value, std::tan(x));
    ++n;
    if (u > worst) worst = u, worst_at = x;
  }
  INFO(n << " arguments; worst " << worst << " ulp at " << worst_at);
  CHECK(worst <= kUlpBound);
}

TEST_CASE("maths library: DTAN's special cases as dtanfl.occ defines them", "[maths][real64][dtan]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(std::bit_cast<std::uint64_t>(dtan(inf).value) == kDUndefinedNaN);
  CHECK(std::bit_cast<std::uint64_t>(dtan(-inf).value) == kDUndefinedNaN);
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  CHECK(std::bit_cast<std::uint64_t>(dtan(nan).value) == 0x7FF8000000000123ull);  // transmitted
  // DARGUMENT.REDUCE is accurate only for exponents at most 30 above pi/2's: |X| < 2^31
  CHECK(std::bit_cast<std::uint64_t>(dtan(0x1p31).value) == kDInexactNaN);
  CHECK(std::bit_cast<std::uint64_t>(dtan(-1e10).value) == kDInexactNaN);
  CHECK(std::isfinite(dtan(0x1p31 - 1).value));
  CHECK(std::bit_cast<std::uint64_t>(dtan(0.0).value) == 0);
  // -0: XWork = -0, but XNum = ((... * G) * XWork) + XWork = (+0) + (-0) = +0 (IEEE), so +0
  CHECK(std::bit_cast<std::uint64_t>(dtan(-0.0).value) == 0);
}

// DTAN (0.3): |X| < pi/4, so DARGUMENT.REDUCE's "less than half" branch, N = 0 (even), and
// RWork := REAL64OP (XNum, Div, XDen). DTAN's own instructions are summed by hand here; the two
// library routines it calls are charged what they cost alone (DARGUMENT.REDUCE on X, as DSIN's
// tests sum it; REAL64OP on the same XNum and XDen, its paths summed in real64_op_tests.cpp).
// Frame: RWork 0-1, XWork 2-3, G (later -XDen) 4-5, XNum 6-7, XDen 8-9, N 10, ok 11, Iptr 12,
// the address of X 13 (no slot above 15).
TEST_CASE("maths library: DTAN (0.3) costs the hand-summed sequence of its path", "[maths][real64][dtan][costs]") {
  const double x = 0.3;
  // DARGUMENT.REDUCE alone, into variables of slots below 16
  std::uint64_t reduce_cycles = 0;
  double xw = 0;
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    Real64 xwork(ws);
    Int32 n(ws), ok(ws);
    REQUIRE(kernels::inmos_library::dargument_reduce(ws, xwork, n, ok, x, kDPiBy2, kDPiBy2Err, kernels::inmos_library::ReducedResult::direct));
    CHECK(n.value() == 0);
    reduce_cycles = m.p.pending();
    xw = xwork.value();
  }
  // XNum and XDen as the occam computes them, in host doubles (the same IEEE operations)
  const double g = xw * xw;
  const double xnum = (((((((-1.7861707342254426711E-5 * g) + 3.4248878235890589960E-3) * g) + -1.3338350006421960681E-1) * g) * xw) + xw);
  const double xden = ((((((((4.9819433993786512270E-7 * g) + -3.1181531907010027307E-4) * g) + 2.5663832289440112864E-2) * g) +
                         -4.6671683339755294240E-1) * g) + 1.0);
  std::uint64_t divide_cycles = 0;
  double quotient = 0;
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    quotient = kernels::inmos_library::real64_op(ws, xnum, kernels::inmos_library::Real64Op::div, xden).value();
    divide_cycles = m.p.pending();
  }
  const Path load_local = {{Instr::ldlp, 0}, {Instr::fpldnldb, 0}};
  const Path load_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnldb, 0}};
  const Path add_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladddb, 0}};
  const Path mul_g = {{Instr::ldlp, 0}, {Instr::fpldnlmuldb, 0}};
  const Path store = {{Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}};
  const Path path =
      Path{{Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}} +                       // ldlp x; call #400; ajw -13
      Path{{Instr::ldl, 0}, {Instr::fpldnldb, 0}, {Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}} +  // DNOTFINITE (X)
      Path{{Instr::ldl, 0}, {Instr::cj_not_taken, 0}} +                                 // IF ok
      load_local + mul_g + store +                                                       // G := XWork * XWork
      load_const + times(2, mul_g + add_const) + mul_g + mul_g + Path{{Instr::ldlp, 0}, {Instr::fpldnladddb, 0}} + store +  // XNum
      load_const + times(4, mul_g + add_const) + store +                                 // XDen
      Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}} +  // N even
      Path{{Instr::ldlp, 0}, {Instr::ldc, 0}, {Instr::ldlp, 0}} +                       // ldlp XDen; ldc Div; ldlp XNum
      Path{{Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::j, 0}} +                     // after the call: RWork; j L13
      Path{{Instr::j, 0}, {Instr::j, 0}} +                                              // L13: j L11; L11: j L7
      load_local + Path{{Instr::ajw, 0}, {Instr::ret, 0}};                              // RESULT RWork
  const Call c = dtan(x);
  INFO("DTAN (0.3): own " << sum(path) << " + DARGUMENT.REDUCE " << reduce_cycles << " + REAL64OP " << divide_cycles);
  CHECK(c.value == quotient);
  CHECK(c.cycles == sum(path) + reduce_cycles + divide_cycles);
}
