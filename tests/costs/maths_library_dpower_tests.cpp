// REAL64 DPOWER (occam_kernels/maths/inmos_maths_dpower.cpp, KRoC maths/dpowfl.occ V1.2): its
// values against std::pow within a stated ulp bound (the worst measured is printed), the special
// cases dpowfl.occ defines, and one path summed by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/inmos_maths_dpower.hpp"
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

// Base.r and Expn.r at slots 0-1 and 2-3 of a fresh caller, passed by reference: ldlp Expn.r;
// ldlp Base.r (Base.r's address in A, Expn.r's in B); the body.
Call dpower(double b, double e) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real64 vb(ws, b), ve(ws, e);
  ws.op(Instr::ldlp, ve.slot());
  ws.op(Instr::ldlp, vb.slot());
  const Fp<double> r = kernels::DPOWER_body(ws, b, e);
  return {r.value(), m.p.pending()};
}

// |r - exact| in ulps of the exact value (std::pow, within 1 ulp, as the reference); an exact
// zero is met exactly.
double ulps(double r, double exact) {
  if (exact == 0) return r == 0 ? 0 : std::numeric_limits<double>::infinity();
  const double ulp = std::nextafter(std::fabs(exact), std::numeric_limits<double>::infinity()) - std::fabs(exact);
  return std::fabs(r - exact) / ulp;
}

// Cody & Waite's REAL64 power with its pseudo-extended product: a few ulp; the bound allows 8.
constexpr double kUlpBound = 8.0;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kDUndefinedNaN = 0x7FF0000200000000ull;  // mathhdr.inc
constexpr std::uint64_t kDUnstableNaN = 0x7FF0000100000000ull;
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

std::vector<double> grid(double from, double to, int n) {
  std::vector<double> g;
  for (int i = 0; i <= n; ++i) g.push_back(from + (to - from) * i / n);
  return g;
}

// dpowfl.occ's general case (TRUE, lines 139-229) in plain host arithmetic, an independent
// transliteration without costs: host doubles round as the T800's FPU does, so the library's
// value is this one bit for bit (std::frexp for DFLOATING.UNPACK and DDIVBY2, std::ldexp for
// DSCALEB: one rounding, so results in the normal range only). For finite Base.r > 0, Base.r
// != 1, finite Expn.r != 1.
double dpowfl_reference(double base, double expn) {
  constexpr std::uint64_t a1_bits[17] = {
      0x3FF0000000000000, 0x3FEEA4AFA2A490DA, 0x3FED5818DCFBA487, 0x3FEC199BDD85529C, 0x3FEAE89F995AD3AD,
      0x3FE9C49182A3F090, 0x3FE8ACE5422AA0DB, 0x3FE7A11473EB0187, 0x3FE6A09E667F3BCD, 0x3FE5AB07DD485429,
      0x3FE4BFDAD5362A27, 0x3FE3DEA64C123422, 0x3FE306FE0A31B715, 0x3FE2387A6E756238, 0x3FE172B83C7D517B,
      0x3FE0B5586CF9890F, 0x3FE0000000000000};
  constexpr std::uint64_t a2_bits[8] = {0xBC8E9C23179C2893, 0x3C711065895048DD, 0x3C6C7C46B071F2BE, 0xBC741577EE04992F,
                                        0x3C86324C054647AD, 0x3C7ADA0911F09EBC, 0x3C89B07EB6C70573, 0x3C88A62E4ADC610B};
  const auto A1 = [&](int j) { return std::bit_cast<double>(a1_bits[j]); };
  int m = 0;
  const double g = std::frexp(base, &m);  // G in [0.5, 1), M
  int p = g <= A1(8) ? 8 : 0;
  if (g <= A1(p + 4)) p += 4;
  p += g <= A1(p + 2) ? 3 : 1;
  const double u1 = static_cast<double>(m * 16 - p) * 0.0625;
  const double a = A1(p), lo = std::bit_cast<double>(a2_bits[p / 2]);
  const double z = (2.0 * ((g - a) - lo)) / (g + a);
  const double v = z * z;
  const double r = (((((((4.3445775672163119635E-004 * v) + 2.2321421285924258967E-003) * v) + 1.2500000000503799174E-002) * v) +
                     8.3333333333333211405E-002) * v) * z;
  const double k = 4.4269504088896340736E-001;
  const double u2 = ((r + (k * r)) + (z * k)) + z;
  const float l = static_cast<float>(u1) + static_cast<float>(u2);
  double w = 0, w2 = 0;
  if (std::fabs(l) < 1076.0f * (1.0f / std::bit_cast<float>(0x7F7FFFFFu))) {
    w = std::bit_cast<double>(0x7FEFFFFFFFFFFFFFull);
  } else {
    w2 = static_cast<double>(1076.0f / l);
    w = std::fabs(w2);
  }
  if (std::fabs(expn) > w) return (expn > 0) == (w2 > 0) ? kInf : 0.0;
  const double y1 = 0.0625 * std::nearbyint(expn * 16.0);
  const double y2 = expn - y1;
  w = (u1 * y2) + (u2 * expn);
  double w1 = 0.0625 * std::nearbyint(w * 16.0);
  w2 = w - w1;
  w = w1 + (u1 * y1);
  w1 = 0.0625 * std::nearbyint(w * 16.0);
  w2 = w2 + (w - w1);
  w = 0.0625 * std::nearbyint(w2 * 16.0);
  w2 = w2 - w;
  int iw1 = static_cast<int>(std::trunc((w1 + w) * 16.0));
  if (iw1 > 16382) return kInf;
  if (w2 > 0) {
    iw1 += 1;
    w2 -= 0.0625;
  }
  m = iw1 < 0 ? iw1 / 16 : iw1 / 16 + 1;
  p = m * 16 - iw1;
  const double q[7] = {0.69314718055994529629, 0.24022650695909537056, 5.5504108664085595326E-2, 9.6181290595172416964E-3,
                       1.3333541313585784703E-3, 1.5400290440989764601E-4, 1.4928852680595608186E-5};
  double poly = q[6];
  for (int i = 5; i >= 0; --i) poly = (poly * w2) + q[i];
  return std::ldexp(A1(p) + (A1(p) * (poly * w2)), m);
}

}  // namespace

TEST_CASE("maths library: DPOWER is dpowfl.occ's general case, bit for bit", "[maths][real64][dpower]") {
  int differ = 0, n = 0;
  for (double b : {1.0000001, 1.000001, 0.9999999, 0.01, 0.7, 1.5, 2.0, 3.3, 10.0, 1e10, 1e-10}) {
    for (double e : grid(-300.0, 300.0, 601)) {
      const double exact = std::pow(b, e);
      if (e == 1.0 || exact > 1e307 || exact < 1e-307) continue;
      ++n;
      if (bits(dpower(b, e).value) != bits(dpowfl_reference(b, e))) ++differ;
    }
  }
  INFO(differ << " of " << n << " differ");
  CHECK(n > 5000);
  CHECK(differ == 0);
}

TEST_CASE("maths library: DPOWER matches std::pow within 8 ulp", "[maths][real64][dpower]") {
  double worst = 0;
  double wb = 0, we = 0;
  const auto measure = [&](double b, double e) {
    const double exact = std::pow(b, e);
    if (exact > 1e307 || exact < 1e-307) return;  // overflow, underflow and denormal results: below
    const double u = ulps(dpower(b, e).value, exact);
    if (u > worst) {
      worst = u;
      wb = b;
      we = e;
    }
  };
  for (double b : grid(0.01, 10.0, 150)) {
    for (double e : grid(-20.0, 20.0, 97)) measure(b, e);
  }
  for (double b : {1.5, 2.0, 3.0, 0.7, 1e10, 1e-10, 12345.678}) {
    for (double e : grid(-300.0, 300.0, 601)) measure(b, e);
  }
  for (double e : grid(-1020.0, 1023.9, 500)) measure(2.0, e);
  INFO("worst " << worst << " ulp at Base.r = " << wb << ", Expn.r = " << we);
  CHECK(worst <= kUlpBound);
  // Base.r just above 1 and a large Expn.r: the table's chop stops at P = 15, so U1 + U2 =
  // 1/16 + log2 (G / A1 [15]) cancels (U2's rounding, 2^-57, against a sum of 1.4e-7), and
  // Expn.r scales that error: the library's own loss (the test above: bit for bit the source's
  // algorithm), measured at most 20 ulp here; the bound allows 24
  double near_one = 0;
  for (double b : {1.0000001, 1.000001, 0.9999999}) {
    for (double e : grid(-300.0, 300.0, 601)) near_one = std::max(near_one, ulps(dpower(b, e).value, std::pow(b, e)));
  }
  INFO("worst " << near_one << " ulp with Base.r within 1e-6 of 1");
  CHECK(near_one <= 24.0);
}

TEST_CASE("maths library: DPOWER's special cases as dpowfl.occ defines them", "[maths][real64][dpower]") {
  const auto p = [](double b, double e) { return dpower(b, e).value; };
  // NaNs: REAL64OP (Base.r, Add, Expn.r) passes a NaN on
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  CHECK(bits(p(nan, 2.0)) == bits(nan));
  CHECK(bits(p(2.0, nan)) == bits(nan));
  CHECK(std::isnan(p(nan, nan)));
  // Base.r < Zero: undefined.NaN, even for an integral exponent (C's pow (-2, 2) is 4)
  CHECK(bits(p(-2.0, 2.0)) == kDUndefinedNaN);
  CHECK(bits(p(-kInf, 3.0)) == kDUndefinedNaN);
  // Base.r = Zero: Expn.r <= 0 undefined.NaN; Expn.r = +Inf unstable.NaN; otherwise Base.r
  CHECK(bits(p(0.0, 0.0)) == kDUndefinedNaN);
  CHECK(bits(p(0.0, -3.0)) == kDUndefinedNaN);
  CHECK(bits(p(0.0, kInf)) == kDUnstableNaN);
  CHECK(bits(p(-0.0, 2.5)) == 0x8000000000000000ull);
  // 0 < Base.r < 1 and Expn.r infinite; Base.r = 1
  CHECK(p(0.5, kInf) == 0.0);
  CHECK(p(0.5, -kInf) == kInf);
  CHECK(bits(p(1.0, kInf)) == kDUnstableNaN);
  CHECK(bits(p(1.0, -kInf)) == kDUnstableNaN);
  CHECK(p(1.0, 123.0) == 1.0);
  // Base.r = +Inf: Expn.r >= 1 DRInf, Expn.r <= -1 DZero, between undefined.NaN (C: Inf, 0)
  CHECK(p(kInf, 1.0) == kInf);
  CHECK(p(kInf, 7.0) == kInf);
  CHECK(p(kInf, -1.0) == 0.0);
  CHECK(bits(p(kInf, 0.5)) == kDUndefinedNaN);
  CHECK(bits(p(kInf, -0.5)) == kDUndefinedNaN);
  // Expn.r = 1: Base.r exactly; 1 < Base.r and Expn.r infinite
  CHECK(p(3.7, 1.0) == 3.7);
  CHECK(p(2.0, kInf) == kInf);
  CHECK(p(2.0, -kInf) == 0.0);
  // Expn.r = 0 comes out exactly (dpowfl.occ:134); exact powers of two
  CHECK(p(3.0, 0.0) == 1.0);
  CHECK(p(2.0, 10.0) == 1024.0);
  CHECK(p(2.0, -3.0) == 0.125);
  // over- and underflow: DABS (Expn.r) > W (Limit / L) and IW1 > BMax
  CHECK(p(10.0, 400.0) == kInf);
  CHECK(p(10.0, -400.0) == 0.0);
  CHECK(p(0.1, 400.0) == 0.0);
  CHECK(p(0.1, -400.0) == kInf);
  CHECK(p(2.0, 1024.0) == kInf);
}

namespace {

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

}  // namespace

// DPOWER (2.0, 1.0): the special cases tested in turn down to Expn.r = 1: Result := Base.r.
// Frame (declaration order): Result 0-1, ExpnNotFinite 2, the four orders 3-6, P 7, M 8, IW1 9,
// G 10, U1 12, U2 14, W 16, W2 18, the INT temporary 20, the addresses A 21 and a 22, Z 23, V 25,
// R 27, Y1 29, Y2 31, W1 33, L 35: 36 words, ajw -37 (one nfix); Iptr 36, Base.r's address 37,
// Expn.r's 38: one pfix on every access to a parameter and on ajw 37.
TEST_CASE("maths library: DPOWER (2.0, 1.0) costs the hand-summed instruction sequence of its path", "[maths][real64][dpower][costs]") {
  // DIEEECOMPARE (X, K): K's address (ldc #40, one pfix; ldpi), X's (ldl: one pfix), then the
  // routine (forall/ie64comp.occ): DORDERED, REAL64GT (Y, X) false, REAL64EQ (Y, X), the order
  // stored; stl order after the return
  const Path ordered = Path{{Instr::call, 2}, {Instr::ldl, 0}, {Instr::fpldnldb, 0}, {Instr::ldl, 0},
                            {Instr::fpldnldb, 0}, {Instr::fpordered, 0}, {Instr::cj_not_taken, 0}};
  const auto predicate = [](Instr op) {
    return Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::call, 2}, {Instr::ldl, 0}, {Instr::fpldnldb, 0},
                {Instr::ldl, 0}, {Instr::fpldnldb, 0}, {op, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ret, 0}};
  };
  const auto compare = [&](bool equal) {
    return Path{{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::ldl, 1}} + ordered + predicate(Instr::fpgt) +
           Path{{Instr::cj_taken, 0}} + predicate(Instr::fpeq) +
           Path{{equal ? Instr::cj_not_taken : Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0},
                {Instr::j, 0}, {Instr::ldl, 0}, {Instr::ret, 0}} +
           Path{{Instr::stl, 0}};
  };
  const Path test = {{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}};  // ldl order; eqc k; cj (false)
  const Path path =
      Path{{Instr::ldlp, 0}, {Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}} +
      Path{{Instr::ldl, 1}, {Instr::fpldnldb, 0}, {Instr::fpnotfinite, 0}, {Instr::stl, 0}} +  // ExpnNotFinite
      compare(false) + compare(false) + compare(false) + compare(true) +
      Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},  // a NaN
           {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},
           {Instr::ldl, 0}, {Instr::eqc, 1}, {Instr::cj_taken, 0}} +  // Base.r < Zero (eqc -1: nfix)
      test +                                                          // Base.r = Zero
      Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} +                   // ExpnNotFinite AND ...
      test +                                                          // Base.r = 1
      Path{{Instr::ldl, 1}, {Instr::fpldnldb, 0}, {Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}} +  // DNOTFINITE (Base.r)
      Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}} +                             // Expn.r = 1
      Path{{Instr::ldl, 1}, {Instr::ldnl, 0}, {Instr::stl, 0}, {Instr::ldl, 1}, {Instr::ldnl, 0}, {Instr::stl, 0},
           {Instr::j, 0}} +                                                                            // Result := Base.r
      Path{{Instr::ldlp, 0}, {Instr::fpldnldb, 0}, {Instr::ajw, 1}, {Instr::ret, 0}};                 // RESULT; ajw 37
  const Call c = dpower(2.0, 1.0);
  INFO("hand-summed: " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(c.value == 2.0);
}
