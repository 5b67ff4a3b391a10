// The REAL64 compiler-library routines (occam_kernels/maths/inmos_real64_support.cpp): DSCALEB
// against std::ldexp and the host's own IEEE products, DFLOATING.UNPACK against std::frexp, bit
// for bit; DIEEECOMPARE against the host's comparisons; one path of each summed by hand from the
// instruction sequence occ21 emits for it.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "emulator/t800/run_time_error.hpp"
#include "occam_kernels/maths/inmos_real64_support.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::Instr;
using t800::MemoryConfig;
using t800::Workspace;
namespace lib = kernels::inmos_library;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

struct Scaled {
  double value;
  std::uint64_t cycles;
};
Scaled scaleb(double y, std::int32_t n, bool error_checks = true) {
  Machine m;
  t800::CompileOptions o;
  o.error_checks = error_checks;
  Workspace ws(m.p, MemoryConfig{}, o);
  const double r = lib::dscaleb_body(ws, y, n).value();
  return {r, m.p.pending()};
}

// dscaleb.occ's algorithm in the host's IEEE arithmetic (round to nearest, denormals), the
// independent reading of the library's value: each multiplication rounds once. `exact_before_last`:
// every product but the last was exact (scaling it back gives the factor's operand again), so
// the value is Y * 2^n rounded once, ldexp's.
struct HostScaled {
  double value;
  bool exact_before_last;
};
HostScaled host_dscaleb(double y, std::int64_t n) {
  double x = y;
  bool exact = true, last_exact = true;
  while (n != 0) {
    exact = exact && last_exact;
    const int k = n > 1022 ? 1022 : n < -1022 ? -1022 : static_cast<int>(n);
    const double product = x * std::ldexp(1.0, k);  // 2^k, normal for |k| <= 1022
    last_exact = !std::isfinite(product) || product * std::ldexp(1.0, -k) == x;
    x = product;
    n -= k;
  }
  return {x, exact};
}

std::vector<double> operands() {
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 1.5, 0.1, -0.3, 3.141592653589793, 1e300, -1e-300,
                           std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(), 0x1.fffffffffffffp-1023, 0x1.0000000000001p-1070,
                           std::numeric_limits<double>::max(), 0x1.5555555555555p-3, 0x1.fffffffffffffp0};
  return v;
}

}  // namespace

TEST_CASE("DSCALEB is ldexp bit for bit wherever one rounding is made, the host's products everywhere", "[maths][real64][dscaleb]") {
  int compared = 0, same_as_ldexp = 0, two_roundings_differ = 0;
  for (double y : operands()) {
    for (int n = -2200; n <= 2200; n += 7) {
      const HostScaled expected = host_dscaleb(y, n);
      if (std::isfinite(y) && !std::isfinite(expected.value)) continue;  // an overflow: the next tests
      const double r = scaleb(y, n).value;
      INFO("Y = " << y << ", n = " << n);
      CHECK(bits(r) == bits(expected.value));
      ++compared;
      if (expected.exact_before_last) {
        CHECK(bits(r) == bits(std::ldexp(y, n)));
        ++same_as_ldexp;
      } else if (bits(r) != bits(std::ldexp(y, n))) {
        ++two_roundings_differ;
      }
    }
  }
  INFO(compared << " products, " << same_as_ldexp << " rounded once (= ldexp); " << two_roundings_differ
                << " rounded twice differ from ldexp");
  CHECK(two_roundings_differ >= 1);  // the two roundings show: 1e300 * 2^-2046 is one ulp below ldexp
  CHECK(same_as_ldexp > 7000);
}

TEST_CASE("DSCALEB of a zero, an infinity or a NaN is itself, for any n, large ones too", "[maths][real64][dscaleb]") {
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  for (std::int32_t n : {0, 1, -1, 5000, -5000, 1 << 20, -(1 << 20)}) {
    CHECK(bits(scaleb(0.0, n).value) == bits(0.0));
    CHECK(bits(scaleb(-0.0, n).value) == bits(-0.0));
    CHECK(scaleb(kInf, n).value == kInf);
    CHECK(scaleb(-kInf, n).value == -kInf);
    CHECK(bits(scaleb(nan, n).value) == bits(nan));
  }
  // the extreme n: about 2.1 million passes of the WHILE loop, each a multiplication
  CHECK(bits(scaleb(0.0, std::numeric_limits<std::int32_t>::max()).value) == bits(0.0));
  CHECK(bits(scaleb(-0.0, std::numeric_limits<std::int32_t>::min()).value) == bits(-0.0));
  // a finite Y's underflow is no error: the product rounds to zero
  CHECK(bits(scaleb(1.0, -1200).value) == bits(0.0));
  CHECK(bits(scaleb(-3.0, std::numeric_limits<std::int32_t>::min()).value) == bits(-0.0));
  CHECK(scaleb(1.0, -1074).value == std::numeric_limits<double>::denorm_min());
}

TEST_CASE("DSCALEB's overflow is the FPU's error at the store's fpchkerr; without the checks, infinity", "[maths][real64][dscaleb]") {
  CHECK_THROWS_AS(scaleb(1.0, 1024), t800::RunTimeError);
  CHECK_THROWS_AS(scaleb(-1e300, 100), t800::RunTimeError);
  CHECK_THROWS_AS(scaleb(std::numeric_limits<double>::denorm_min(), std::numeric_limits<std::int32_t>::max()), t800::RunTimeError);
  CHECK(scaleb(1.0, 1023).value == 0x1p1023);
  CHECK(scaleb(1.0, 1024, false).value == kInf);
  CHECK(scaleb(-1e300, 100, false).value == -kInf);
}

// DSCALEB (1.5, 3): one pass through the TRUE branch. Frame: X 0-1, m 2, temp 3, Z 4-5, Iptr 6,
// Y's address 7, n 8 (ajw -7: the model's frame counts the Iptr word, docs/cost-model.md).
TEST_CASE("DSCALEB (1.5, 3) costs the hand-summed sequence occ21 emits for its path", "[maths][real64][dscaleb][costs]") {
  const Path path = Path{{Instr::call, 2}, {Instr::ajw, 1}} +                             // call #400; ajw -7
                    Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0},               // X := Y, word 0
                         {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0}} +             // and word 1
                    Path{{Instr::ldl, 0}, {Instr::stl, 0}} +                              // m := n
                    Path{{Instr::ldl, 0}, {Instr::cj_not_taken, 0}} +                     // WHILE m <> 0
                    Path{{Instr::ldl, 0}, {Instr::ldc, 2}, {Instr::gt, 0}, {Instr::cj_taken, 0}} +  // m > 1022
                    Path{{Instr::ldc, 2}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::cj_taken, 0}} +  // m < -1022
                    Path{{Instr::ldc, 0}, {Instr::stl, 0}} +                              // Z.int [lo] := 0
                    Path{{Instr::ldl, 0}, {Instr::adc, 2}, {Instr::ldc, 0}, {Instr::ldc, 0}, {Instr::lshr_base, 0},
                         {Instr::stl, 0}, {Instr::stl, 0}} +                              // SHIFTRIGHT (m + 1023, 0, 12)
                    Path{{Instr::ldlp, 0}, {Instr::fpldnldb, 0}, {Instr::ldlp, 0}, {Instr::fpldnlmuldb, 0},
                         {Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}} +  // X := X * Z
                    Path{{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}} +  // m := 0; j; j
                    Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} +                         // WHILE: m = 0
                    Path{{Instr::ldlp, 0}, {Instr::fpldnldb, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};  // RESULT X
  const std::uint64_t lshr_places = 12;  // lshr by 12: n + 3 cycles, the base row's pfix and 3 plus 12
  const Scaled s = scaleb(1.5, 3);
  CHECK(s.value == 12.0);
  CHECK(s.cycles == sum(path) + lshr_places);
  // Each pass of the loop with m > 1022 adds the first test taken, the product by a constant
  // (its address ldc #40; ldpi) and m := m - 1022.
  const Path above = Path{{Instr::ldl, 0}, {Instr::cj_not_taken, 0}} +
                     Path{{Instr::ldl, 0}, {Instr::ldc, 2}, {Instr::gt, 0}, {Instr::cj_not_taken, 0}} +
                     Path{{Instr::ldlp, 0}, {Instr::fpldnldb, 0}, {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0},
                          {Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}} +
                     Path{{Instr::ldl, 0}, {Instr::adc, 2}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}};
  CHECK(scaleb(0x1.8p-1000, 3 + 1022).cycles == s.cycles + sum(above));  // 1.5 * 2^-1000 * 2^1022, then * 8
}

// ---- DFLOATING.UNPACK -------------------------------------------------------------------------

namespace {

struct Unpacked {
  lib::DUnpacked r;
  std::uint64_t cycles;
};
Unpacked unpack(double y) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const lib::DUnpacked r = lib::dfloating_unpack_body(ws, y);
  return {r, m.p.pending()};
}

}  // namespace

TEST_CASE("DFLOATING.UNPACK is frexp's exponent less one and twice its fraction, bit for bit, denormals too", "[maths][real64][dfunpack]") {
  std::vector<double> ys = operands();
  for (int e = -1074; e <= 1023; e += 3) {
    ys.push_back(std::ldexp(1.0, e));
    ys.push_back(-std::ldexp(1.2345678901234567, e));
    ys.push_back(std::nextafter(std::ldexp(1.0, e), 0.0));
  }
  int checked = 0;
  for (double y : ys) {
    if (y == 0 || !std::isfinite(y)) continue;
    int e = 0;
    const double fraction = std::frexp(std::fabs(y), &e);  // |y| = fraction * 2^e, fraction in [0.5, 1)
    const lib::DUnpacked r = unpack(y).r;
    INFO("Y = " << y);
    CHECK(r.n == e - 1);
    CHECK(bits(r.x) == bits(2 * fraction));
    ++checked;
  }
  CHECK(checked > 2000);
}

TEST_CASE("DFLOATING.UNPACK of zero, an infinity or a NaN is CAUSEERROR: a run-time error", "[maths][real64][dfunpack]") {
  for (double y : {0.0, -0.0, kInf, -kInf, std::numeric_limits<double>::quiet_NaN()}) {
    CHECK_THROWS_AS(unpack(y), t800::RunTimeError);
  }
}

// DFLOATING.UNPACK (2.0): the normal path. Frame: n 0, X 1-2, exp 3, frac 4, places 5, Iptr 6,
// the result's address 7, Y's address 8 (ajw -7).
namespace {
const Path kUnpackHead = Path{{Instr::call, 2}, {Instr::ajw, 1}} +
                         Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::dup, 0}, {Instr::bsub, 0},
                              {Instr::ldc, 0}, {Instr::lshl_base, 0}, {Instr::stl, 0}, {Instr::stl, 0}} +  // exp, frac := (:59)
                         Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0},
                              {Instr::ldc, 0}, {Instr::lshl_base, 0}, {Instr::stl, 0}, {Instr::stl, 0}} +  // X := (:60)
                         Path{{Instr::ldl, 0}, {Instr::eqc, 2}, {Instr::cj_taken, 0}} +                     // exp = #7FF
                         Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::ldl, 0},
                              {Instr::ldnl, 0}, {Instr::or_, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}};  // = 0
const Path kUnpackTail = Path{{Instr::j, 0}} +
                         Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::lshr_base, 0},
                              {Instr::stl, 0}, {Instr::stl, 0}} +                                           // :90
                         Path{{Instr::ldc, 2}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::lshr_base, 0},
                              {Instr::stl, 0}, {Instr::stl, 0}, {Instr::j, 0}} +                            // :91
                         Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::stnl, 0}, {Instr::ldl, 0}, {Instr::ldl, 0},
                              {Instr::stnl, 0}, {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};         // RESULT n, X
}  // namespace

TEST_CASE("DFLOATING.UNPACK (2.0) and of a denormal cost the hand-summed sequences of their paths", "[maths][real64][dfunpack][costs]") {
  // the shifts' places: lshl 11 and 12, lshr 12 twice
  const std::uint64_t shifts = 11 + 12 + 12 + 12;
  const Path normal = kUnpackHead + Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +  // exp = 0
                      Path{{Instr::ldl, 0}, {Instr::adc, 2}, {Instr::stl, 0}} + kUnpackTail;       // n := exp - 1023
  const Unpacked two = unpack(2.0);
  CHECK(two.r.n == 1);
  CHECK(two.r.x == 1.0);
  CHECK(two.cycles == sum(normal) + shifts);
  // 2^-1040: fraction bit 34 of 52 set, so X (the fraction << 12, bit 46) has 17 leading zeros:
  // norm 17 places (n + 5 cycles), then lshl 1
  const Path denormal = kUnpackHead + Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}} +
                        Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::norm_base, 0}, {Instr::stl, 0}, {Instr::stl, 0},
                             {Instr::stl, 0}} +                                                           // NORMALISE
                        Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::adc, 2}, {Instr::sub, 0}, {Instr::stl, 0}} +  // n :=
                        Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::lshl_base, 0}, {Instr::stl, 0},
                             {Instr::stl, 0}} +                                                           // << 1
                        kUnpackTail;
  const Unpacked d = unpack(0x1p-1040);
  CHECK(d.r.n == -1040);
  CHECK(d.r.x == 1.0);
  CHECK(d.cycles == sum(denormal) + shifts + 17 + 1);
}

// ---- DIEEECOMPARE -----------------------------------------------------------------------------

namespace {

struct Compared {
  int order;
  std::uint64_t cycles;
};
Compared compare(double x, double y) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const int r = lib::dieee_compare_body(ws, x, y);
  return {r, m.p.pending()};
}

}  // namespace

TEST_CASE("DIEEECOMPARE orders as the host's comparisons do, -0 = +0, a NaN unordered", "[maths][real64][dieeecompare]") {
  std::vector<double> vs = operands();
  vs.insert(vs.end(), {kInf, -kInf, std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
                       std::bit_cast<double>(0x7FF0000000000001ull)});
  for (double x : vs) {
    for (double y : vs) {
      const int expected = std::isnan(x) || std::isnan(y) ? 2 : x < y ? -1 : x == y ? 0 : 1;
      INFO(x << " vs " << y);
      CHECK(compare(x, y).order == expected);
    }
  }
}

TEST_CASE("DIEEECOMPARE (1.0, 0.0) and (NaN, 0.0) cost the hand-summed sequences occ21 emits", "[maths][real64][dieeecompare][costs]") {
  const Path ordered = Path{{Instr::call, 2}} +  // call #400 (no ajw: the result lives in the call's third word)
                       Path{{Instr::ldl, 0}, {Instr::fpldnldb, 0}, {Instr::ldl, 0}, {Instr::fpldnldb, 0},
                            {Instr::fpordered, 0}};  // DORDERED (X, Y)
  const Path predicate = [](Instr op) {
    return Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::call, 2}, {Instr::ldl, 0}, {Instr::fpldnldb, 0},
                {Instr::ldl, 0}, {Instr::fpldnldb, 0}, {op, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ret, 0}};
  }(Instr::fpgt);
  const Path equal = Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::call, 2}, {Instr::ldl, 0}, {Instr::fpldnldb, 0},
                          {Instr::ldl, 0}, {Instr::fpldnldb, 0}, {Instr::fpeq, 0}, {Instr::stl, 0}, {Instr::ldl, 0},
                          {Instr::ret, 0}};
  const Path greater = ordered + Path{{Instr::cj_not_taken, 0}} + predicate + Path{{Instr::cj_taken, 0}} + equal +
                       Path{{Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0},
                            {Instr::ldl, 0}, {Instr::ret, 0}};
  const Compared g = compare(1.0, 0.0);
  CHECK(g.order == 1);
  CHECK(g.cycles == sum(greater));
  const Path unordered = ordered + Path{{Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0},
                                        {Instr::ldl, 0}, {Instr::ret, 0}};
  const Compared u = compare(std::numeric_limits<double>::quiet_NaN(), 0.0);
  CHECK(u.order == 2);
  CHECK(u.cycles == sum(unordered));
  // -1.0: REAL64GT (Y, X) is true: ldc -1 (one nfix) and no REAL64EQ
  const Path less = ordered + Path{{Instr::cj_not_taken, 0}} + predicate +
                    Path{{Instr::cj_not_taken, 0}, {Instr::ldc, 1}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0},
                         {Instr::ldl, 0}, {Instr::ret, 0}};
  CHECK(compare(-1.0, 0.0).cycles == sum(less));
}

TEST_CASE("order := DIEEECOMPARE (X, DZero) and its CASE charge the addresses, the call and occ21's selection tests", "[maths][real64][dieeecompare][costs]") {
  for (double x : {kInf, -kInf, std::numeric_limits<double>::quiet_NaN()}) {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    t800::Int32 order(ws);
    const t800::Real64 v(ws, x);  // a local: its address ldlp
    const int o = lib::dieee_compare_with_zero_case(ws, order, v);
    const Compared alone = compare(x, 0.0);
    const Path pass = Path{{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::ldlp, 0}};  // DZero's address, X's
    const Path store = Path{{Instr::stl, 0}};
    const Path minus_one_fails = Path{{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0}};
    const Path one_fails = Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0}};
    Path tests;
    if (o == -1) tests = Path{{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_taken, 0}};
    if (o == 1) tests = minus_one_fails + Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_taken, 0}};
    if (o == 2) tests = minus_one_fails + one_fails + Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}, {Instr::j, 0}};
    CHECK(o == alone.order);
    CHECK(order.value() == o);
    CHECK(m.p.pending() == sum(pass) + alone.cycles + sum(store + tests));
  }
}

TEST_CASE("DMULBY2 is fpumulby2 and exact", "[maths][real64]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const t800::Real64 v(ws, 0.3);
  const double r = lib::multiply_by_2(load(v)).value();
  CHECK(r == 0.6);
  // ldlp; fpldnldb; ldc #12 (one pfix); fpentry; fpumulby2
  CHECK(m.p.pending() == cyc(Instr::ldlp) + cyc(Instr::fpldnldb) + cyc(Instr::ldc) + kPrefix + cyc(Instr::fpentry) +
                             cyc(Instr::fpumulby2));
}
