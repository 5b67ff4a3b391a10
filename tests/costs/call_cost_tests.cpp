// One library call's cycles at one argument (occam_kernels/maths/call_cost.hpp, what `t800emu
// costs --call` prints), against sums made by hand along the branch each routine's occam takes
// for that argument. Every number below is a cycle count typed in from emulator/t800/cost_table.hpp
// (pfix of a two-byte operation included) plus the operand prefixes counted by hand; none is the
// program's output. Slots are all below 16; a constant's address is `ldc #40; ldpi` (2 + 3);
// `call` to the library is 7 + 2 pfix.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

#include "emulator/occam/process.hpp"
#include "occam_kernels/maths/call_cost.hpp"
#include "occam_kernels/maths/ieee64_quotrem.hpp"
#include "test_support.hpp"

using namespace t800emu;

namespace {

struct Row {
  double arg;
  std::uint64_t cycles;
  const char* why;
};

void check_rows(std::string_view name, const std::vector<Row>& rows) {
  for (const Row& r : rows) {
    const auto c = kernels::call_cost(name, r.arg);
    REQUIRE(c.has_value());
    INFO(name << " (" << r.arg << "): " << r.why);
    CHECK(c->cycles == r.cycles);
  }
}

// ---- REAL32 SIN (sinfl.occ) ---------------------------------------------------------------------
// The path of SIN (0.5) summed instruction by instruction in maths_library_tests.cpp ("SIN (0.5)
// costs the hand-summed instruction sequence"): 370, of which the sign test with N even is
// ldl N 2 + ldc 1 1 + and 2 + eqc 2 + cj taken 4 = 11. Nothing else in SIN depends on X while
// |X| <= SMax and the clamp does not trip. N = INT32 ROUND (X / pi).
constexpr std::uint64_t kSinWithoutSign = 370 - 11;  // 359
constexpr std::uint64_t kSignEven32 = 11;
// N odd: the 7 of the test + cj not taken 2 + RWork := - RWork (fpldzerosn 3; ldlp 1; fpldnlsn 3;
// fpsub 7; ldlp 1; fpstnlsn 3; fpchkerr 2 = 20) + j 3 = 32.
constexpr std::uint64_t kSignOdd32 = 7 + 2 + 20 + 3;

// ---- REAL32 COS (cosfl.occ) ---------------------------------------------------------------------
// docs/cost-model.md "Why COS costs more than SIN": 454 for N odd, of which the sign is 35: Odd :=
// (ldl 2, ldc 1 1, and 2, eqc 2, stl 1 = 8), IF Odd (ldl 2, cj not taken 2), RWork := - RWork 20,
// j 3. N even: 8 + 2 + cj taken 4 = 14. N = INT32 ROUND ((|X| + pi/2) / pi).
constexpr std::uint64_t kCosWithoutSign = 454 - 35;  // 419
constexpr std::uint64_t kCosSignOdd = 8 + 2 + 2 + 20 + 3;
constexpr std::uint64_t kCosSignEven = 8 + 2 + 4;

// ---- REAL64 DCOS (dcosfl.occ) -------------------------------------------------------------------
// caller ldlp x 1; call 9; ajw -10 (nfix) 2                                          = 12
// IF DNOTFINITE (X): ldl x 2; fpldnldb 4; fpnotfinite 3; cj taken 4                  = 13
// XWork := DABS (X): ldl x 2; fpldnldb 4; ldc #B 1; fpentry 2; fpuabs 2; ldlp 1; fpstnldb 4; fpchkerr 2 = 18
// IF XWork > XMax: ldlp 1; fpldnldb 4; ldc #40 2; ldpi 3; fpldnldb 4; fpgt 5; cj taken 4 = 23
// N := INT32 ROUND ((X + DPiBy2) * DInvPi): ldl 2; fpldnldb 4; ldc #40 2; ldpi 3; fpldnladddb 10;
//   ldc #40 2; ldpi 3; fpldnlmuldb 22; fprtoi32 8; ldlp 1; fpstnli32 5                 = 62
// XN := (REAL64 ROUND N) - DHalf: ldlp 1; fpi32tor64 9; ldc 2; ldpi 3; fpldnldb 4; fpsub 7;
//   ldlp 1; fpstnldb 4; fpchkerr 2                                                   = 33
// XWork := (X - (XN * C1)) - (XN * C2): ldl 2; fpldnldb 4; ldlp 1; fpldnldb 4; ldc 2; ldpi 3;
//   fpldnlmuldb 22; fpsub 7; ldlp 1; fpldnldb 4; ldc 2; ldpi 3; fpldnlmuldb 22; fpsub 7;
//   ldlp 1; fpstnldb 4; fpchkerr 2                                                   = 91
// the polynomial and its clamp test (below)                                          = 402
// RESULT RWork: ldlp 1; fpldnldb 4; ajw 1; ret 6                                     = 12
constexpr std::uint64_t kClampTest64 = 1 + 4 + 1 + 2 + 2 + 2 + 3 + 4 + 5 + 4;  // DABS (XWork) > Nearly.DPiBy2, cj taken: 28
// G := XWork * XWork: ldlp 1; fpldnldb 4; ldlp 1; fpldnlmuldb 22; ldlp 1; fpstnldb 4; fpchkerr 2 = 35
// RWork := Horner: load G 5; * R0 (ldc 2, ldpi 3, fpldnlmuldb 22) 27; seven times (+ Rk: 2 + 3 +
// fpldnladddb 10 = 15; * G: ldlp 1 + fpldnlmuldb 22 = 23); * XWork 23; + XWork (ldlp 1,
// fpldnladddb 10) 11; ldlp 1; fpstnldb 4; fpchkerr 2                                 = 339
constexpr std::uint64_t kPolynomial64 = kClampTest64 + 35 + (5 + 27 + 7 * (15 + 23) + 23 + 11 + 7);  // 402
static_assert(kPolynomial64 == 402);
constexpr std::uint64_t kDcosWithoutSign = 12 + 13 + 18 + 23 + 62 + 33 + 91 + kPolynomial64 + 12;  // 666
// IF ((N /\ one) = one): ldl 2; ldc 1 1; and 2; eqc 1 2 = 7; even: cj taken 4 = 11; odd: cj not
// taken 2 + RWork := - RWork (fpldzerodb 3; ldlp 1; fpldnldb 4; fpsub 7; ldlp 1; fpstnldb 4;
// fpchkerr 2 = 22) + j 3 = 34.
constexpr std::uint64_t kSignEven64 = 7 + 4;
constexpr std::uint64_t kSignOdd64 = 7 + 2 + 22 + 3;

// ---- REAL64 DSIN (dsinfl.occ), DARGUMENT.REDUCE and IEEE64QUOTREM (dargred.occ) -----------------
// DSIN outside DARGUMENT.REDUCE: caller ldlp x 1; call 9; ajw -9 2 = 12; DNOTFINITE test 13;
// IF ok: ldl 2, cj not taken 2 = 4; polynomial 402; j 3; RESULT RWork 12.
constexpr std::uint64_t kDsinOwn = 12 + 13 + 4 + kPolynomial64 + 3 + 12;  // 446
// DARGUMENT.REDUCE on its accurate path, without the two IEEE64QUOTREM bodies:
//   the call: ldlp 1; ldc #40 2; ldpi 3; stl 1; ldc #40 2; ldpi 3; ldl 2; call 9; ajw -8 2   = 25
//   exp1, exp2 := SHIFTLEFT (0, Y.int[hi] << 1, 11), twice: ldc 0 1; ldl 2; ldnl 2; dup 2;
//     bsub 1; ldc 11 1; lshl 4 + 11; stl 1; stl 1 = 26                                       = 52
//   IEEE64QUOTREM (Y, Z): ldlp 1; ldl 2; ldl 2 = 5; then stl b, stl N 2                      = 7
//   IF (exp1 - exp2) <= 30: ldl 2; ldl 2; sub 1; ldc 30 2; gt 2; eqc 2; cj not taken 2     = 13
//   X := X - ((REAL64 ROUND N) * Z.err): ldlp 1; fpldnldb 4; ldlp 1; fpi32tor64 9; ldl 2;
//     fpldnlmuldb 22; fpsub 7; ldlp 1; fpstnldb 4; fpchkerr 2                                = 53
//   IEEE64QUOTREM (X, Z): ldlp 1; ldl 2; ldlp 1 = 4; stl 2                                   = 6
//   b := NOT (b OR bprimed); N := N + Nprimed: ldl 2; ldl 2; or 2; eqc 2; stl 1; ldl 2; ldl 2;
//     add 1; stl 1; j 3                                                                      = 18
//   RESULT b, N, X: ldl 2; ldl 2; ajw 1; ret 6 = 11; into ok, N, XWork: stl 1; stl 1; ldlp 1;
//     fpldnldb 4; ldlp 1; fpstnldb 4 = 12                                                    = 23
constexpr std::uint64_t kReduceOwn = 25 + 52 + 7 + 13 + 53 + 6 + 18 + 23;  // 197
constexpr std::uint64_t kDsinCommon = kDsinOwn + kReduceOwn;                // 643
static_assert(kDsinCommon == 643);

// IEEE64QUOTREM (X, Y), the parts every call with X, Y normal runs:
//   call 9; ajw -14 2                                                                        = 11
//   Xfrac, Yfrac := SHIFTLEFT (X, DRealShift): twice ldl 2; ldnl 2; ldl 2; ldnl 2; ldc 11 1;
//     lshl 4 + 11; stl 1; stl 1 = 26                                                         = 52
//   Xexp, Yexp := (X[hi] >> 20) /\ #7FF: twice ldl 2; ldnl 2; ldc 20 (pfix) 2; shr 3 + 20;
//     ldc #7FF (2 pfix) 3; and 2; stl 1 = 35                                                 = 70
//   Quotient, Ans[lo], Carry, Error := 0: four ldc 1; stl 1                                  = 8
//   (Xexp <> DRealExp) AND (Yexp <> DRealExp): twice ldc #7FF 3; ldl 2; diff 1; cj not taken 2 = 16
//   (Xexp <> 0) AND (Yexp <> 0): ldl 2; cj 2; ldl 2; cj 2 = 8; Carry := 1 (ldc 1, stl 1) 2;
//     two Xfrac[hi] := Xfrac[hi] \/ Sign (ldl 2, mint 2, or 2, stl 1) 14; j 3                = 27
//   the outer IF branch's j                                                                  = 3
//   IF Carry = 0: ldl 2; eqc 0 2; cj taken 4                                                 = 8
//   Ans[hi] := X[hi] /\ Sign: ldl 2; ldnl 2; mint 2; and 2; stl 1 = 9; Places := Xexp - Yexp:
//     ldl 2; ldl 2; sub 1; stl 1 = 6                                                         = 15
constexpr std::uint64_t kQuotremHead = 11 + 52 + 70 + 8 + 16 + 27 + 3 + 8 + 15;  // 210
//   after the branch on Places: Guard := 0 (ldc 1, stl 1) 2; NORMALISE: ldl 2; ldl 2; norm 6 + n;
//     three stl 3 = 13 + n; Xexp := Xexp - Places: ldl 2; ldl 2; sub 1; stl 1 = 6;
//     IF Xexp <= 0: ldl 2; ldc 0 1; gt 2; eqc 0 2; cj taken 4 = 11; TRUE SKIP: j 3          = 35 + n
constexpr std::uint64_t quotrem_normalise(std::uint64_t places) { return 35 + places; }
//   pack: Places := Xfrac[lo] (ldl 2, stl 1) 3; SHIFTRIGHT (Xfrac[hi] /\ (~Sign), Xfrac[lo], 11):
//     ldl 2; mint 2; not 2; and 2; ldl 2; ldc 11 1; lshr 4 + 11; stl 1; stl 1 = 28;
//     Carry, Xexp := SHIFTRIGHT (Xexp, 0, 12): ldl 2; ldc 0 1; ldc 12 1; lshr 4 + 12; stl 1; stl 1 = 22;
//     Xfrac[hi] := Xfrac[hi] \/ Xexp: ldl 2; ldl 2; or 2; stl 1 = 7;
//     Result[hi], Result[lo]: ldl 2; ldl 2; or 2; ldl 2; stnl 2; ldl 2; ldl 2; stnl 2 = 16    = 76
//   IF ((X[hi] >< Y[hi]) /\ Sign) <> 0: ldl 2; ldnl 2; ldl 2; ldnl 2; xor 2; mint 2; and 2 = 14;
//     same signs: cj taken 4; TRUE SKIP: j 3 = 21. Signs differ: cj not taken 2; Quotient :=
//     MINUS Quotient: ldc 0 1; ldl 2; diff 1; stl 1; j 3 = 24
//   the Carry IF branch's j 3; RESULT Error, Quotient: ldl 2; ldl 2; ajw 14 1; ret 6 = 11    = 14
constexpr std::uint64_t kQuotremPack = 76;
constexpr std::uint64_t kSameSign = 21, kSignsDiffer = 24;
constexpr std::uint64_t kQuotremEnd = 3 + 11;

// The branch on Places = Xexp - Yexp:
// Places <= -2, "less than half" (|X| < 1 for Y = pi): IF Places >= 0: ldc 0 1; ldl 2; gt 2;
//   eqc 0 2; cj taken 4 = 11; Places = (-1): ldl 2; eqc -1 (nfix) 3; cj taken 4 = 9; TRUE:
//   Quotient := 0: ldc 1; stl 1; j 3 = 5                                                     = 25
constexpr std::uint64_t kLessThanHalf = 11 + 9 + 5;
// Places = -1, "half to nearly one" (|X| in [1, 2)): 11; ldl 2; eqc -1 3; cj not taken 2 = 7;
//   Carry, Guard := LONGDIFF (Yfrac[lo], Xfrac[lo], 0): ldc 0 1; ldl 2; ldl 2; ldiff 3; stl 1;
//   stl 1 = 10; the [hi] LONGDIFF: ldl 2; ldl 2; ldl 2; ldiff 3; stl 1; stl 1 = 11;
//   IF Carry = 0: ldl 2; eqc 0 2 = 4, then
//     no borrow (|X| <= pi/2, of [1, 2)): cj not taken 2; Quotient := 0: ldc 1; stl 1; j 3 = 5    -> 11 + 7 + 21 + 4 + 2 + 5 + j 3 = 53
//     borrow: cj taken 4; Ans[hi] := Ans[hi] >< Sign; SHIFTRIGHT (Xfrac, 1); LONGDIFF twice;
//       Xexp := Yexp; Quotient := 1: ldl 2; mint 2; xor 2; stl 1; ldl 2; ldl 2; ldc 1 1;
//       lshr 4 + 1; stl 1; stl 1 = 19; 10 + 11 = 21; ldl 2; stl 1 = 3; ldc 1 1; stl 1; j 3 = 5 -> 11 + 7 + 21 + 4 + 4 + 48 + 3 = 98
constexpr std::uint64_t kHalfToOneAnswerX = 11 + 7 + 21 + 4 + 2 + 5 + 3;     // 53
constexpr std::uint64_t kHalfToOneAnswerYX = 11 + 7 + 21 + 4 + 4 + 48 + 3;   // 98
// Places >= 0, the general case, with one RealIDiv and no WHILE iteration (Places < 32):
//   IF Places >= 0: ldc 0 1; ldl 2; gt 2; eqc 0 2; cj not taken 2 = 9
//   Carry := Places /\ 31: ldl 2; ldc 31 (pfix) 2; and 2; stl 1 = 7
//   Guard, Xexp := SHIFTLEFT (0, Xfrac[hi], Carry): ldc 0 1; ldl 2; ldl 2; lshl 4 + Carry; stl 1; stl 1 = 11 + Carry
//   Xfrac := SHIFTLEFT (Xfrac, Carry): ldl 2; ldl 2; ldl 2; lshl 4 + Carry; stl 1; stl 1 = 12 + Carry
//   RealIDiv (below)
//   Places := Places - Carry: ldl 2; ldl 2; sub 1; stl 1 = 6; WHILE Places > 0: ldl 2; ldc 0 1;
//     gt 2; cj taken 4 = 9
//   IF (Xfrac[hi] \/ Xfrac[lo]) = 0: ldl 2; ldl 2; or 2; eqc 0 2; cj taken 4 = 12 (not exact)
//   Ans := SHIFTRIGHT (Yfrac, 1): ldl 2; ldl 2; ldc 1 1; lshr 5; stl 1; stl 1 = 12; two LONGDIFFs 10 + 11 = 21
//   the rounding IF: ldl Carry 2; eqc 0 2, then
//     Carry <> 0 (remainder over half): cj taken 4 = 8; round up: ldl 2; ldnl 2; mint 2; xor 2;
//       mint 2; and 2; stl 1 = 13; LONGDIFFs 10 + 11; Quotient := Guard + 1: ldl 2; adc 1; stl 1; j 3 = 7 -> 41
//     under half: cj not taken 2 = 6; (Ans[hi] \/ Ans[lo]) = 0: ldl 2; ldl 2; or 2; eqc 0 2; cj taken 4 = 12;
//       TRUE: ldl 2; ldnl 2; mint 2; and 2; stl 1; ldl 2; stl 1; j 3 = 15               -> 33
//   Xexp := Yexp: ldl 2; stl 1; j 3 = 6; the branch's j 3
constexpr std::uint64_t general_case(std::uint64_t carry, std::uint64_t real_idiv, bool round_up) {
  return 9 + 7 + (11 + carry) + (12 + carry) + real_idiv + 6 + 9 + 12 + 12 + 21 + (round_up ? 8 + 41 : 33) + 6 + 3;
}
// RealIDiv (ridiv.occ): the caller's ldlp Yfrac 1; stl 1; ldl 2; ldl 2; ldl 2 = 8; call 9;
//   ajw -8 (nfix) 2; IF Yfrac[hi] = Hi: ldl 2; ldnl 2; ldl 2; diff 1; eqc 2; cj taken 4 = 13;
//   TRUE: LONGDIV: ldl 2; ldl 2; ldl 2; ldnl 2; ldiv 36; stl 1; stl 1; j 3 = 49; IF Quot <> 0: ldl 2, then
//     Quot = 0: cj taken 4; Rem.Hi := Lo; Rem.Lo := Guard: ldl 2; stl 1; ldl 2; stl 1; j 3 = 9
//     Quot <> 0: cj not taken 2; LONGPROD twice: ldc 0 1; ldl 2; ldnl 2; ldl 2; lmul 34; stl 1;
//       stl 1 = 43; ldl 2; ldl 2; ldnl 2; ldl 2; lmul 34; stl 1; stl 1 = 44; LONGDIFF three
//       times 10 + 11 + 11 = 32; WHILE (Borrow /\ MOSTNEG INT) <> 0: ldl 2; mint 2; and 2;
//       cj taken 4 = 10 (the estimate was exact: no add-back); j 3
//   RESULT: ldl 2; ldl 2; ldl 2; ajw 8 1; ret 6 = 13; the caller's stl 1 three times 3
constexpr std::uint64_t kRealIDivQuotZero = 8 + 9 + 2 + 13 + 49 + 2 + 4 + 9 + 13 + 3;              // 112
constexpr std::uint64_t kRealIDivExact = 8 + 9 + 2 + 13 + 49 + 2 + 2 + 43 + 44 + 32 + 10 + 3 + 13 + 3;  // 233

constexpr std::uint64_t quotrem(std::uint64_t branch, std::uint64_t normalise_places, std::uint64_t sign) {
  return kQuotremHead + branch + quotrem_normalise(normalise_places) + kQuotremPack + sign + kQuotremEnd;
}
// |X| < 1, X normal: 210 + 25 + 35 + 76 + 21 + 14 = 381 (X > 0), 384 (X < 0)
constexpr std::uint64_t kQuotremSmallPositive = quotrem(kLessThanHalf, 0, kSameSign);
constexpr std::uint64_t kQuotremSmallNegative = quotrem(kLessThanHalf, 0, kSignsDiffer);
static_assert(kQuotremSmallPositive == 381 && kQuotremSmallNegative == 384);
// X = 0: the head to the zero tests: call 11, unpack 52, exponents 70, zeros 8, finite tests 16;
//   (Xexp <> 0): ldl 2; cj taken 4 = 6; Y zero?: ldl 2; ldl 2; or 2; ldl 2; or 2; eqc 0 2; cj taken 4 = 16;
//   X zero?: 12 + cj not taken 2 = 14; Ans := X: ldl 2; ldnl 2; stl 1, twice = 10; Quotient := 0:
//   ldc 1; stl 1; j 3 = 5; the outer j 3; IF Carry = 0: ldl 2; eqc 0 2; cj not taken 2 = 6;
//   Result := Ans: ldl 2; ldl 2; stnl 2, twice = 12; j 3; RESULT 11
constexpr std::uint64_t kQuotremZero = 11 + 52 + 70 + 8 + 16 + 6 + 16 + 14 + 10 + 5 + 3 + 6 + 12 + 3 + 11;  // 243

}  // namespace

TEST_CASE("SIN's cycles at each argument are the hand sums of its branch", "[maths][costs][call]") {
  check_rows("SIN", {
      {0.1, kSinWithoutSign + kSignEven32, "N = 0: 359 + 11 = 370"},
      {0.785, kSinWithoutSign + kSignEven32, "about pi/4, N = 0: 370"},
      {-0.85, kSinWithoutSign + kSignEven32, "negative, N = 0: 370"},
      {2.0, kSinWithoutSign + kSignOdd32, "N = ROUND (0.64) = 1, the sign flips: 359 + 32 = 391"},
      {7.0, kSinWithoutSign + kSignEven32, "above 2 pi, N = ROUND (2.23) = 2: 370"},
      {10.0, kSinWithoutSign + kSignOdd32, "N = ROUND (3.18) = 3: 391"},
      {-7.5, kSinWithoutSign + kSignEven32, "N = ROUND (-2.39) = -2: 370"},
  });
}

TEST_CASE("COS's cycles at each argument are the hand sums of its branch", "[maths][costs][call]") {
  check_rows("COS", {
      {0.1, kCosWithoutSign + kCosSignOdd, "N = ROUND ((0.1 + pi/2) / pi) = 1: 419 + 35 = 454"},
      {0.785, kCosWithoutSign + kCosSignOdd, "about pi/4, N = 1: 454"},
      {-0.85, kCosWithoutSign + kCosSignOdd, "negative: |X| is reduced, N = 1: 454"},
      {5.0, kCosWithoutSign + kCosSignEven, "N = ROUND (2.09) = 2: 419 + 14 = 433"},
      {7.0, kCosWithoutSign + kCosSignOdd, "above 2 pi, N = ROUND (2.73) = 3: 454"},
      {-7.5, kCosWithoutSign + kCosSignOdd, "N = ROUND (2.89) = 3: 454"},
  });
}

TEST_CASE("DCOS's cycles at each argument are the hand sums of its branch", "[maths][costs][call]") {
  check_rows("DCOS", {
      {0.1, kDcosWithoutSign + kSignOdd64, "N = ROUND ((0.1 + pi/2) / pi) = 1: 666 + 34 = 700"},
      {0.85, kDcosWithoutSign + kSignOdd64, "about pi/4, N = 1: 700"},
      {-0.85, kDcosWithoutSign + kSignEven64, "N = ROUND ((-0.85 + pi/2) / pi) = 0 (X, not |X|): 666 + 11 = 677"},
      {5.0, kDcosWithoutSign + kSignEven64, "N = ROUND (2.09) = 2: 677"},
      {7.0, kDcosWithoutSign + kSignOdd64, "above 2 pi, N = 3: 700"},
      {-7.5, kDcosWithoutSign + kSignEven64, "N = ROUND (-1.89) = -2: 677"},
  });
}

TEST_CASE("DSIN's cycles follow DARGUMENT.REDUCE's branches, summed by hand", "[maths][costs][call][real64]") {
  // Each DSIN = 643 + the first IEEE64QUOTREM (X, pi) + the second (on the corrected remainder)
  // + the sign of N.
  check_rows("DSIN", {
      // |X| < 1 (an exponent 2 below pi's): both remainders take "less than half" (Quotient := 0, no division):
      // 643 + 381 + 381 + 11 = 1416
      {0.1, kDsinCommon + 2 * kQuotremSmallPositive + kSignEven64, "small: 1416"},
      {0.785, kDsinCommon + 2 * kQuotremSmallPositive + kSignEven64, "about pi/4: 1416"},
      {0.85, kDsinCommon + 2 * kQuotremSmallPositive + kSignEven64, "a joint angle: 1416"},
      // negative: each IEEE64QUOTREM negates its (zero) quotient: 643 + 384 + 384 + 11 = 1422
      {-0.85, kDsinCommon + 2 * kQuotremSmallNegative + kSignEven64, "negative: 1422"},
      // X = 0: both calls take "X is zero" and return at once: 643 + 243 + 243 + 11 = 1140
      {0.0, kDsinCommon + 2 * kQuotremZero + kSignEven64, "zero: 1140"},
      // 1.2 in [1, pi/2]: Places = -1, Yfrac >= Xfrac, X is the answer with quotient 0:
      // 210 + 53 + 35 + 76 + 21 + 14 = 409, twice (the correction is 0 * Z.err): 643 + 409 + 409 + 11 = 1472
      {1.2, kDsinCommon + 2 * quotrem(kHalfToOneAnswerX, 0, kSameSign) + kSignEven64, "in [1, pi/2]: 1472"},
      // 1.8 in [pi/2, 2): Places = -1 and Yfrac < Xfrac, so Y - X: quotient 1, remainder
      // 1.8 - pi = -1.34 (0.67 of pi's binade: NORMALISE shifts 1): 210 + 98 + 36 + 76 + 21 + 14 = 455;
      // then -1.34: Places = -1, no borrow, X is the answer, signs differ: 210 + 53 + 35 + 76 + 24 + 14 = 412;
      // N = 1 odd: 643 + 455 + 412 + 34 = 1544
      {1.8, kDsinCommon + quotrem(kHalfToOneAnswerYX, 1, kSameSign) + quotrem(kHalfToOneAnswerX, 0, kSignsDiffer) + kSignOdd64,
       "in [pi/2, 2): 1544"},
      // 2.0: Places = 0, Carry = 0: RealIDiv's estimate (0:Xfrac[hi]) / Yfrac[hi] is 0 (2 < pi); the
      // remainder 2 is over pi/2, so it rounds up: quotient 1, remainder 2 - pi = -1.14 (0.57 of
      // the binade: 1 place). general_case (0, 112, up) = 9 + 7 + 11 + 12 + 112 + 6 + 9 + 12 + 12 + 21 + 49 + 9 = 269;
      // 210 + 269 + 36 + 76 + 21 + 14 = 626; then -1.14 as above: 412; N = 1 odd: 643 + 626 + 412 + 34 = 1715
      {2.0, kDsinCommon + quotrem(general_case(0, kRealIDivQuotZero, true), 1, kSameSign) +
                quotrem(kHalfToOneAnswerX, 0, kSignsDiffer) + kSignOdd64,
       "in [2, pi): 1715"},
      // 7.0 > 2 pi: Places = 1, Carry = 1: one RealIDiv digit 2 (7 / pi = 2.23), exact estimate;
      // remainder 0.717 under half; 0.717 is 0.358 of pi's binade: NORMALISE shifts 2.
      // general_case (1, 233, no) = 9 + 7 + 12 + 13 + 233 + 6 + 9 + 12 + 12 + 21 + 33 + 9 = 376;
      // 210 + 376 + 37 + 76 + 21 + 14 = 734; then 0.717 < 1: 381; N = 2 even:
      // 643 + 734 + 381 + 11 = 1769
      {7.0, kDsinCommon + quotrem(general_case(1, kRealIDivExact, false), 2, kSameSign) + kQuotremSmallPositive +
                kSignEven64,
       "above 2 pi: 1769"},
  });
}

TEST_CASE("DSIN's cost varies with the argument as its reduction does", "[maths][costs][call][real64]") {
  const auto cycles = [](double x) { return kernels::call_cost("DSIN", x)->cycles; };
  CHECK(cycles(0.85) < cycles(1.2));   // below 1 no comparison of the fractions
  CHECK(cycles(1.2) < cycles(1.8));    // up to pi/2 X is the answer, above it Y - X
  CHECK(cycles(1.8) < cycles(2.0));    // a RealIDiv from 2 up
  CHECK(cycles(2.0) < cycles(7.0));    // a non-zero digit, its LONGPRODs
  CHECK(cycles(7.0) < cycles(1e9));    // a longer shift, a bigger quotient digit
  // DCOS  // reduces in floating point, whatever the argument: only N's parity moves it (677 or 700)
  CHECK(kernels::call_cost("DCOS", 0.85)->cycles == kernels::call_cost("DCOS", 7.0)->cycles);
  const auto big = kernels::call_cost("DCOS", 1e6)->cycles;
  CHECK((big == kDcosWithoutSign + kSignEven64 || big == kDcosWithoutSign + kSignOdd64));
}

TEST_CASE("the costed routines are the maths library's and the IEEE recommended functions, and nothing else", "[maths][costs][call]") {
  std::vector<std::string_view> names;
  for (const auto& r : kernels::maths_routines()) names.push_back(r.name);
  CHECK(names == std::vector<std::string_view>{"SIN", "COS", "ATAN", "ASIN", "ACOS", "EXP", "ALOG", "ALOG10", "SINH",
                                               "COSH", "TANH", "TAN", "ATAN2", "POWER", "COPYSIGN", "LOGB", "NEXTAFTER", "SCALEB",
                                               "DSIN", "DCOS", "DASIN", "DACOS", "DTAN", "DATAN", "DATAN2", "DCOPYSIGN", "DLOGB",
                                               "DNEXTAFTER", "DEXP", "DALOG", "DALOG10", "DSINH", "DCOSH", "DTANH", "DSCALEB",
                                               "DPOWER"});
  CHECK(kernels::call_cost("EXP", 1.0)->routine->precision() == "REAL32");
  CHECK(kernels::call_cost("TAN", 0.5)->routine->precision() == "REAL32");
  CHECK(kernels::call_cost("DSIN", 0.5)->routine->precision() == "REAL64");
  CHECK(kernels::call_cost("SIN", 0.5)->routine->precision() == "REAL32");
  CHECK(kernels::call_cost("DTAN", 0.5)->routine->precision() == "REAL64");
  CHECK_FALSE(kernels::call_cost("sin", 0.5).has_value());
  for (const auto& r : kernels::maths_routines()) {
    INFO(r.name);
    const bool two = r.name.ends_with("COPYSIGN") || r.name.ends_with("NEXTAFTER") || r.name.ends_with("SCALEB") ||
                     r.name.ends_with("ATAN2") || r.name.ends_with("POWER");
    CHECK(r.arity() == (two ? 2 : 1));
    CHECK(r.integer_second() == r.name.ends_with("SCALEB"));
    CHECK(r.real64() == (r.name.front() == 'D'));
  }
}

// IEEE64QUOTREM computes its result word by word; it must be the IEEE remainder, and its
// quotient the nearest integer (ties to even), as std::remainder and std::remquo define them.
TEST_CASE("IEEE64QUOTREM's remainder and quotient are the IEEE ones", "[maths][real64]") {
  costs_test::Machine m;
  t800::Workspace ws(m.p, t800::MemoryConfig{}, {});
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> exponent(-40.0, 31.0);
  const double pi = std::numbers::pi;
  std::vector<double> xs = {0.0, -0.0, pi, -pi, pi / 2, 3 * pi / 2, 2 * pi, 1e-310, -5e-320, 1.0, 2.0, 4294967295.0,
                             // above 2^32: the WHILE loop takes a quotient digit a word
                             1e10, -3e12, 1e20, 7e100, 1e300};
  for (int i = 0; i < 3000; ++i) xs.push_back((rng() & 1 ? -1 : 1) * std::exp2(exponent(rng)));
  for (double x : xs) {
    INFO("x = " << x);
    const auto q = kernels::inmos_library::ieee64_quotrem(ws, x, pi);
    int quo = 0;
    const double r = std::remquo(x, pi, &quo);
    CHECK(std::bit_cast<std::uint64_t>(q.result) == std::bit_cast<std::uint64_t>(r));
    CHECK(!q.error);
    // below 2^31 pi the quotient is whole; above, it is its low word (two's complement), and
    // remquo gives at least its 3 low bits
    if (std::abs(x) < 1e9) CHECK(q.quotient == static_cast<std::int32_t>(std::nearbyint((x - r) / pi)));
    CHECK((static_cast<std::uint32_t>(q.quotient) & 7u) == (static_cast<std::uint32_t>(quo) & 7u));
  }
}
