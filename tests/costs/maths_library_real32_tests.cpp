// The REAL32 maths routines beyond SIN/COS (occam_kernels/maths/inmos_maths_atan.cpp,
// _asin_acos.cpp, _exp_log.cpp, _hyperbolic.cpp, inmos_real32_support.cpp): their values
// against the C++ library within a stated ulp bound, the special cases the occam source defines,
// and for each routine one path's cycles summed by hand from the instruction sequence.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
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
using t800::Real32;
using t800::Workspace;

namespace {

using Body = Fp<float> (*)(Workspace&, float);

struct Call {
  float value;
  std::uint64_t cycles;
};

// The routine called on a variable at slot 0 of a fresh caller: ldl x, then the body.
Call call(Body body, float x) {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  const Real32 v(ws, x);
  ws.op(Instr::ldl, v.slot());
  const Fp<float> r = body(ws, x);
  return {r.value(), m.p.pending()};
}

// Distance of a REAL32 result from the exact value in units of the last place of the REAL32
// nearest the exact value.
double ulps(float r, double exact) {
  const float e = static_cast<float>(exact);
  const float ulp = std::nextafter(std::fabs(e), std::numeric_limits<float>::infinity()) - std::fabs(e);
  return std::fabs(static_cast<double>(r) - exact) / ulp;
}

// The bound of the value checks: the Cody & Waite REAL32 algorithms are accurate to a few
// units in the last place (Cody & Waite, ch. 5-13: one to two ulp of error in the
// approximation, plus the rounding of each of the few operations after it). Where the
// result is near zero and the function is not (ALOG near 1, ACOS near 1), a relative bound is
// meaningless: there the check is absolute, 4 ulp of the argument-sized quantity named.
constexpr double kUlpBound = 4.0;

std::vector<float> grid(float lo, float hi, int n) {
  std::vector<float> out;
  for (int i = 0; i <= n; ++i) out.push_back(lo + (hi - lo) * static_cast<float>(i) / static_cast<float>(n));
  return out;
}

void check_values(Body body, double (*exact)(double), const std::vector<float>& xs, double bound = kUlpBound) {
  double worst = 0;
  float worst_x = 0;
  for (float x : xs) {
    const double u = ulps(call(body, x).value, exact(static_cast<double>(x)));
    if (u > worst) {
      worst = u;
      worst_x = x;
    }
  }
  INFO("worst " << worst << " ulp at x = " << worst_x);
  CHECK(worst <= bound);
}

double atan_d(double x) { return std::atan(x); }
double asin_d(double x) { return std::asin(x); }
double acos_d(double x) { return std::acos(x); }
double exp_d(double x) { return std::exp(x); }
double log_d(double x) { return std::log(x); }
double log10_d(double x) { return std::log10(x); }
double sinh_d(double x) { return std::sinh(x); }
double cosh_d(double x) { return std::cosh(x); }
double tanh_d(double x) { return std::tanh(x); }

bool bits_equal(float a, std::uint32_t bits) { return std::bit_cast<std::uint32_t>(a) == bits; }

constexpr std::uint32_t kUndefinedNaN = 0x7F800010u;  // mathhdr.inc
const float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::bit_cast<float>(0x7FC00001u);

// ---- hand-summed paths ---------------------------------------------------------------------

struct Step {
  Instr op;
  int prefixes;  // pfix/nfix bytes of the operand, counted by hand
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

// Pieces every path uses (all slots below 16: ldlp/ldl take no prefix).
const Path kLoadLocal = {{Instr::ldlp, 0}, {Instr::fpldnlsn, 0}};                           // ldlp n; fpldnlsn
const Path kLoadConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlsn, 0}};          // ldc #40; ldpi; fpldnlsn
const Path kAddConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnladdsn, 0}};
const Path kMulConst = {{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmulsn, 0}};
const Path kMulLocal = {{Instr::ldlp, 0}, {Instr::fpldnlmulsn, 0}};
const Path kAddLocal = {{Instr::ldlp, 0}, {Instr::fpldnladdsn, 0}};
const Path kStore = {{Instr::ldlp, 0}, {Instr::fpstnlsn, 0}, {Instr::fpchkerr, 0}};         // x := e
const Path kAbs = {{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpuabs, 0}};               // ldc #0B; fpentry
const Path kFarCall = {{Instr::call, 2}};   // pfix 4; pfix 0; call 0: offset #400
const Path kNearCall = {{Instr::call, 1}};  // pfix 8; call 0: offset #80
const Path kEnter = {{Instr::ajw, 1}};      // ajw -size: one nfix
const Path kLeave = {{Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};  // RESULT
const Path kNotFinite = kLoadLocal + Path{{Instr::fpnotfinite, 0}, {Instr::cj_taken, 0}};        // finite
// x > constant, not true: cj taken to the next guard
const Path kGreaterConstFalse = kLoadLocal + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};
// Zero > x (x < Zero), false: fpldzero
const Path kNegativeFalse = Path{{Instr::fpldzerosn, 0}} + kLoadLocal + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}};
// N := INT32 ROUND (X * K); XWork := REAL32 ROUND ((REAL64 X) - ((REAL64 ROUND N) * DK))
const Path kReduce = kLoadLocal + kMulConst +
                     Path{{Instr::fprtoi32, 0}, {Instr::ldlp, 0}, {Instr::fpstnli32, 0}} + kLoadLocal +
                     Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur32tor64, 0},
                          {Instr::ldlp, 0}, {Instr::fpi32tor64, 0},
                          {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0}, {Instr::fpsub, 0},
                          {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur64tor32, 0}} +
                     kStore;

// The exp kernel after the reduction (expfl.occ and hyperfl.occ's exp): Z, GPZ, the rational
// form passed to SCALEB with (INT N) + 1, SCALEB for 1 <= N + 1 <= 126 (one WHILE pass), the
// result stored to RWork.
Path exp_kernel() {
  const Path z = kLoadLocal + kMulLocal + kStore;                              // Z := XWork * XWork
  const Path gpz = kLoadLocal + kMulConst + kAddConst + kMulLocal + kStore;    // XWork * ((Z * A0) + A1)
  const Path arg = kLoadLocal + kMulConst + kAddConst +                        // B0 + (Z * B1)
                   kLoadLocal + Path{{Instr::fpsub, 0}} +                      // - GPZ
                   kLoadLocal + Path{{Instr::fpdivsn, 0}} +                    // GPZ / (...)
                   kAddConst;                                                  // B0 + ...
  const Path pass = {{Instr::ldlp, 0}, {Instr::fpstnlsn, 0},                   // the REAL32 to a temporary
                     {Instr::ldl, 0}, {Instr::adc, 0},                         // ldl N; adc 1
                     {Instr::ldl, 0}};                                         // ldl temporary
  // SCALEB as occ21-asm prints rscaleb.occ: WHILE m <> 0 is `ldl m; cj`, the constants' table
  // address kept in a local (constptr), two `j` at the end of an IF branch inside the WHILE.
  const Path scaleb_loop_test = {{Instr::ldl, 0}};
  const Path scaleb =
      kFarCall + kEnter +
      Path{{Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::stl, 0}} +               // constptr := the table
      Path{{Instr::ldl, 0}, {Instr::stl, 0},                                   // X := Y
           {Instr::ldl, 0}, {Instr::stl, 0}} +                                 // m := n
      scaleb_loop_test + Path{{Instr::cj_not_taken, 0}} +                      // WHILE m <> 0
      Path{{Instr::ldl, 0}, {Instr::ldc, 1}, {Instr::gt, 0}, {Instr::cj_taken, 0},   // m > 126
           {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::cj_taken, 0},   // ldc -126 (nfix 7): m < -126
           {Instr::ldl, 0}, {Instr::adc, 1}, {Instr::ldc, 0}, {Instr::ldc, 0},      // m + 127 (pfix 7); 0; 9
           {Instr::lshr_base, 0}, {Instr::stl, 0}, {Instr::stl, 0}} +               // lshr; Z.int; temp
      kLoadLocal + kMulLocal + kStore +                                        // X := X * Z
      Path{{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}} +   // m := 0; IF's end; back
      scaleb_loop_test + Path{{Instr::cj_taken, 0}} +                          // m = 0: out
      kLeave;
  return z + gpz + arg + pass + scaleb + kStore;                               // RWork := SCALEB (...)
}
// lshr's time beyond its base row: 9 places (cost_table.hpp long_shift_extra: n for n < 32).
constexpr std::uint64_t kLshr9Extra = 9;

}  // namespace

// ---- values ----------------------------------------------------------------------------------

TEST_CASE("maths library: ATAN matches std::atan within 4 ulp", "[maths][real32]") {
  check_values(&kernels::ATAN_body, atan_d, grid(-1.0f, 1.0f, 2001));
  check_values(&kernels::ATAN_body, atan_d, grid(-100.0f, 100.0f, 2001));
  check_values(&kernels::ATAN_body, atan_d, {1e-6f, -3e-5f, 0.2679f, 0.268f, 1e6f, -2e7f, 3e38f});
}

TEST_CASE("maths library: ASIN and ACOS match std::asin and std::acos within 4 ulp", "[maths][real32]") {
  check_values(&kernels::ASIN_body, asin_d, grid(-1.0f, 1.0f, 2001));
  // ACOS near 1 is near 0: its error is checked in ulps of pi/2 there (absolute), elsewhere
  // relative.
  check_values(&kernels::ACOS_body, acos_d, grid(-1.0f, 0.5f, 1501));
  double worst = 0;
  for (float x : grid(0.5f, 1.0f, 500)) {
    worst = std::max(worst, std::fabs(static_cast<double>(call(&kernels::ACOS_body, x).value) - std::acos(x)));
  }
  const double ulp_pi_by_2 = std::nextafter(1.5707964f, 2.0f) - 1.5707964f;
  INFO("worst |ACOS - acos| on [0.5, 1] = " << worst);
  CHECK(worst <= kUlpBound * ulp_pi_by_2);
}

TEST_CASE("maths library: EXP matches std::exp within 4 ulp", "[maths][real32]") {
  check_values(&kernels::EXP_body, exp_d, grid(-87.0f, 88.5f, 3001));
  check_values(&kernels::EXP_body, exp_d, grid(-1.0f, 1.0f, 2001));
}

TEST_CASE("maths library: ALOG and ALOG10 match std::log and std::log10 within 4 ulp", "[maths][real32]") {
  // away from 1, where the result is not near 0
  check_values(&kernels::ALOG_body, log_d, grid(1.5f, 1000.0f, 3001));
  check_values(&kernels::ALOG_body, log_d, grid(1e-3f, 0.7f, 3001));
  check_values(&kernels::ALOG_body, log_d, {1e-30f, 3e20f, 1e38f, 1e-40f /* denormal */});
  check_values(&kernels::ALOG10_body, log10_d, grid(1.5f, 1000.0f, 3001));
  check_values(&kernels::ALOG10_body, log10_d, grid(1e-3f, 0.7f, 3001));
  // near 1: absolute, 4 ulp of 1.0 (ln x ~ x - 1 is the size of the argument's offset)
  double worst = 0;
  for (float x : grid(0.7f, 1.5f, 2001)) {
    worst = std::max(worst, std::fabs(static_cast<double>(call(&kernels::ALOG_body, x).value) - std::log(x)));
  }
  INFO("worst |ALOG - log| on [0.7, 1.5] = " << worst);
  CHECK(worst <= kUlpBound * 0x1p-23);
}

TEST_CASE("maths library: SINH, COSH and TANH match std::sinh, std::cosh and std::tanh within 4 ulp", "[maths][real32]") {
  for (const auto& xs : {grid(-1.0f, 1.0f, 2001), grid(-89.0f, 89.0f, 3001)}) {
    check_values(&kernels::SINH_body, sinh_d, xs);
    check_values(&kernels::COSH_body, cosh_d, xs);
  }
  check_values(&kernels::TANH_body, tanh_d, grid(-10.0f, 10.0f, 4001));
}

// ---- special cases, as the occam source defines them ------------------------------------------

TEST_CASE("maths library: ATAN of infinities is +-PiBy2, of a NaN the NaN", "[maths][real32]") {
  const float pi_by_2 = std::bit_cast<float>(0x3FC90FDBu);
  CHECK(call(&kernels::ATAN_body, kInf).value == pi_by_2);
  CHECK(call(&kernels::ATAN_body, -kInf).value == -pi_by_2);
  CHECK(call(&kernels::ATAN_body, 3e38f).value == pi_by_2);  // XWork > XMax
  CHECK(bits_equal(call(&kernels::ATAN_body, kNaN).value, 0x7FC00001u));
}

TEST_CASE("maths library: ASIN and ACOS outside [-1, 1] are undefined.NaN; at +-1 the constants", "[maths][real32]") {
  for (float x : {1.0000001f, -2.0f, kInf, -kInf}) {
    CHECK(bits_equal(call(&kernels::ASIN_body, x).value, kUndefinedNaN));
    CHECK(bits_equal(call(&kernels::ACOS_body, x).value, kUndefinedNaN));
  }
  CHECK(call(&kernels::ASIN_body, 1.0f).value == std::bit_cast<float>(0x3FC90FDBu));
  CHECK(call(&kernels::ASIN_body, -1.0f).value == -std::bit_cast<float>(0x3FC90FDBu));
  CHECK(call(&kernels::ACOS_body, 1.0f).value == 0.0f);
  CHECK(call(&kernels::ACOS_body, -1.0f).value == std::bit_cast<float>(0x40490FDBu));
  CHECK(bits_equal(call(&kernels::ASIN_body, kNaN).value, 0x7FC00001u));
}

TEST_CASE("maths library: EXP overflows to RInf, underflows to Zero; of -Inf Zero, of +Inf RInf", "[maths][real32]") {
  CHECK(call(&kernels::EXP_body, 89.0f).value == kInf);  // X > XMax
  CHECK(call(&kernels::EXP_body, -104.0f).value == 0.0f);  // PosX > XMin
  CHECK(call(&kernels::EXP_body, kInf).value == kInf);
  CHECK(call(&kernels::EXP_body, -kInf).value == 0.0f);
  CHECK(bits_equal(call(&kernels::EXP_body, kNaN).value, 0x7FC00001u));
  CHECK(call(&kernels::EXP_body, 0.0f).value == 1.0f);
}

TEST_CASE("maths library: ALOG of X <= 0 and of infinities is undefined.NaN; ALOG10 keeps the NaN", "[maths][real32]") {
  for (float x : {0.0f, -0.0f, -1.0f, kInf, -kInf}) {
    CHECK(bits_equal(call(&kernels::ALOG_body, x).value, kUndefinedNaN));
    CHECK(bits_equal(call(&kernels::ALOG10_body, x).value, kUndefinedNaN));
  }
  CHECK(call(&kernels::ALOG_body, 1.0f).value == 0.0f);
  CHECK(bits_equal(call(&kernels::ALOG_body, kNaN).value, 0x7FC00001u));
}

TEST_CASE("maths library: SINH and COSH beyond XMax are infinite, TANH beyond its XMax +-1", "[maths][real32]") {
  CHECK(call(&kernels::SINH_body, 90.0f).value == kInf);
  CHECK(call(&kernels::SINH_body, -90.0f).value == -kInf);
  CHECK(call(&kernels::SINH_body, -kInf).value == -kInf);  // transmitted
  CHECK(call(&kernels::COSH_body, -90.0f).value == kInf);
  CHECK(call(&kernels::COSH_body, -kInf).value == kInf);
  CHECK(call(&kernels::TANH_body, 9.0f).value == 1.0f);
  CHECK(call(&kernels::TANH_body, -9.0f).value == -1.0f);
  CHECK(call(&kernels::TANH_body, -kInf).value == -1.0f);
  CHECK(bits_equal(call(&kernels::TANH_body, kNaN).value, 0x7FC00001u));
}

// ---- cycles, summed by hand ------------------------------------------------------------------

// ATAN (0.2): finite, |X| <= 1, X >= 0: Result := ReducedATan (XWork); 0.2 < 2 - sqrt(3), so
// not reduced. ATAN frame: Result 0, XWork 1, order 2, Iptr 3, X 4; ReducedATan: RWork 0,
// XWork 1, G 2, Reduced 3, Iptr 4, X 5.
TEST_CASE("maths library: ATAN (0.2) costs the hand-summed instruction sequence of its path", "[maths][real32][costs]") {
  const Path reduced_atan =
      Path{{Instr::ldl, 0}} + kNearCall + kEnter +                      // ldl XWork; call
      kLoadLocal + kLoadConst + Path{{Instr::fpgt, 0}, {Instr::cj_taken, 0}} +  // X > TwoSubR3
      Path{{Instr::ldc, 0}, {Instr::stl, 0},                            // Reduced := FALSE
           {Instr::ldl, 0}, {Instr::stl, 0}} +                          // XWork := X
      kLoadLocal + kMulLocal + kStore +                                 // G
      // RWork := (((((P1 * G) + P0) * G) / (G + Q0)) * XWork) + XWork
      kLoadConst + kMulLocal + kAddConst + kMulLocal +                  // ((P1 * G) + P0) * G
      kLoadLocal + kAddConst + Path{{Instr::fpdivsn, 0}} +              // / (G + Q0)
      kMulLocal + kAddLocal + kStore +
      Path{{Instr::ldl, 0}, {Instr::cj_taken, 0}} +                     // IF Reduced
      kLeave;
  const Path path = Path{{Instr::ldl, 0}} + kFarCall + kEnter + kNotFinite +
                    kLoadLocal + kAbs + kStore +                        // VAL XWork IS ABS (X)
                    kGreaterConstFalse +                                // XWork > XMax
                    kGreaterConstFalse +                                // XWork > One
                    kNegativeFalse +                                    // X < Zero
                    reduced_atan + kStore +                             // Result := ...
                    kLeave;
  const Call c = call(&kernels::ATAN_body, 0.2f);
  INFO("hand-summed: " << sum(path) << " cycles");
  CHECK(c.cycles == sum(path));
  CHECK(ulps(c.value, std::atan(0.2)) <= kUlpBound);
}

// ASIN (0.3) and ACOS (0.3): |X| <= 1/2, the TRUE branch. Frame: Result 0, XWork 1, Y 2, G 3,
// RWork 4, Iptr 5, X 6.
TEST_CASE("maths library: ASIN (0.3) and ACOS (0.3) cost the hand-summed sequence of their path", "[maths][real32][costs]") {
  const Path guards = Path{{Instr::ldl, 0}} + kFarCall + kEnter + kNotFinite +
                      kLoadLocal + kAbs + kStore +                      // VAL XWork IS ABS (X)
                      kGreaterConstFalse +                              // XWork > One
                      kLoadLocal + kLoadConst + Path{{Instr::fpeq, 0}, {Instr::cj_taken, 0}} +  // XWork = One
                      kGreaterConstFalse;                               // XWork > Half
  // X + (X * ((((P2 * G) + P1) * G)/(((G + Q1) * G) + Q0)))
  const Path rational = kLoadConst + kMulLocal + kAddConst + kMulLocal +   // ((P2 * G) + P1) * G
                        kLoadLocal + kAddConst + kMulLocal + kAddConst +   // ((G + Q1) * G) + Q0
                        Path{{Instr::fpdivsn, 0}} + kMulLocal + kAddLocal;
  const Path g = kLoadLocal + kMulLocal + kStore;                       // VAL G IS X * X
  const Path asin = guards + g + rational + kStore + kLeave;
  // PiBy2 - (...): the right operand needs all three registers, so it goes first; then the
  // constant is pushed and fprev puts the operands of fpsub the right way round
  const Path acos = guards + g + rational + kLoadConst + Path{{Instr::fprev, 0}, {Instr::fpsub, 0}} + kStore + kLeave;
  const Call a = call(&kernels::ASIN_body, 0.3f);
  const Call b = call(&kernels::ACOS_body, 0.3f);
  INFO("ASIN " << sum(asin) << ", ACOS " << sum(acos) << " cycles");
  CHECK(a.cycles == sum(asin));
  CHECK(b.cycles == sum(acos));
}

// EXP (1.0): N = 1, SCALEB by 2^(N + 1) in one WHILE pass. EXP frame: RWork 0, PosX 1, XWork 2,
// Z 3, GPZ 4, order 5, N 6, Iptr 7, X 8; SCALEB: X 0, m 1, temp 2, Z.int 3, Iptr 4, Y 5, n 6.
TEST_CASE("maths library: EXP (1.0) costs the hand-summed instruction sequence of its path", "[maths][real32][costs]") {
  const Path path = Path{{Instr::ldl, 0}} + kFarCall + kEnter + kNotFinite +
                    kLoadLocal + kAbs + kStore +                        // VAL PosX IS ABS (X)
                    kGreaterConstFalse +                                // X > XMax
                    kGreaterConstFalse +                                // PosX > XMin
                    kReduce + exp_kernel() + kLeave;
  const Call c = call(&kernels::EXP_body, 1.0f);
  INFO("hand-summed: " << sum(path) + kLshr9Extra << " cycles");
  CHECK(c.cycles == sum(path) + kLshr9Extra);
  CHECK(ulps(c.value, std::exp(1.0)) <= kUlpBound);
}

// ALOG (2.0) and ALOG10 (2.0): FLOATING.UNPACK gives N = 1, XWork = 1.0, halved to 0.5 <= C0:
// the ZNum branch, then N /= 0: the REAL64 N ln 2 term. ALOG frame: RWork 0, XWork 1, Z 2,
// ZNum 3, ZDen 4, W 5, N 6, Iptr 7, X 8; FLOATING.UNPACK: n 0, X 1, exp 2, frac 3, places 4,
// Iptr 5, Y 6.
TEST_CASE("maths library: ALOG (2.0) and ALOG10 (2.0) cost the hand-summed sequence of their path", "[maths][real32][costs]") {
  const Path unpack =
      Path{{Instr::ldl, 0}} + kFarCall + kEnter +
      Path{{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::dup, 0}, {Instr::bsub, 0},  // 0, Y << 1
           {Instr::ldc, 0}, {Instr::lshl_base, 0}, {Instr::stl, 0}, {Instr::stl, 0},  // SHIFTLEFT 8
           {Instr::ldl, 0}, {Instr::eqc, 1}, {Instr::cj_taken, 0},               // exp = RealExp (pfix f)
           {Instr::ldl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},  // (Y << 1) = 0
           {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},               // exp = 0
           {Instr::ldl, 0}, {Instr::adc, 1}, {Instr::stl, 0},                    // n := exp - Bias (nfix 7)
           {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::ldc, 0},                    // Bias (pfix 7), frac, 9
           {Instr::lshr_base, 0}, {Instr::stl, 0}, {Instr::stl, 0},              // SHIFTRIGHT
           {Instr::ldlp, 0}, {Instr::fpldnlsn, 0}, {Instr::ldl, 0},              // RESULT n, X
           {Instr::ajw, 0}, {Instr::ret, 0},
           {Instr::stl, 0}} +                                                    // N :=
      kStore;                                                                    // XWork :=
  constexpr std::uint64_t kShiftExtra = 8 + 9;  // lshl 8 places, lshr 9
  const Path alog =
      kFarCall + kEnter + kNotFinite +
      kLoadLocal + Path{{Instr::fpldzerosn, 0}, {Instr::fpgt, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +  // X <= Zero
      unpack +
      kLoadLocal + Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpudivby2, 0}} + kStore +  // DIVBY2 (#11)
      kGreaterConstFalse +                                                 // XWork > C0
      kLoadLocal + kLoadConst + Path{{Instr::fpsub, 0}} + kStore +         // ZNum := XWork - Half
      kLoadLocal + kMulConst + kAddConst + kStore +                        // ZDen := (ZNum * Half) + Half
      kLoadLocal + kLoadLocal + Path{{Instr::fpdivsn, 0}} + kStore +       // Z := ZNum / ZDen
      kLoadLocal + kMulLocal + kStore +                                    // W := Z * Z
      kLoadLocal + kMulConst + kLoadLocal + kAddConst + Path{{Instr::fpdivsn, 0}} +  // (W * A0)/(W + B0)
      kMulLocal + kAddLocal + kStore +                                     // Z + (Z * ...)
      Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +       // IF N = 0
      kLoadLocal + Path{{Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur32tor64, 0},
                        {Instr::ldlp, 0}, {Instr::fpi32tor64, 0},
                        {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::fpldnlmuldb, 0},
                        {Instr::fpadd, 0},
                        {Instr::ldc, 0}, {Instr::fpentry, 0}, {Instr::fpur64tor32, 0}} + kStore +
      kLeave;
  const Path alog_path = Path{{Instr::ldl, 0}} + alog;
  // ALOG10: ldl X; call ALOG (near); NLog :=; ISNAN (NLog); NLog := NLog * LogE
  Path alog_near = alog;
  alog_near[0] = kNearCall[0];
  const Path alog10_path = Path{{Instr::ldl, 0}} + kFarCall + kEnter + Path{{Instr::ldl, 0}} + alog_near + kStore +
                           kLoadLocal + Path{{Instr::fpnan, 0}, {Instr::cj_taken, 0}} +
                           kLoadLocal + kMulConst + kStore + kLeave;
  const Call a = call(&kernels::ALOG_body, 2.0f);
  const Call b = call(&kernels::ALOG10_body, 2.0f);
  INFO("ALOG " << sum(alog_path) + kShiftExtra << ", ALOG10 " << sum(alog10_path) + kShiftExtra << " cycles");
  CHECK(a.cycles == sum(alog_path) + kShiftExtra);
  CHECK(b.cycles == sum(alog10_path) + kShiftExtra);
  CHECK(a.value == static_cast<float>(std::log(2.0)));
}

// SINH (0.5), TANH (0.3): the polynomial branches; COSH (0.5): hyperfl.occ's exp. SINH frame:
// Result 0, XWork 1, EX 2, G 3, Iptr 4, X 5; COSH: Result 0, XWork 1, EX 2, Iptr 3, X 4;
// exp: RWork 0, XWork 1, Z 2, GPZ 3, N 4, Iptr 5, X 6; TANH: RWork 0, XWork 1, G 2, order 3.
TEST_CASE("maths library: SINH (0.5), COSH (0.5) and TANH (0.3) cost the hand-summed sequence of their path", "[maths][real32][costs]") {
  const Path head = Path{{Instr::ldl, 0}} + kFarCall + kEnter + kNotFinite + kLoadLocal + kAbs + kStore;
  const Path sinh = head + kGreaterConstFalse + kGreaterConstFalse +     // XWork > XMax, > XBig
                    kLoadConst + kLoadLocal + Path{{Instr::fpgt, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}} +  // XWork >= One
                    kLoadLocal + kMulLocal + kStore +                    // G := X * X
                    // X + (X * (G * (((P1 * G) + P0) / (G + Q0))))
                    kLoadConst + kMulLocal + kAddConst + kLoadLocal + kAddConst + Path{{Instr::fpdivsn, 0}} +
                    kMulLocal + kMulLocal + kAddLocal + kStore + kLeave;
  const Path exp = Path{{Instr::ldl, 0}} + kNearCall + kEnter + kReduce + exp_kernel() + kLeave;
  const Path cosh = head + kGreaterConstFalse + kGreaterConstFalse +
                    exp + kStore +                                       // VAL EX IS exp (XWork)
                    // DIVBY2 (EX + (One/EX))
                    kLoadConst + kLoadLocal + Path{{Instr::fpdivsn, 0}} + kAddLocal +
                    Path{{Instr::ldc, 1}, {Instr::fpentry, 0}, {Instr::fpudivby2, 0}} + kStore + kLeave;
  const Path tanh = head + kGreaterConstFalse + kGreaterConstFalse +     // XWork > XMax, > Ln3By2
                    kLoadLocal + kMulLocal + kStore +                    // G := XWork * XWork
                    // X + (((((P1 * G) + P0) * G) / (G + Q0)) * X)
                    kLoadConst + kMulLocal + kAddConst + kMulLocal + kLoadLocal + kAddConst +
                    Path{{Instr::fpdivsn, 0}} + kMulLocal + kAddLocal + kStore + kLeave;
  const Call s = call(&kernels::SINH_body, 0.5f);
  const Call c = call(&kernels::COSH_body, 0.5f);
  const Call t = call(&kernels::TANH_body, 0.3f);
  INFO("SINH " << sum(sinh) << ", COSH " << sum(cosh) + kLshr9Extra << ", TANH " << sum(tanh) << " cycles");
  CHECK(s.cycles == sum(sinh));
  CHECK(c.cycles == sum(cosh) + kLshr9Extra);
  CHECK(t.cycles == sum(tanh));
}
