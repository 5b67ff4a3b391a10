// The REAL64 DATAN and DATAN2 (occam_kernels/maths/inmos_maths_datan.cpp, datanfl.occ): values
// against std::atan and std::atan2 within a stated ulp bound, the special cases of the occam
// source, and one path of DATAN summed by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <algorithm>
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

struct Call {
  double value;
  std::uint64_t cycles;
};

// DATAN on a variable at slots 0-1 of a fresh caller (ldlp x), DATAN2 (U, V) on two (ldlp v; ldlp u).
Call datan(double x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real64 v(ws, x);
  ws.op(Instr::ldlp, v.slot());
  const Fp<double> r = kernels::DATAN_body(ws, x);
  return {r.value(), m.p.pending()};
}
double datan2(double u, double v) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real64 a(ws, u), b(ws, v);
  ws.op(Instr::ldlp, b.slot());
  ws.op(Instr::ldlp, a.slot());
  return kernels::DATAN2_body(ws, u, v).value();
}

double ulps(double r, double exact) {
  const double ulp = std::nextafter(std::fabs(exact), std::numeric_limits<double>::infinity()) - std::fabs(exact);
  return std::fabs(r - exact) / ulp;
}
// Cody & Waite's REAL64 rational form: a few ulp; the bound allows 8, as for DASIN.
constexpr double kUlpBound = 8.0;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
constexpr std::uint64_t kDUndefinedNaN = 0x7FF0000200000000ull;
const double kDPiBy2 = std::bit_cast<double>(0x3FF921FB54442D18ull);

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

TEST_CASE("maths library: DATAN and DATAN2 match std::atan and std::atan2 within 8 ulp", "[maths][real64][datan]") {
  double worst = 0, worst_at = 0;
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i == 0 ? 1e-300 : std::copysign(std::pow(10.0, std::fabs(i) / 2000.0 - 5.0), i);  // 1e-5 .. 1e5
    const double u = ulps(datan(x).value, std::atan(x));
    if (u > worst) worst = u, worst_at = x;
  }
  double worst2 = 0, worst2_u = 0, worst2_v = 0;
  for (int i = -60; i <= 60; ++i) {
    for (int k = -60; k <= 60; ++k) {
      if (i == 0 && k == 0) continue;
      const double u = i / 7.0, v = k / 5.0;
      const double e = ulps(datan2(u, v), std::atan2(v, u));
      if (e > worst2) worst2 = e, worst2_u = u, worst2_v = v;
    }
  }
  INFO("DATAN worst " << worst << " ulp at " << worst_at << "; DATAN2 worst " << worst2 << " ulp at (" << worst2_u
                      << ", " << worst2_v << ")");
  CHECK(worst <= kUlpBound);
  CHECK(worst2 <= kUlpBound);
}

TEST_CASE("maths library: DATAN's and DATAN2's special cases as datanfl.occ defines them", "[maths][real64][datan]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(datan(inf).value == kDPiBy2);
  CHECK(datan(-inf).value == -kDPiBy2);
  CHECK(datan(1e300).value == kDPiBy2);  // above XMax = 2^53
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  CHECK(bits(datan(nan).value) == 0x7FF8000000000123ull);  // transmitted
  // DATAN2: a NaN is REAL64OP (U, Add, V): the NaN operand (the larger fraction of two)
  CHECK(bits(datan2(nan, 1.0)) == 0x7FF8000000000123ull);
  CHECK(bits(datan2(2.0, nan)) == 0x7FF8000000000123ull);
  CHECK(bits(datan2(inf, -inf)) == kDUndefinedNaN);  // both infinite
  CHECK(bits(datan2(0.0, 0.0)) == kDUndefinedNaN);
  CHECK(datan2(-0.0, 3.0) == kDPiBy2);   // U = 0: by V's sign
  CHECK(datan2(0.0, -3.0) == -kDPiBy2);
  CHECK(datan2(inf, 1.0) == 0.0);        // V / U = 0
  CHECK(datan2(1.0, inf) == kDPiBy2);    // V / U = inf: DATAN (inf)
}

// DATAN (0.2): |X| < 1, X > 0, below 2 - sqrt(3): DReducedATan (XWork) unreduced. Frames: DATAN
// Result 0-1, XWork 2-3, a temporary 4-5, order 6, Iptr 7, the address of X 8 (ajw -7);
// DReducedATan RWork 0-1, XWork 2-3, G 4-5, Reduced 6, Iptr 7, X 8 (ajw -7, one pfix away).
TEST_CASE("maths library: DATAN (0.2) costs the hand-summed sequence of its path", "[maths][real64][datan][costs]") {
  const Path load_x = {{Instr::ldl, 0}, {Instr::fpldnldb, 0}};  // a VAL REAL64 by reference
  const Path load_local = {{Instr::ldlp, 0}, {Instr::fpldnldb, 0}};
  const Path load_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnldb, 0}};
  const Path add_const = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladddb, 0}};
  const Path mul_g = {{Instr::ldlp, 0}, {Instr::fpldnlmuldb, 0}};
  const Path store = {{Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}};
  const Path leave = load_local + Path{{Instr::ajw, 0}, {Instr::ret, 0}};
  const Path greater_false_local_const = load_local + load_const + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};
  const Path reduced =
      Path{{Instr::ldlp, 0}, {Instr::call, 1}, {Instr::ajw, 1}} +                         // ldlp XWork; call #80; ajw -7
      load_x + load_const + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +               // X > TwoSubR3: no
      Path{{Instr::ldc, 0}, {Instr::stl, 0}} +                                            // Reduced := FALSE
      Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0}} +  // XWork := X, word by word
      load_local + mul_g + store +                                                        // G := XWork * XWork
      load_const + times(3, mul_g + add_const) + mul_g +                                  // (((P[0]*G)+P[1])*G ... )*G
      load_local + add_const + times(3, mul_g + add_const) +                              // ((G+Q[0])*G ... )+Q[3]
      Path{{Instr::fpdivdb, 0}} + mul_g + Path{{Instr::ldlp, 0}, {Instr::fpldnladddb, 0}} + store +  // XWork + (XWork * (num/den))
      Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} + leave;                                // IF Reduced: no
  const Path path =
      Path{{Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}} +                         // ldlp x; call #400; ajw -7
      load_x + Path{{Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}} +                      // DNOTFINITE (X)
      load_x + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}} + store +   // XWork := DABS (X)
      greater_false_local_const + greater_false_local_const +                             // XWork > XMax, XWork > DOne
      Path{{Instr::fpldzerodb, 0}} + load_x + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +  // X < DZero: no
      reduced + store + leave;                                                            // Result := DReducedATan (XWork)
  const Call c = datan(0.2);
  INFO("DATAN (0.2): " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(ulps(c.value, std::atan(0.2)) <= kUlpBound);
}
