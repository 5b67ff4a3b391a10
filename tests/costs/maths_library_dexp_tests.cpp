// The REAL64 DEXP, DALOG, DALOG10, DSINH, DCOSH and DTANH (occam_kernels/maths/
// inmos_maths_dexp_dlog.cpp, inmos_maths_dhyperbolic.cpp): values against the C++ library within
// a stated ulp bound over grids, the special cases the occam sources define, and one path of
// each summed by hand from its instruction sequence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "emulator/t800/run_time_error.hpp"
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

// |r - exact| in ulps of the exact value's magnitude (glibc's exp, log, log10, sinh, cosh, tanh
// as the exact value: within 1-2 ulp, which the bound covers). An exact zero is met exactly.
double ulps(double r, double exact) {
  if (exact == 0) return r == 0 ? 0 : std::numeric_limits<double>::infinity();
  const double ulp = std::nextafter(std::fabs(exact), std::numeric_limits<double>::infinity()) - std::fabs(exact);
  return std::fabs(r - exact) / ulp;
}

// Cody & Waite's REAL64 rational forms: a few ulp (the approximation's error, the rounding of
// the operations after it, the reference's own ulp): the bound allows 8.
constexpr double kUlpBound = 8.0;

double worst(Body body, double (*exact)(double), double from, double to, double step) {
  double w = 0;
  for (double x = from; x <= to; x += step) w = std::max(w, ulps(call(body, x).value, exact(x)));
  return w;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kDUndefinedNaN = 0x7FF0000200000000ull;
const double kNaN = std::bit_cast<double>(0x7FF8000000000123ull);
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

}  // namespace

TEST_CASE("maths library: DEXP matches std::exp within 8 ulp from underflow to overflow", "[maths][real64][dexp]") {
  const double w = worst(&kernels::DEXP_body, [](double x) { return std::exp(x); }, -745.0, 709.7, 0.0503);
  const double small = worst(&kernels::DEXP_body, [](double x) { return std::exp(x); }, -2.0, 2.0, 0.000513);
  INFO("worst DEXP " << w << " ulp on [-745, 709.7], " << small << " on [-2, 2]");
  CHECK(w <= kUlpBound);
  CHECK(small <= kUlpBound);
}

TEST_CASE("maths library: DALOG and DALOG10 match std::log and std::log10 within 8 ulp", "[maths][real64][dalog]") {
  double w_log = 0, w_log10 = 0;
  std::vector<double> xs;
  for (double t = -744.0; t <= 709.0; t += 0.0491) xs.push_back(std::exp(t));  // denormals to near DBL_MAX
  for (double x = 0.5; x <= 2.0; x += 0.000137) xs.push_back(x);              // about 1, where the result is near 0
  for (double x : xs) {
    w_log = std::max(w_log, ulps(call(&kernels::DALOG_body, x).value, std::log(x)));
    w_log10 = std::max(w_log10, ulps(call(&kernels::DALOG10_body, x).value, std::log10(x)));
  }
  INFO("worst DALOG " << w_log << " ulp, DALOG10 " << w_log10 << " ulp over " << xs.size() << " arguments");
  CHECK(w_log <= kUlpBound);
  CHECK(w_log10 <= kUlpBound);
  CHECK(call(&kernels::DALOG_body, 1.0).value == 0.0);
}

TEST_CASE("maths library: DSINH, DCOSH and DTANH match std:: within 8 ulp", "[maths][real64][dhyperbolic]") {
  const auto sinh = [](double x) { return std::sinh(x); };
  const auto cosh = [](double x) { return std::cosh(x); };
  const auto tanh = [](double x) { return std::tanh(x); };
  const double ws = worst(&kernels::DSINH_body, sinh, -710.0, 710.0, 0.0217);
  const double ws_small = worst(&kernels::DSINH_body, sinh, -1.5, 1.5, 0.000217);
  const double wc = worst(&kernels::DCOSH_body, cosh, -710.0, 710.0, 0.0217);
  const double wt = worst(&kernels::DTANH_body, tanh, -20.0, 20.0, 0.000717);
  INFO("worst DSINH " << ws << " ulp (" << ws_small << " on [-1.5, 1.5]), DCOSH " << wc << ", DTANH " << wt);
  CHECK(ws <= kUlpBound);
  CHECK(ws_small <= kUlpBound);
  CHECK(wc <= kUlpBound);
  CHECK(wt <= kUlpBound);
}

TEST_CASE("maths library: DEXP and DALOG's special cases are the sources'", "[maths][real64][dexp][dalog]") {
  // dexpfl.occ: DIEEECOMPARE's CASE for Inf and NaN; X > XMax is DRInf, DABS (X) > XMin (745.5) DZero
  CHECK(call(&kernels::DEXP_body, kInf).value == kInf);
  CHECK(bits(call(&kernels::DEXP_body, -kInf).value) == bits(0.0));
  CHECK(bits(call(&kernels::DEXP_body, kNaN).value) == bits(kNaN));
  CHECK(call(&kernels::DEXP_body, 709.79).value == kInf);
  CHECK(bits(call(&kernels::DEXP_body, -745.6).value) == bits(0.0));
  // dexpfl.occ's XMax, 709.78271299999994, is above ln (MaxReal) = 709.78271289338397: between the
  // two DSCALEB's last product overflows, which its fpchkerr makes an error (HALT mode)
  CHECK_THROWS_AS(call(&kernels::DEXP_body, std::bit_cast<double>(0x40862E42FF08893Bull)), t800::RunTimeError);
  CHECK(ulps(call(&kernels::DEXP_body, 709.782712893).value, std::exp(709.782712893)) <= kUlpBound);
  CHECK(call(&kernels::DEXP_body, 0.0).value == 1.0);
  // dalogfl.occ: a NaN transmitted; an infinity, zero and X < 0 are Dundefined.NaN
  for (double x : {kInf, -kInf, 0.0, -0.0, -1.0, -1e-310}) {
    CHECK(bits(call(&kernels::DALOG_body, x).value) == kDUndefinedNaN);
    CHECK(bits(call(&kernels::DALOG10_body, x).value) == kDUndefinedNaN);
  }
  CHECK(bits(call(&kernels::DALOG_body, kNaN).value) == bits(kNaN));
  CHECK(bits(call(&kernels::DALOG10_body, kNaN).value) == bits(kNaN));
  CHECK(ulps(call(&kernels::DALOG_body, std::numeric_limits<double>::denorm_min()).value, -744.4400719213812) <= kUlpBound);
}

TEST_CASE("maths library: DSINH, DCOSH and DTANH's special cases are dhyperfl.occ's", "[maths][real64][dhyperbolic]") {
  CHECK(call(&kernels::DSINH_body, kInf).value == kInf);  // infinities and NaNs transmitted
  CHECK(call(&kernels::DSINH_body, -kInf).value == -kInf);
  CHECK(bits(call(&kernels::DSINH_body, kNaN).value) == bits(kNaN));
  CHECK(call(&kernels::DSINH_body, 711.0).value == kInf);  // beyond XMax
  CHECK(call(&kernels::DSINH_body, -711.0).value == -kInf);
  CHECK(call(&kernels::DCOSH_body, kInf).value == kInf);
  CHECK(call(&kernels::DCOSH_body, -kInf).value == kInf);
  CHECK(bits(call(&kernels::DCOSH_body, kNaN).value) == bits(kNaN));
  CHECK(call(&kernels::DCOSH_body, -711.0).value == kInf);
  CHECK(call(&kernels::DTANH_body, kInf).value == 1.0);
  CHECK(call(&kernels::DTANH_body, -kInf).value == 1.0);  // the source's CASE: less.than gives DOne too
  CHECK(bits(call(&kernels::DTANH_body, kNaN).value) == bits(kNaN));
  CHECK(call(&kernels::DTANH_body, 20.0).value == 1.0);  // beyond XMax (19.06)
  CHECK(call(&kernels::DTANH_body, -20.0).value == -1.0);
  CHECK(bits(call(&kernels::DSINH_body, -0.0).value) == bits(-0.0));
}

// ---- one path of each, summed by hand ----------------------------------------------------------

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

// ldlp x (the caller); call #400 (two pfix); ajw -size (one nfix)
const Path kEnter = {{Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}};
const Path kLoadX = {{Instr::ldl, 0}, {Instr::fpldnldb, 0}};  // X by reference
const Path kLoadLocal = {{Instr::ldlp, 0}, {Instr::fpldnldb, 0}};
const Path kLoadConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnldb, 0}};  // ldc #40 (one pfix); ldpi
const Path kAddConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladddb, 0}};
const Path kMulConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0}};
const Path kMulLocal = {{Instr::ldlp, 0}, {Instr::fpldnlmuldb, 0}};
const Path kAddLocal = {{Instr::ldlp, 0}, {Instr::fpldnladddb, 0}};
const Path kStore = {{Instr::ldlp, 0}, {Instr::fpstnldb, 0}, {Instr::fpchkerr, 0}};
const Path kLeave = {{Instr::ldlp, 0}, {Instr::fpldnldb, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};
const Path kFinite = kLoadX + Path{{Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}};  // DNOTFINITE (X) false
const Path kAbsStore = kLoadX + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}} + kStore;  // XWork := DABS (X)
// a local > a constant, false: cj taken
const Path kLocalAboveConstFalse = kLoadLocal + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};
// DRInf by its words: ldc 0; stl; ldc #7FF00000 (seven pfix); stl
const Path kAssignInf = {{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::ldc, 7}, {Instr::stl, 0}};

}  // namespace

TEST_CASE("maths library: DEXP beyond XMax and of a NaN cost the hand-summed sequences of their paths", "[maths][real64][dexp][costs]") {
  // Frame: RWork 0-1, order 2, XWork 3-4, N 5, ok 6, Z 7-8, GPZ 9-10, Iptr 11, X's address 12.
  const Path over = kEnter + kFinite + kLoadX + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_not_taken, 0}} +
                    kAssignInf + Path{{Instr::j, 0}} + kLeave;
  const Call c = call(&kernels::DEXP_body, 800.0);
  CHECK(c.value == kInf);
  CHECK(c.cycles == sum(over));
  // NaN: DIEEECOMPARE (X, DZero) on its unordered path, the CASE's three tests, RWork := X by words
  const Path compare = Path{{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::ldl, 0}} +  // DZero's address, X's
                       Path{{Instr::call, 2}, {Instr::ldl, 0}, {Instr::fpldnldb, 0}, {Instr::ldl, 0}, {Instr::fpldnldb, 0},
                            {Instr::fpordered, 0}, {Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0},
                            {Instr::ldl, 0}, {Instr::ret, 0}} +
                       Path{{Instr::stl, 0}};  // order
  const Path cases = Path{{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},  // -1 (one nfix)
                          {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},  // 1
                          {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}, {Instr::j, 0}};   // 2
  const Path copy = {{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::stl, 0}};
  const Path nan = kEnter + kLoadX + Path{{Instr::fpnotfinite, 0}, {Instr::cj_not_taken, 0}} + compare + cases + copy +
                   Path{{Instr::j, 0}, {Instr::j, 0}} + kLeave;
  const Call n = call(&kernels::DEXP_body, kNaN);
  CHECK(n.cycles == sum(nan));
}

namespace {

// DALOG (2.0) after the caller's ldlp and the call's prefixes. Frame: RWork 0-1, XWork 2-3, N 4,
// Z 5-6, ZNum 7-8, W 9-10, RealN 11-12, Iptr 13, X's address 14.
Path dalog_of_two_after_call() {
  // DFLOATING.UNPACK (2.0): ldl X; ldlp XWork; its normal path (real64_support_tests.cpp
  // counts the same sequence); stl N
  const Path unpack =
      Path{{Instr::ldl, 0}, {Instr::ldlp, 0}, {Instr::call, 2}, {Instr::ajw, 1}} +
      Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::ldc, 0},
           {Instr::lshl_base, 0}, {Instr::stl, 0}, {Instr::stl, 0}} +
      Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::ldc, 0}, {Instr::lshl_base, 0},
           {Instr::stl, 0}, {Instr::stl, 0}} +
      Path{{Instr::ldl, 0}, {Instr::eqc, 2}, {Instr::cj_taken, 0}} +
      Path{{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::ldl, 0}, {Instr::ldnl, 0},
           {Instr::or_, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +
      Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}, {Instr::ldl, 0}, {Instr::adc, 2}, {Instr::stl, 0},
           {Instr::j, 0}} +
      Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::lshr_base, 0}, {Instr::stl, 0}, {Instr::stl, 0}} +
      Path{{Instr::ldc, 2}, {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::lshr_base, 0}, {Instr::stl, 0}, {Instr::stl, 0},
           {Instr::j, 0}} +
      Path{{Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::stnl, 0}, {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::stnl, 0},
           {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}} +
      Path{{Instr::stl, 0}};
  const Path halve = kLoadLocal + Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpudivby2, 0}} + kStore;  // #11: one pfix
  const Path c0_false = kLocalAboveConstFalse;  // XWork (0.5) > C0
  // ZNum := XWork - DHalf; Z := ZNum / ((ZNum * DHalf) + DHalf); j
  const Path z = kLoadLocal + kLoadConst + Path{{Instr::fpsub, 0}} + kStore + kLoadLocal + kMulConst + kAddConst +
                 kLoadLocal + Path{{Instr::fpdivdb, 0}} + kStore + Path{{Instr::j, 0}};
  const Path w = kLoadLocal + kMulLocal + kStore;  // W := Z * Z
  const Path numerator = kLoadConst + kMulLocal + kAddConst + kMulLocal + kAddConst + kMulLocal;
  const Path denominator = kLoadLocal + kAddConst + kMulLocal + kAddConst + kMulLocal + kAddConst;
  const Path rwork = numerator + denominator + Path{{Instr::fpdivdb, 0}} + kMulLocal + kAddLocal + kStore;
  // N = 1: ldl N; cj not taken; RealN := REAL64 ROUND N; RWork := (RWork + (RealN * C2)) + (RealN * C1); j; j
  const Path scale = Path{{Instr::ldl, 0}, {Instr::cj_not_taken, 0}} +
                     Path{{Instr::ldlp, 0}, {Instr::fpi32tor64, 0}} + kStore +
                     kLoadLocal + kMulConst + kAddLocal + kLoadLocal + kMulConst + Path{{Instr::fpadd, 0}} + kStore +
                     Path{{Instr::j, 0}, {Instr::j, 0}};
  const Path positive = kLoadX + Path{{Instr::fpldzerodb, 0}, {Instr::fpgt, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}};
  return Path{{Instr::ajw, 1}} + kFinite + positive + unpack + halve + c0_false + z + w + rwork + scale + kLeave;
}

}  // namespace

TEST_CASE("maths library: DALOG (2.0) and DALOG10 (2.0) cost the hand-summed sequences of their paths", "[maths][real64][dalog][costs]") {
  const std::uint64_t shifts = 11 + 12 + 12 + 12;  // DFLOATING.UNPACK's lshl 11, 12 and lshr 12, 12 places
  const Path dalog = Path{{Instr::ldlp, 0}, {Instr::call, 2}} + dalog_of_two_after_call();
  const Call c = call(&kernels::DALOG_body, 2.0);
  CHECK(ulps(c.value, std::log(2.0)) <= kUlpBound);
  CHECK(c.cycles == sum(dalog) + shifts);
  // DALOG10: ajw -5 (RWork 0-1, NLog 2-3, Iptr 4, X 5); ldl X; DALOG one pfix away; NLog := ...;
  // DISNAN (NLog) false; RWork := NLog * LogE; j
  const Path dalog10 = kEnter + Path{{Instr::ldl, 0}, {Instr::call, 1}} + dalog_of_two_after_call() + kStore +
                       kLoadLocal + Path{{Instr::fpnan, 0}, {Instr::cj_taken, 0}} + kLoadLocal + kMulConst + kStore +
                       Path{{Instr::j, 0}} + kLeave;
  const Call d = call(&kernels::DALOG10_body, 2.0);
  CHECK(ulps(d.value, std::log10(2.0)) <= kUlpBound);
  CHECK(d.cycles == sum(dalog10) + shifts);
}

TEST_CASE("maths library: DSINH (0.5), DCOSH beyond XMax and DTANH (0.3) cost the hand-summed sequences of their paths", "[maths][real64][dhyperbolic][costs]") {
  // DSINH: Result 0-1, XWork 2-3, EX 4-5, G 6-7, Iptr 8, X 9. The rational form below 1.
  const Path one_above_false = kLoadConst + kLoadLocal + Path{{Instr::fpgt, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}};
  const Path g = kLoadLocal + kMulLocal + kStore;
  const Path dsinh_rational = kLoadConst + kMulLocal + kAddConst + kMulLocal + kAddConst + kMulLocal + kAddConst +  // P
                              kLoadLocal + kAddConst + kMulLocal + kAddConst + kMulLocal + kAddConst +              // Q
                              Path{{Instr::fpdivdb, 0}} + kMulLocal + Path{{Instr::ldl, 0}, {Instr::fpldnlmuldb, 0}} +
                              Path{{Instr::ldl, 0}, {Instr::fpldnladddb, 0}} + kStore;
  const Path dsinh = kEnter + kFinite + kAbsStore + kLocalAboveConstFalse + kLocalAboveConstFalse + one_above_false + g +
                     dsinh_rational + Path{{Instr::j, 0}} + kLeave;
  const Call s = call(&kernels::DSINH_body, 0.5);
  CHECK(ulps(s.value, std::sinh(0.5)) <= kUlpBound);
  CHECK(s.cycles == sum(dsinh));
  // DCOSH (800): Result 0-1, XWork 2-3, EX 4-5, Iptr 6, X 7; XWork > XMax: DRInf
  const Path dcosh = kEnter + kFinite + kAbsStore + kLoadLocal + kLoadConst +
                     Path{{Instr::fpgt, 0}, {Instr::cj_not_taken, 0}} + kAssignInf + Path{{Instr::j, 0}} + kLeave;
  const Call c = call(&kernels::DCOSH_body, 800.0);
  CHECK(c.value == kInf);
  CHECK(c.cycles == sum(dcosh));
  // DTANH (0.3): RWork 0-1, order 2, XWork 3-4, G 5-6, Iptr 7, X 8. The rational form below ln 3 / 2.
  const Path dtanh_rational = kLoadConst + kMulLocal + kAddConst + kMulLocal + kAddConst + kMulLocal +  // P
                              kLoadLocal + kAddConst + kMulLocal + kAddConst + kMulLocal + kAddConst +  // Q
                              Path{{Instr::fpdivdb, 0}} + Path{{Instr::ldl, 0}, {Instr::fpldnlmuldb, 0}} +
                              Path{{Instr::ldl, 0}, {Instr::fpldnladddb, 0}} + kStore;
  const Path dtanh = kEnter + kFinite + kAbsStore + kLocalAboveConstFalse + kLocalAboveConstFalse + g + dtanh_rational +
                     Path{{Instr::j, 0}} + kLeave;
  const Call t = call(&kernels::DTANH_body, 0.3);
  CHECK(ulps(t.value, std::tanh(0.3)) <= kUlpBound);
  CHECK(t.cycles == sum(dtanh));
}

// DEXP's general case and dhyperfl.occ's Dexp run the same lines (DARGUMENT.REDUCE's two
// IEEE64QUOTREMs, the rational form, DSCALEB: call_cost_tests.cpp sums the reduction's branches
// for DSIN). What each routine adds around them is summed by hand here: after taking it away,
// all four leave the same kernel.
TEST_CASE("maths library: DEXP, DSINH, DCOSH and DTANH at 1.5 cost their own code, hand-summed, plus one shared kernel", "[maths][real64][dexp][dhyperbolic][costs]") {
  const double x = 1.5;
  // DEXP: both guards false; RWork := the kernel's DSCALEB (...); j
  const Path dexp = kEnter + kFinite + kLoadX + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +
                    kLoadX + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}} + kLoadConst +
                    Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} + kStore + Path{{Instr::j, 0}} + kLeave;
  // Dexp (XWork) from a routine of the same file: ldlp XWork; call (one pfix); ajw -11; the
  // kernel; RWork := ...; RESULT; then EX := Dexp (...)
  const Path dexp_call = Path{{Instr::ldlp, 0}, {Instr::call, 1}, {Instr::ajw, 1}} + kStore + kLeave + kStore;
  const Path dcosh = kEnter + kFinite + kAbsStore + kLocalAboveConstFalse + kLocalAboveConstFalse + dexp_call +
                     kLoadConst + kLoadLocal + Path{{Instr::fpdivdb, 0}} + kAddLocal +               // EX + (DOne/EX)
                     Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpudivby2, 0}} + kStore +  // DDIVBY2
                     Path{{Instr::j, 0}} + kLeave;
  const Path dsinh = kEnter + kFinite + kAbsStore + kLocalAboveConstFalse + kLocalAboveConstFalse +
                     kLoadConst + kLoadLocal + Path{{Instr::fpgt, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}} +  // >= DOne
                     dexp_call + Path{{Instr::fpldzerodb, 0}} + kLoadX + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +  // X < 0
                     kLoadConst + kLoadLocal + Path{{Instr::fpdivdb, 0}} + kLoadLocal + Path{{Instr::fpsub, 0}} +  // EX - (DOne/EX)
                     Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpudivby2, 0}} + kStore +
                     Path{{Instr::j, 0}, {Instr::j, 0}} + kLeave;
  // DTANH: above ln 3 / 2, X > 0; Dexp (DMULBY2 (XWork)) through occ21's two temporaries;
  // DOne + ...; DTwo; fprev; fpdiv; DOne; fprev; fpsub
  const Path dtanh = kEnter + kFinite + kAbsStore + kLocalAboveConstFalse + kLoadLocal + kLoadConst +
                     Path{{Instr::fpgt, 0}, {Instr::cj_not_taken, 0}} + kLoadX +
                     Path{{Instr::fpldzerodb, 0}, {Instr::fpgt, 0}, {Instr::cj_not_taken, 0}} + kLoadLocal +
                     Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpumulby2, 0}} + kStore +
                     Path{{Instr::ldl, 0}, {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::stl, 0}} +
                     Path{{Instr::ldlp, 0}, {Instr::call, 1}, {Instr::ajw, 1}} + kStore + kLeave +  // Dexp, its result on the stack
                     kAddConst + kLoadConst + Path{{Instr::fprev, 0}, {Instr::fpdivdb, 0}} + kLoadConst +
                     Path{{Instr::fprev, 0}, {Instr::fpsub, 0}} + kStore + Path{{Instr::j, 0}, {Instr::j, 0}} + kLeave;
  const Call e = call(&kernels::DEXP_body, x), s = call(&kernels::DSINH_body, x), c = call(&kernels::DCOSH_body, x),
             t = call(&kernels::DTANH_body, x);
  CHECK(ulps(e.value, std::exp(x)) <= kUlpBound);
  const std::uint64_t kernel = e.cycles - sum(dexp);
  INFO("the kernel at 1.5: " << kernel << " cycles");
  CHECK(s.cycles - sum(dsinh) == kernel);
  CHECK(c.cycles - sum(dcosh) == kernel);
  // DTANH's Dexp sees 2X = 3.0: its kernel is DEXP (3.0)'s
  CHECK(t.cycles - sum(dtanh) == call(&kernels::DEXP_body, 2 * x).cycles - sum(dexp));
  CHECK(kernel > 1000);  // two IEEE64QUOTREMs (each more than 380, call_cost_tests.cpp) and the rest
}
