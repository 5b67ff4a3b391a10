// COPYSIGN, LOGB, NEXTAFTER, SCALEB and the REAL64 twins (occam_kernels/maths/ieee_recommended.cpp,
// inmos_real32_support.cpp's scaleb_body): their values against the C++ library's IEEE functions
// over random bit patterns, where the INMOS library differs from IEEE 754 that difference checked
// as the library's source defines it, and one path of each summed by hand from occ21-asm's code
// for the library's file. kernels::call_cost passes the arguments as occ21 does: `ldl y; ldl x`
// (REAL32 and INT in words), `ldlp y; ldlp x` (REAL64 by reference), slots 0 and 1 (0-1, 2-3).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>

#include "occam_kernels/maths/call_cost.hpp"
#include "occam_kernels/maths/ieee_recommended.hpp"
#include "occam_kernels/maths/inmos_real32_support.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using t800::Instr;

namespace {

struct Step {
  Instr op;
  int prefixes = 0;  // pfix/nfix bytes of the operand, counted by hand
};
std::uint64_t sum(std::initializer_list<std::initializer_list<Step>> parts) {
  std::uint64_t s = 0;
  for (const auto& part : parts) {
    for (const Step& st : part) s += cyc(st.op) + static_cast<std::uint64_t>(st.prefixes) * kPrefix;
  }
  return s;
}
const std::initializer_list<Step> kCall = {{Instr::call, 2}};  // pfix 4; pfix 0; call 0: offset #400

float f32(std::uint32_t b) { return std::bit_cast<float>(b); }
std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// A routine's value, its body called directly (kernels::call_cost's double interface would turn
// a signalling NaN quiet): the arguments as the routine takes them.
template <class F, class... A>
F value(t800::Fp<F> (*body)(t800::Workspace&, F, A...), F x, A... rest) {
  costs_test::Machine m;
  t800::Workspace ws(m.p, t800::MemoryConfig{}, {});
  return body(ws, x, rest...).value();
}

// Random REAL32 bit patterns, a quarter of them in the exceptional classes (zeros, denormals,
// infinities, NaNs) and a quarter near 1.0.
float random32(std::mt19937& g) {
  const std::uint32_t r = static_cast<std::uint32_t>(g());
  switch (r % 8) {
    case 0: return f32(r & 0x8000'0000u);                              // +-0
    case 1: return f32((r & 0x807F'FFFFu) | 1u);                       // a denormal
    case 2: return f32((r & 0x8000'0000u) | 0x7F80'0000u);             // +-Inf
    case 3: return f32(r | 0x7F80'0001u);                              // a NaN
    case 4: case 5: return f32((r & 0x807F'FFFFu) | 0x3F80'0000u);    // [1, 2) of either sign
    default: return f32(r);
  }
}
double random64(std::mt19937_64& g) {
  const std::uint64_t r = g();
  switch (r % 8) {
    case 0: return std::bit_cast<double>(r & 0x8000'0000'0000'0000u);
    case 1: return std::bit_cast<double>((r & 0x800F'FFFF'FFFF'FFFFu) | 1u);
    case 2: return std::bit_cast<double>((r & 0x8000'0000'0000'0000u) | 0x7FF0'0000'0000'0000u);
    case 3: return std::bit_cast<double>(r | 0x7FF0'0000'0000'0001u);
    case 4: case 5: return std::bit_cast<double>((r & 0x800F'FFFF'FFFF'FFFFu) | 0x3FF0'0000'0000'0000u);
    default: return std::bit_cast<double>(r);
  }
}

}  // namespace

TEST_CASE("COPYSIGN and DCOPYSIGN are IEEE copysign, bit for bit, NaNs included", "[maths][ieee]") {
  std::mt19937 g(1);
  std::mt19937_64 g64(1);
  for (int i = 0; i < 20000; ++i) {
    const float y = random32(g), z = random32(g);
    INFO(std::hex << bits(y) << " " << bits(z));
    CHECK(bits(value(&kernels::COPYSIGN_body, y, z)) == bits(std::copysign(y, z)));
    const double a = random64(g64), b = random64(g64);
    CHECK(bits(value(&kernels::DCOPYSIGN_body, a, b)) == bits(std::copysign(a, b)));
  }
}

TEST_CASE("LOGB and DLOGB are IEEE logb for normal numbers, zeros and infinities, and keep a NaN", "[maths][ieee]") {
  std::mt19937 g(2);
  std::mt19937_64 g64(2);
  for (int i = 0; i < 20000; ++i) {
    const float y = random32(g);
    const double d = random64(g64);
    INFO(std::hex << bits(y) << " " << bits(d));
    if (std::isnan(y)) CHECK(bits(value(&kernels::LOGB_body, y)) == bits(y));  // X.int := Y
    else if (std::fpclassify(y) != FP_SUBNORMAL) CHECK(value(&kernels::LOGB_body, y) == std::logb(y));
    if (std::isnan(d)) CHECK(bits(value(&kernels::DLOGB_body, d)) == bits(d));
    else if (std::fpclassify(d) != FP_SUBNORMAL) CHECK(value(&kernels::DLOGB_body, d) == std::logb(d));
  }
  // A denormal's exponent field is 0: the library gives 0 - Bias (rlogb.occ: `exp <> RealExp`
  // -> REAL32 ROUND (exp - Bias)), where IEEE's logb gives the exponent of its leading bit.
  CHECK(value(&kernels::LOGB_body, f32(1)) == -127.0f);
  CHECK(std::logb(f32(1)) == -149.0f);
  CHECK(value(&kernels::DLOGB_body, std::numeric_limits<double>::denorm_min()) == -1023.0);
  CHECK(value(&kernels::LOGB_body, -0.0f) == -std::numeric_limits<float>::infinity());
}

TEST_CASE("NEXTAFTER and DNEXTAFTER step as IEEE nextafter, but for the library's own rules", "[maths][ieee]") {
  std::mt19937 g(3);
  for (int i = 0; i < 40000; ++i) {
    const float y = random32(g);
    const float z = i % 4 == 0 ? y : i % 4 == 1 ? -y : random32(g);
    INFO(std::hex << bits(y) << " " << bits(z));
    const float x = value(&kernels::NEXTAFTER_body, y, z);
    if (std::isnan(y) || std::isnan(z)) {
      // the NaN passed on: of two, the one whose fraction is the larger as a signed word
      const float expected = !std::isnan(z) ? y : !std::isnan(y) ? z
                             : static_cast<std::int32_t>(bits(y) << 9) > static_cast<std::int32_t>(bits(z) << 9) ? y : z;
      CHECK(bits(x) == bits(expected));
    } else if (y == z) {
      CHECK(bits(x) == bits(y));  // the library keeps Y (and a zero's sign); IEEE gives Z
    } else {
      CHECK(bits(x) == bits(std::nextafter(y, z)));
    }
  }
  std::mt19937_64 g64(3);
  int quirks = 0;
  for (int i = 0; i < 40000; ++i) {
    const double y = random64(g64);
    double z = i % 4 == 0 ? y : i % 4 == 1 ? -y : random64(g64);
    // half of the rest share Y's high word, the case that compares the low words
    if (i % 8 == 2 && std::isfinite(y)) z = std::bit_cast<double>((bits(y) & 0xFFFF'FFFF'0000'0000u) | (g64() & 0xFFFF'FFFFu));
    INFO(std::hex << bits(y) << " " << bits(z));
    const double x = value(&kernels::DNEXTAFTER_body, y, z);
    if (std::isnan(y) || std::isnan(z)) {
      CHECK(std::isnan(x));
      if (!std::isnan(z)) CHECK(bits(x) == bits(y));
      if (!std::isnan(y)) CHECK(bits(x) == bits(z));
      continue;
    }
    if (y == z) {
      CHECK(bits(x) == bits(y));
      continue;
    }
    const auto y_hi = static_cast<std::uint32_t>(bits(y) >> 32), z_hi = static_cast<std::uint32_t>(bits(z) >> 32);
    const auto y_lo = static_cast<std::int32_t>(bits(y)), z_lo = static_cast<std::int32_t>(bits(z));
    const bool low_words_decide = y != 0 && y_hi == z_hi;
    if (low_words_decide && ((z_lo > y_lo) != (static_cast<std::uint32_t>(z_lo) > static_cast<std::uint32_t>(y_lo)))) {
      // dnxtaftr.occ compares the low words with `gt`, signed: across bit 31 it steps away from Z
      ++quirks;
      CHECK(bits(x) == bits(std::nextafter(y, z > y ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity())));
    } else {
      CHECK(bits(x) == bits(std::nextafter(y, z)));
    }
  }
  CHECK(quirks > 100);  // the signed comparison was met (about a sixteenth of the cases)
  // Y's low word #7FFFFFFF, Z's #80000000 (Z the next double up): `gt` finds Z[lo] the smaller
  const double y = std::bit_cast<double>(0x3FF0'0000'7FFF'FFFFu), z = std::bit_cast<double>(0x3FF0'0000'8000'0000u);
  CHECK(bits(value(&kernels::DNEXTAFTER_body, y, z)) == 0x3FF0'0000'7FFF'FFFEu);  // down, where IEEE goes up
}

TEST_CASE("SCALEB is ldexp, looping by 2^126 for large n, and stops on an overflow", "[maths][ieee]") {
  std::mt19937 g(4);
  for (int i = 0; i < 20000; ++i) {
    const float y = random32(g);
    const std::int32_t n = static_cast<std::int32_t>(g() % 601) - 300;
    INFO(std::hex << bits(y) << std::dec << " " << n);
    const float exact = std::ldexp(y, n);
    if (std::isfinite(y) && !std::isfinite(exact)) {
      // the FPU's overflow, raised by the fpchkerr after the store (HALT mode)
      CHECK_THROWS_WITH(value(&kernels::inmos_library::scaleb_body, y, n), Catch::Contains("REAL arithmetic overflow"));
      continue;
    }
    const float x = value(&kernels::inmos_library::scaleb_body, y, n);
    if (std::isnan(y)) CHECK(std::isnan(x));
    else CHECK(bits(x) == bits(exact));
  }
}

TEST_CASE("COPYSIGN, LOGB, NEXTAFTER and SCALEB cost occ21's code for the library's files", "[maths][ieee][costs]") {
  const std::initializer_list<Step> args = {{Instr::ldl}, {Instr::ldl}};
  const std::initializer_list<Step> args64 = {{Instr::ldlp}, {Instr::ldlp}};
  // rcpysign.occ: no ajw; mint; ldl Z; and; mint; not; ldl Y; and; or; stl X; RESULT: ldlp; fpldnlsn; ret
  CHECK(kernels::call_cost("COPYSIGN", 1.0, -2.0)->cycles ==
        sum({args, kCall,
             {{Instr::mint}, {Instr::ldl}, {Instr::and_}, {Instr::mint}, {Instr::not_}, {Instr::ldl}, {Instr::and_}, {Instr::or_},
              {Instr::stl}, {Instr::ldlp}, {Instr::fpldnlsn}, {Instr::ret}}}));
  // dcpysign.occ: ajw -2 (nfix); the high word's sign (ldl Y; ldnl 1 ...); X[lo] := Y[lo]
  CHECK(kernels::call_cost("DCOPYSIGN", 1.0, -2.0)->cycles ==
        sum({args64, kCall,
             {{Instr::ajw, 1}, {Instr::mint}, {Instr::ldl}, {Instr::ldnl}, {Instr::and_}, {Instr::mint}, {Instr::not_}, {Instr::ldl},
              {Instr::ldnl}, {Instr::and_}, {Instr::or_}, {Instr::stl}, {Instr::ldl}, {Instr::ldnl}, {Instr::stl}, {Instr::ldlp},
              {Instr::fpldnldb}, {Instr::ajw}, {Instr::ret}}}));
  // LOGB (1000): the finite branch. SHIFTLEFT (0, Y << 1, 8): ldc 0; ldl Y; dup; bsub; ldc 8;
  // lshl (8 beyond its base row); stl; stl. (Y << 1) = 0: no (cj taken); exp <> 255 (ldc 255:
  // pfix): yes; ldl exp; adc -127 (nfix); stl t; ldlp t; fpi32tor32; ldlp X; fpstnlsn; j
  CHECK(kernels::call_cost("LOGB", 1000.0)->cycles ==
        sum({{{Instr::ldl}}, kCall,
             {{Instr::ajw, 1}, {Instr::ldc}, {Instr::ldl}, {Instr::dup}, {Instr::bsub}, {Instr::ldc}, {Instr::lshl_base}},
             {{Instr::stl}, {Instr::stl}, {Instr::ldl}, {Instr::dup}, {Instr::bsub}, {Instr::eqc}, {Instr::cj_taken}},
             {{Instr::ldc, 1}, {Instr::ldl}, {Instr::diff}, {Instr::cj_not_taken}},
             {{Instr::ldl}, {Instr::adc, 1}, {Instr::stl}, {Instr::ldlp}, {Instr::fpi32tor32}, {Instr::ldlp}, {Instr::fpstnlsn}, {Instr::j}},
             {{Instr::ldlp}, {Instr::fpldnlsn}, {Instr::ajw}, {Instr::ret}}}) +
            8);
  // NEXTAFTER (1, 2): neither a NaN (ldl exp; eqc 255 (pfix); cj taken, twice), Y not zero
  // (ldl; dup; bsub; eqc 0; cj taken), Y positive (mint; ldl; and; eqc 0; cj not taken), Z > Y
  // (ldl; ldl; gt; cj not taken): X := Y + 1 (ldl; adc 1; stl), j to the ends of two IFs.
  const std::initializer_list<Step> unpack = {{Instr::ldc}, {Instr::ldl}, {Instr::dup}, {Instr::bsub}, {Instr::ldc},
                                              {Instr::lshl_base}, {Instr::stl}, {Instr::stl}};
  CHECK(kernels::call_cost("NEXTAFTER", 1.0, 2.0)->cycles ==
        sum({args, kCall, {{Instr::ajw, 1}}, unpack, unpack,
             {{Instr::ldl}, {Instr::eqc, 1}, {Instr::cj_taken}, {Instr::ldl}, {Instr::eqc, 1}, {Instr::cj_taken}},
             {{Instr::ldl}, {Instr::dup}, {Instr::bsub}, {Instr::eqc}, {Instr::cj_taken}},
             {{Instr::mint}, {Instr::ldl}, {Instr::and_}, {Instr::eqc}, {Instr::cj_not_taken}},
             {{Instr::ldl}, {Instr::ldl}, {Instr::gt}, {Instr::cj_not_taken}},
             {{Instr::ldl}, {Instr::adc}, {Instr::stl}, {Instr::j}, {Instr::j}},
             {{Instr::ldlp}, {Instr::fpldnlsn}, {Instr::ajw}, {Instr::ret}}}) +
            2 * 8);
  // SCALEB (1.5, 10): one WHILE pass through its TRUE branch (m + 127 shifted into Z.int).
  CHECK(kernels::call_cost("SCALEB", 1.5, 10)->cycles ==
        sum({args, kCall, {{Instr::ajw, 1}},
             {{Instr::ldc, 1}, {Instr::ldpi}, {Instr::stl}},                               // constptr
             {{Instr::ldl}, {Instr::stl}, {Instr::ldl}, {Instr::stl}},                     // X := Y; m := n
             {{Instr::ldl}, {Instr::cj_not_taken}},                                        // WHILE m <> 0
             {{Instr::ldl}, {Instr::ldc, 1}, {Instr::gt}, {Instr::cj_taken}},              // m > 126
             {{Instr::ldc, 1}, {Instr::ldl}, {Instr::gt}, {Instr::cj_taken}},              // m < -126
             {{Instr::ldl}, {Instr::adc, 1}, {Instr::ldc}, {Instr::ldc}, {Instr::lshr_base}, {Instr::stl}, {Instr::stl}},
             {{Instr::ldlp}, {Instr::fpldnlsn}, {Instr::ldlp}, {Instr::fpldnlmulsn}},      // X * Z
             {{Instr::ldlp}, {Instr::fpchkerr}, {Instr::fpstnlsn}},                        // X :=
             {{Instr::ldc}, {Instr::stl}, {Instr::j}, {Instr::j}},                         // m := 0
             {{Instr::ldl}, {Instr::cj_taken}},                                            // m = 0
             {{Instr::ldlp}, {Instr::fpldnlsn}, {Instr::ajw}, {Instr::ret}}}) +
            9);
}
