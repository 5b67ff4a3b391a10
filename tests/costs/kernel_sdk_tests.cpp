// The kernel SDK's integers, conditions and control flow (emulator/t800/costed_int.hpp,
// condition.hpp, costed_int64.hpp, costed_array.hpp, control_flow.hpp), table-driven: every case
// is an occam fragment, the instruction sequence `occ21 -t800` emits for it (read from the
// compiler's assembly output, written above each expected sum), and the sum of that sequence's
// cycles taken from named cost-table entries by hand. The sum is checked against what the SDK
// charges into a process.
//
// Conventions: variables take workspace slots from 0 in declaration order (INT64: two); an
// operand above 15, or below -16, needs prefixes (t800-timing.md §1, one cycle each: `kPrefix`);
// jump offsets are taken as short (no prefix) unless a loop is given CodeBytes.
#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/sim/task.hpp"
#include "emulator/t800/kernel_sdk.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::Abbreviation;
using t800::Array;
using t800::Bool;
using t800::Byte;
using t800::CodeBytes;
using t800::CompileOptions;
using t800::Cond;
using t800::Instr;
using t800::Int;
using t800::Int64;
using t800::MemoryConfig;
using t800::RunTimeError;
using t800::SeqFor;
using t800::While;
using t800::Word;
using t800::Workspace;

namespace {

// The cycle counts of the table entries used below, by instruction name.
namespace cy {
constexpr std::uint64_t ldl = cyc(Instr::ldl), stl = cyc(Instr::stl), ldc = cyc(Instr::ldc), ldlp = cyc(Instr::ldlp);
constexpr std::uint64_t ldnl = cyc(Instr::ldnl), stnl = cyc(Instr::stnl), ldnlp = cyc(Instr::ldnlp), adc = cyc(Instr::adc);
constexpr std::uint64_t add = cyc(Instr::add), sub = cyc(Instr::sub), mul = cyc(Instr::mul), div = cyc(Instr::div);
constexpr std::uint64_t rem = cyc(Instr::rem), bsub = cyc(Instr::bsub), diff = cyc(Instr::diff), prod = cyc(Instr::prod_base);
constexpr std::uint64_t and_ = cyc(Instr::and_), not_ = cyc(Instr::not_), rev = cyc(Instr::rev), dup = cyc(Instr::dup);
constexpr std::uint64_t shl = cyc(Instr::shl_base), shr = cyc(Instr::shr_base), bcnt = cyc(Instr::bcnt);
constexpr std::uint64_t wsubdb = cyc(Instr::wsubdb), wsub = cyc(Instr::wsub), lb = cyc(Instr::lb), sb = cyc(Instr::sb);
constexpr std::uint64_t csub0 = cyc(Instr::csub0), mint = cyc(Instr::mint), gt = cyc(Instr::gt), eqc = cyc(Instr::eqc);
constexpr std::uint64_t cj_taken = cyc(Instr::cj_taken), cj_not = cyc(Instr::cj_not_taken), j = cyc(Instr::j);
constexpr std::uint64_t lend_loop = cyc(Instr::lend_loop), lend_exit = cyc(Instr::lend_exit);
constexpr std::uint64_t lsum = cyc(Instr::lsum), ladd = cyc(Instr::ladd), ldiff = cyc(Instr::ldiff), lsub = cyc(Instr::lsub);
constexpr std::uint64_t lmul = cyc(Instr::lmul), lshl = cyc(Instr::lshl_base), xdble = cyc(Instr::xdble);
constexpr std::uint64_t csngl = cyc(Instr::csngl), or_ = cyc(Instr::or_);
}  // namespace cy

const CompileOptions kNoChecks{.error_checks = false};

struct Case {
  std::string name;
  std::function<void(Workspace&)> code;
  std::uint64_t expected;
  CompileOptions compile{};
};

std::uint64_t charged(const std::function<void(Workspace&)>& code, CompileOptions compile = {},
                      MemoryConfig memory = {}) {
  Machine m;
  Workspace ws(m.p, memory, compile);
  code(ws);
  return m.p.pending();
}

void run_table(const std::vector<Case>& table) {
  for (const Case& c : table) {
    INFO(c.name);
    CHECK(charged(c.code, c.compile) == c.expected);
  }
}

// Sixteen INTs, so that the next declaration is at slot 16 and needs a pfix.
struct Filler {
  std::vector<std::unique_ptr<Int>> slots;
  explicit Filler(Workspace& ws, int n = 16) {
    for (int i = 0; i < n; ++i) slots.push_back(std::make_unique<Int>(ws));
  }
};

}  // namespace

TEST_CASE("an INT assignment charges the code occ21 emits for its expression's shape", "[costs][sdk][int]") {
  run_table({
      // ---- leaves and prefixes
      {"x := y", [](Workspace& ws) { Int x(ws), y(ws, 4); x = y; },
       // ldl y; stl x
       cy::ldl + cy::stl},
      {"x := 5", [](Workspace& ws) { Int x(ws); x = 5; },
       // ldc 5; stl x
       cy::ldc + cy::stl},
      {"x := 20 (a constant above 15: pfix 1; ldc 4)", [](Workspace& ws) { Int x(ws); x = 20; },
       cy::ldc + 1 * kPrefix + cy::stl},
      {"x := 1000 (three nibbles: two pfix)", [](Workspace& ws) { Int x(ws); x = 1000; },
       cy::ldc + 2 * kPrefix + cy::stl},
      {"x := -1 (nfix 0; ldc #F)", [](Workspace& ws) { Int x(ws); x = -1; },
       cy::ldc + 1 * kPrefix + cy::stl},
      {"x := -100 (nfix 6; ldc #C)", [](Workspace& ws) { Int x(ws); x = -100; },
       cy::ldc + 1 * kPrefix + cy::stl},
      {"x := a + b with every slot above 15 (pfix on each ldl and the stl)",
       [](Workspace& ws) {
         Filler f(ws);
         Int x(ws), a(ws, 1), b(ws, 2);
         x = a + b;
       },
       // pfix; ldl a; pfix; ldl b; add; pfix; stl x
       2 * (cy::ldl + kPrefix) + cy::add + cy::stl + kPrefix},

      // ---- checked operators
      {"x := a + b", [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2); x = a + b; },
       // ldl a; ldl b; add; stl x
       2 * cy::ldl + cy::add + cy::stl},
      {"x := a + 1 (adc)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = a + 1; },
       // ldl a; adc 1; stl x
       cy::ldl + cy::adc + cy::stl},
      {"x := 3 + a (adc, the constant on either side)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = 3 + a; },
       // ldl a; adc 3; stl x
       cy::ldl + cy::adc + cy::stl},
      {"x := a + 100 (pfix 6; adc 4)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = a + 100; },
       cy::ldl + cy::adc + 1 * kPrefix + cy::stl},
      {"x := a - 1 (adc -1: nfix 0; adc #F)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = a - 1; },
       cy::ldl + cy::adc + 1 * kPrefix + cy::stl},
      {"x := 3 - a", [](Workspace& ws) { Int x(ws), a(ws, 1); x = 3 - a; },
       // ldc 3; ldl a; sub; stl x
       cy::ldc + cy::ldl + cy::sub + cy::stl},
      {"x := -a (ldc 0; a; sub)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = -a; },
       cy::ldc + cy::ldl + cy::sub + cy::stl},
      {"x := a * b", [](Workspace& ws) { Int x(ws), a(ws, 3), b(ws, 5); x = a * b; },
       // ldl a; ldl b; mul; stl x
       2 * cy::ldl + cy::mul + cy::stl},
      {"x := a * 2 (dup; add)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a * 2; },
       // ldl a; dup; add; stl x
       cy::ldl + cy::dup + cy::add + cy::stl},
      {"x := a * 4 (no shortcut for the checked *)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a * 4; },
       // ldc 4; ldl a; mul; stl x
       cy::ldc + cy::ldl + cy::mul + cy::stl},
      {"x := a / b", [](Workspace& ws) { Int x(ws), a(ws, 30), b(ws, 5); x = a / b; },
       // ldl a; ldl b; div; stl x
       2 * cy::ldl + cy::div + cy::stl},
      {"x := a \\ b", [](Workspace& ws) { Int x(ws), a(ws, 30), b(ws, 7); x = a % b; },
       // ldl a; ldl b; rem; stl x
       2 * cy::ldl + cy::rem + cy::stl},

      // ---- modulo operators
      {"x := a PLUS b (bsub)", [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2); x = plus(a, b); },
       // ldl a; ldl b; bsub; stl x
       2 * cy::ldl + cy::bsub + cy::stl},
      {"x := a PLUS 1 (the constant first, no adc)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = plus(a, 1); },
       // ldc 1; ldl a; bsub; stl x
       cy::ldc + cy::ldl + cy::bsub + cy::stl},
      {"x := a MINUS 1 (diff)", [](Workspace& ws) { Int x(ws), a(ws, 1); x = minus(a, 1); },
       // ldl a; ldc 1; diff; stl x
       cy::ldl + cy::ldc + cy::diff + cy::stl},
      {"x := a TIMES b, b = 5 (prod: b+4 with b = 2, the highest set bit of A = 5)",
       [](Workspace& ws) { Int x(ws), a(ws, 3), b(ws, 5); x = times(a, b); },
       // ldl a; ldl b; prod; stl x
       2 * cy::ldl + (cy::prod + 2) + cy::stl},
      {"x := a TIMES 6, a = 1000 (the constant last, in A: b = 2, the highest set bit of 6)",
       [](Workspace& ws) { Int x(ws), a(ws, 1000); x = times(a, 6); },
       // ldl a; ldc 6; prod; stl x
       cy::ldl + cy::ldc + (cy::prod + 2) + cy::stl},
      {"x := 6 TIMES a, a = 1000 (the same code)", [](Workspace& ws) { Int x(ws), a(ws, 1000); x = times(6, a); },
       cy::ldl + cy::ldc + (cy::prod + 2) + cy::stl},
      {"x := 3 * a (mul: the constant first)", [](Workspace& ws) { Int x(ws), a(ws, 1000); x = 3 * a; },
       // ldc 3; ldl a; mul; stl x
       cy::ldc + cy::ldl + cy::mul + cy::stl},
      {"x := (a + b) * 2 (dup; add on the stack result)",
       [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2); x = (a + b) * 2; },
       // ldl a; ldl b; add; dup; add; stl x
       2 * cy::ldl + cy::add + cy::dup + cy::add + cy::stl},
      {"x := a << 4 (two bcnt)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a << 4; },
       cy::ldl + 2 * cy::bcnt + cy::stl},
      {"x := a TIMES 4 (bcnt)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = times(a, 4); },
       // ldl a; bcnt; stl x
       cy::ldl + cy::bcnt + cy::stl},
      {"x := a TIMES 8 (ldc 0; wsubdb)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = times(a, 8); },
       cy::ldl + cy::ldc + cy::wsubdb + cy::stl},

      // ---- bitwise and shifts
      {"x := a /\\ 255 (the constant first)", [](Workspace& ws) { Int x(ws), a(ws, 0x1234); x = a & 255; },
       // pfix 15; ldc 15; ldl a; and; stl x
       cy::ldc + 1 * kPrefix + cy::ldl + cy::and_ + cy::stl},
      {"x := ~a", [](Workspace& ws) { Int x(ws), a(ws, 1); x = ~a; },
       // ldl a; not; stl x
       cy::ldl + cy::not_ + cy::stl},
      {"x := a << 1 (dup; bsub)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a << 1; },
       cy::ldl + cy::dup + cy::bsub + cy::stl},
      {"x := a << 2 (bcnt)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a << 2; }, cy::ldl + cy::bcnt + cy::stl},
      {"x := a << 5 (ldc 5; shl: n+2 with n = 5)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a << 5; },
       cy::ldl + cy::ldc + (cy::shl + 5) + cy::stl},
      {"x := a >> 5", [](Workspace& ws) { Int x(ws), a(ws, 300); x = a >> 5; },
       cy::ldl + cy::ldc + (cy::shr + 5) + cy::stl},
      {"x := a << b, b = 3 (the count checked: ldc 33; csub0)",
       [](Workspace& ws) { Int x(ws), a(ws, 3), b(ws, 3); x = a << b; },
       // ldl a; ldl b; pfix 2; ldc 1; csub0; shl; stl x
       2 * cy::ldl + cy::ldc + 1 * kPrefix + cy::csub0 + (cy::shl + 3) + cy::stl},

      // ---- evaluation order
      {"x := (a + b) - (c + d) (left first: three registers)",
       [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2), c(ws, 3), d(ws, 4); x = (a + b) - (c + d); },
       // ldl a; ldl b; add; ldl c; ldl d; add; sub; stl x
       4 * cy::ldl + 2 * cy::add + cy::sub + cy::stl},
      {"x := a - ((b + c) * (d + a)) (the deeper right first, then rev)",
       [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2), c(ws, 3), d(ws, 4); x = a - ((b + c) * (d + a)); },
       // ldl b; ldl c; add; ldl d; ldl a; add; mul; ldl a; rev; sub; stl x
       5 * cy::ldl + 2 * cy::add + cy::mul + cy::rev + cy::sub + cy::stl},
      {"x := ((a + b) + (c + d)) - ((a - b) - (c - d)) (both need three: the right to a temporary)",
       [](Workspace& ws) {
         Int x(ws), a(ws, 1), b(ws, 2), c(ws, 3), d(ws, 4);
         x = ((a + b) + (c + d)) - ((a - b) - (c - d));
       },
       // ldl a; ldl b; sub; ldl c; ldl d; sub; sub; stl t; ldl a; ldl b; add; ldl c; ldl d; add; add;
       // ldl t; sub; stl x
       (4 * cy::ldl + 3 * cy::sub) + cy::stl + (4 * cy::ldl + 3 * cy::add) + cy::ldl + cy::sub + cy::stl},

      // ---- without the error checks (occ21 -u)
      {"x := a * b without checks (prod: A = 5, b = 2)",
       [](Workspace& ws) { Int x(ws), a(ws, 3), b(ws, 5); x = a * b; },
       2 * cy::ldl + (cy::prod + 2) + cy::stl, kNoChecks},
      {"x := a * 4 without checks (bcnt)", [](Workspace& ws) { Int x(ws), a(ws, 3); x = a * 4; },
       cy::ldl + cy::bcnt + cy::stl, kNoChecks},
      {"x := a << b without checks (no csub0)", [](Workspace& ws) { Int x(ws), a(ws, 3), b(ws, 3); x = a << b; },
       2 * cy::ldl + (cy::shl + 3) + cy::stl, kNoChecks},
      {"x := a + b without checks (add still: overflow is the hardware's)",
       [](Workspace& ws) { Int x(ws), a(ws, 1), b(ws, 2); x = a + b; }, 2 * cy::ldl + cy::add + cy::stl, kNoChecks},

      // ---- multiple assignment
      {"a, b := b, a (ldl b; ldl a; stl b; stl a)",
       [](Workspace& ws) {
         Int a(ws, 1), b(ws, 2);
         t800::assign({a, b}, {b, a});
         if (a.value() != 2 || b.value() != 1) throw std::logic_error("not swapped");
       },
       2 * cy::ldl + 2 * cy::stl},
  });
}

TEST_CASE("BYTE arithmetic is checked into 0..255, or masked for the modulo operators", "[costs][sdk][byte]") {
  run_table({
      {"c := b + b (add; ldc 256; csub0)", [](Workspace& ws) { Byte c(ws), b(ws, 3); c = b + b; },
       // ldl b; ldl b; add; pfix 1; pfix 0; ldc 0; csub0; stl c
       2 * cy::ldl + cy::add + cy::ldc + 2 * kPrefix + cy::csub0 + cy::stl},
      {"c := b + b without checks", [](Workspace& ws) { Byte c(ws), b(ws, 3); c = b + b; },
       2 * cy::ldl + cy::add + cy::stl, kNoChecks},
      {"c := d + 1 (adc 1; ldc 256; csub0)", [](Workspace& ws) { Byte c(ws), d(ws, 5); c = d + 1; },
       // ldl d; adc 1; pfix 1; pfix 0; ldc 0; csub0; stl c
       cy::ldl + cy::adc + cy::ldc + 2 * kPrefix + cy::csub0 + cy::stl},
      {"c := b PLUS b (bsub; ldc 255; and)", [](Workspace& ws) { Byte c(ws), b(ws, 200); c = plus(b, b); },
       // ldl b; ldl b; bsub; pfix 15; ldc 15; and; stl c
       2 * cy::ldl + cy::bsub + cy::ldc + 1 * kPrefix + cy::and_ + cy::stl},
      {"c := BYTE i (ldc 256; csub0)", [](Workspace& ws) { Byte c(ws); Int i(ws, 65); c = t800::to_byte(i); },
       cy::ldl + cy::ldc + 2 * kPrefix + cy::csub0 + cy::stl},
      {"i := INT c (no code)", [](Workspace& ws) { Byte c(ws, 65); Int i(ws); i = t800::to_int(c); },
       cy::ldl + cy::stl},
      {"c := 'a' (ldc 97: pfix 6; ldc 1)", [](Workspace& ws) { Byte c(ws); c = 'a'; }, cy::ldc + 1 * kPrefix + cy::stl},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Byte b(ws, 200);
  Int i(ws, 300);
  CHECK_THROWS_AS(b = b + b, RunTimeError);
  CHECK_THROWS_AS(b = t800::to_byte(i), RunTimeError);
  CHECK_THROWS_AS(i = b, std::logic_error);  // occam needs INT b
  b = plus(b, b);
  CHECK(b.value() == 144);
}

TEST_CASE("checked INT operators raise the errors occam defines, the modulo ones wrap", "[costs][sdk][int]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int x(ws), big(ws, 0x7FFFFFFF), zero(ws, 0), minint(ws, INT32_MIN);
  CHECK_THROWS_AS(x = big + 1, RunTimeError);
  CHECK_THROWS_AS(x = big * 2, RunTimeError);
  CHECK_THROWS_AS(x = big / zero, RunTimeError);
  CHECK_THROWS_AS(x = minint / -1, RunTimeError);
  CHECK_THROWS_AS(x = big << 33, RunTimeError);
  x = plus(big, 1);
  CHECK(x.value() == INT32_MIN);
  x = times(big, 2);
  CHECK(x.value() == -2);
  x = minus(minint, 1);
  CHECK(x.value() == 0x7FFFFFFF);
  x = -7 % Word(3);  // occam's \ keeps the dividend's sign
  CHECK(x.value() == -1);
}

TEST_CASE("a BOOL takes the value form of its condition", "[costs][sdk][bool]") {
  run_table({
      {"f := a < b", [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2); f = a < b; },
       // ldl b; ldl a; gt; stl f
       2 * cy::ldl + cy::gt + cy::stl},
      {"f := a <= b", [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2); f = a <= b; },
       // ldl a; ldl b; gt; eqc 0; stl f
       2 * cy::ldl + cy::gt + cy::eqc + cy::stl},
      {"f := a = b", [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2); f = a == b; },
       // ldl a; ldl b; diff; eqc 0; stl f
       2 * cy::ldl + cy::diff + cy::eqc + cy::stl},
      {"f := a <> b", [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2); f = a != b; },
       // ldl a; ldl b; diff; eqc 0; eqc 0; stl f
       2 * cy::ldl + cy::diff + 2 * cy::eqc + cy::stl},
      {"f := a = 3", [](Workspace& ws) { Bool f(ws); Int a(ws, 1); f = a == 3; },
       // ldl a; eqc 3; stl f
       cy::ldl + cy::eqc + cy::stl},
      {"f := a <> 5", [](Workspace& ws) { Bool f(ws); Int a(ws, 1); f = a != 5; },
       // ldl a; eqc 5; eqc 0; stl f
       cy::ldl + 2 * cy::eqc + cy::stl},
      {"f := TRUE", [](Workspace& ws) { Bool f(ws); f = true; }, cy::ldc + cy::stl},
      {"f := NOT g", [](Workspace& ws) { Bool f(ws), g(ws, true); f = !g; },
       // ldl g; eqc 0; stl f
       cy::ldl + cy::eqc + cy::stl},
      {"f := g AND (a > b), g FALSE", [](Workspace& ws) { Bool f(ws), g(ws); Int a(ws, 2), b(ws, 1); f = g && (a > b); },
       // ldl g; cj L (taken); L: stl f
       cy::ldl + cy::cj_taken + cy::stl},
      {"f := (a > b) AND (c > d), a <= b: the right side does not run",
       [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2), c(ws, 4), d(ws, 3); f = (a > b) && (c > d); },
       // ldl a; ldl b; gt; cj L (taken); L: stl f
       2 * cy::ldl + cy::gt + cy::cj_taken + cy::stl},
      {"f := (a > b) AND (c > d), a > b",
       [](Workspace& ws) { Bool f(ws); Int a(ws, 2), b(ws, 1), c(ws, 4), d(ws, 3); f = (a > b) && (c > d); },
       // ldl a; ldl b; gt; cj L (not taken); ldl c; ldl d; gt; L: stl f
       4 * cy::ldl + 2 * cy::gt + cy::cj_not + cy::stl},
      {"f := (a > b) OR (c < d), a > b",
       [](Workspace& ws) { Bool f(ws); Int a(ws, 2), b(ws, 1), c(ws, 3), d(ws, 4); f = (a > b) || (c < d); },
       // ldl a; ldl b; gt; eqc 0; cj L (taken); L: eqc 0; stl f
       2 * cy::ldl + cy::gt + cy::eqc + cy::cj_taken + cy::eqc + cy::stl},
      {"f := (a > b) OR (c < d), a <= b",
       [](Workspace& ws) { Bool f(ws); Int a(ws, 1), b(ws, 2), c(ws, 3), d(ws, 4); f = (a > b) || (c < d); },
       // ldl a; ldl b; gt; eqc 0; cj L (not taken); ldl d; ldl c; gt; eqc 0; L: eqc 0; stl f
       4 * cy::ldl + 2 * cy::gt + 2 * cy::eqc + cy::cj_not + cy::eqc + cy::stl},
  });
}

TEST_CASE("an IF tests each condition in turn and jumps out of the branch that runs", "[costs][sdk][if]") {
  // IF
  //   a > b   -- ldl a; ldl b; gt; cj L2
  //     x := 1  -- ldc 1; stl x; j L1
  //   a = b   -- L2: ldl a; ldl b; diff; eqc 0; cj L3
  //     x := 2
  //   TRUE    -- L3: (no test)
  //     x := 3
  const auto choose = [](int av, int bv) {
    return [av, bv](Workspace& ws) {
      Int x(ws), a(ws, av), b(ws, bv);
      if (when(ws, a > b)) x = 1;
      else if (when(ws, a == b)) x = 2;
      else if (otherwise(ws)) x = 3;
    };
  };
  const std::uint64_t test1 = 2 * cy::ldl + cy::gt, test2 = 2 * cy::ldl + cy::diff + cy::eqc;
  const std::uint64_t branch = cy::ldc + cy::stl + cy::j;  // x := k; j L1
  run_table({
      {"the first branch", choose(2, 1), test1 + cy::cj_not + branch},
      {"the second branch", choose(1, 1), test1 + cy::cj_taken + test2 + cy::cj_not + branch},
      {"the TRUE branch", choose(1, 2), test1 + cy::cj_taken + test2 + cy::cj_taken + branch},
      {"(a > b) AND (c > d) with a <= b: one cj to the next branch",
       [](Workspace& ws) {
         Int x(ws), a(ws, 1), b(ws, 2), c(ws, 4), d(ws, 3);
         if (when(ws, (a > b) && (c > d))) x = 1;
       },
       // ldl a; ldl b; gt; cj L (taken)
       test1 + cy::cj_taken},
      {"(a > b) OR (c < d) with a <= b, c < d",
       [](Workspace& ws) {
         Int x(ws), a(ws, 1), b(ws, 2), c(ws, 3), d(ws, 4);
         if (when(ws, (a > b) || (c < d))) x = 1;
       },
       // ldl a; ldl b; gt; eqc 0; cj T (not taken); ldl d; ldl c; gt; cj L (not taken); T: x := 1; j
       test1 + cy::eqc + cy::cj_not + 2 * cy::ldl + cy::gt + cy::cj_not + branch},
      {"WHILE-style (i < n) AND (s > 0), both hold: ldl n; ldl i; gt; cj; ldl s; ldc 0; gt; cj",
       [](Workspace& ws) {
         Int x(ws), i(ws, 0), n(ws, 3), s(ws, 4);
         if (when(ws, (i < n) && (s > 0))) x = 1;
       },
       2 * cy::ldl + cy::gt + cy::cj_not + cy::ldl + cy::ldc + cy::gt + cy::cj_not + branch},
      {"a <> b before a cj: diff alone",
       [](Workspace& ws) {
         Int x(ws), a(ws, 1), b(ws, 2);
         if (when(ws, a != b)) x = 1;
       },
       // ldl a; ldl b; diff; cj L (not taken); ldc 1; stl x; j
       2 * cy::ldl + cy::diff + cy::cj_not + branch},
      {"a <> 0 before a cj: the value alone",
       [](Workspace& ws) {
         Int x(ws), a(ws, 0);
         if (when(ws, a != 0)) x = 1;
       },
       // ldl a; cj L (taken)
       cy::ldl + cy::cj_taken},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int a(ws, 1), b(ws, 2);
  CHECK_THROWS_AS([&] {
    if (when(ws, a > b)) return;
    t800::no_condition_true();
  }(), RunTimeError);
}

TEST_CASE("a WHILE of k iterations charges k+1 tests and k jumps back", "[costs][sdk][while]") {
  // i := 0 (set up before, not counted); WHILE i < n: i := i + 1
  //   L1: ldl n; ldl i; gt; cj L2; ldl i; adc 1; stl i; j L1; L2:
  const std::uint64_t test = 2 * cy::ldl + cy::gt, body = cy::ldl + cy::adc + cy::stl;
  const auto k_iterations = [=](std::uint64_t k) { return k * (test + cy::cj_not + body + cy::j) + test + cy::cj_taken; };
  for (int k : {0, 1, 5}) {
    INFO("k = " << k);
    // the coroutine form
    CHECK(charged([k](Workspace& ws) {
            Int i(ws), n(ws, k);
            While loop(ws);
            while (loop.test(i < n)) i = i + 1;
          }) == k_iterations(static_cast<std::uint64_t>(k)));
    // the lambda form
    CHECK(charged([k](Workspace& ws) {
            Int i(ws), n(ws, k);
            t800::while_(ws, [&] { return i < n; }, [&] { i = i + 1; });
          }) == k_iterations(static_cast<std::uint64_t>(k)));
  }
  // A 40-byte body: the cj forward needs a pfix (40 = #28), the j back an nfix (-40).
  CHECK(charged([](Workspace& ws) {
          Int i(ws), n(ws, 5);
          While loop(ws, CodeBytes{40});
          while (loop.test(i < n)) i = i + 1;
        }) == k_iterations(5) + 5 * 2 * kPrefix + 1 * kPrefix);
  // WHILE TRUE: no test, the jump back only (here cut after 3 iterations by the C++ loop).
  CHECK(charged([](Workspace& ws) {
          Int i(ws);
          While loop(ws);
          for (int n = 0; n < 3 && loop.test(Cond::constant(true)); ++n) i = i + 1;
        }) == 3 * body + 2 * cy::j);
}

TEST_CASE("a SEQ FOR of n iterations charges its set-up, the checks and n lends", "[costs][sdk][seqfor]") {
  // s := s + i in the body: ldl s; ldl i; add; stl s. After each iteration ldlp i; ldc 0; lend.
  const std::uint64_t body = 2 * cy::ldl + cy::add + cy::stl;
  const std::uint64_t lend_loops = cy::ldlp + cy::ldc + cy::lend_loop, lend_exits = cy::ldlp + cy::ldc + cy::lend_exit;
  const auto loop_of = [=](std::uint64_t n) { return n == 0 ? 0 : n * body + (n - 1) * lend_loops + lend_exits; };
  // SEQ i = 0 FOR n, n a variable: ldc 0; stl i; ldl n; stl i+1; ldl i+1; mint; csub0; cj L2
  const std::uint64_t zero_base = cy::ldc + cy::stl + cy::ldl + cy::stl + cy::ldl + cy::mint + cy::csub0;
  const auto sum_to = [](int base, int count) {
    return [=](Workspace& ws) {
      Int s(ws), n(ws, count);
      for (const Int& i : SeqFor(ws, base, n)) s = s + i;
    };
  };
  run_table({
      {"SEQ i = 0 FOR n, n = 4", sum_to(0, 4), zero_base + cy::cj_not + loop_of(4)},
      {"SEQ i = 0 FOR n, n = 1", sum_to(0, 1), zero_base + cy::cj_not + loop_of(1)},
      {"SEQ i = 0 FOR n, n = 0 (cj past the loop)", sum_to(0, 0), zero_base + cy::cj_taken},
      {"SEQ i = 1 FOR n (no overflow check for base 1)", sum_to(1, 3), zero_base + cy::cj_not + loop_of(3)},
      {"SEQ i = 5 FOR n (ldl i+1; adc 4)", sum_to(5, 3), zero_base + cy::ldl + cy::adc + cy::cj_not + loop_of(3)},
      {"SEQ i = 0 FOR n without checks: ldc 0; stl i; ldl n; stl i+1; ldl i+1; cj",
       [](Workspace& ws) {
         Int s(ws), n(ws, 4);
         for (const Int& i : SeqFor(ws, 0, n)) s = s + i;
       },
       cy::ldc + cy::stl + cy::ldl + cy::stl + cy::ldl + cy::cj_not + loop_of(4), kNoChecks},
      {"SEQ i = b FOR n: ldl b; stl i; ldl n; stl i+1; ldl i+1; adc -1; ldl i; add; ldl i+1; mint; csub0; cj",
       [](Workspace& ws) {
         Int s(ws), b(ws, 7), n(ws, 2);
         for (const Int& i : SeqFor(ws, b, n)) s = s + i;
       },
       (cy::ldl + cy::stl) * 2 + (cy::ldl + cy::adc + 1 * kPrefix + cy::ldl + cy::add) + cy::ldl + cy::mint +
           cy::csub0 + cy::cj_not + loop_of(2)},
      {"SEQ i = b FOR 10: ldl b; stl i; ldc 10; stl i+1; ldl i; adc 9 (no test, no cj)",
       [](Workspace& ws) {
         Int s(ws), b(ws, 7);
         for (const Int& i : SeqFor(ws, b, 10)) s = s + i;
       },
       cy::ldl + cy::stl + cy::ldc + cy::stl + cy::ldl + cy::adc + loop_of(10)},
      {"SEQ i = 0 FOR 10: ldc 0; stl i; ldc 10; stl i+1",
       [](Workspace& ws) {
         Int s(ws);
         for (const Int& i : SeqFor(ws, 0, 10)) s = s + i;
         if (s.value() != 45) throw std::logic_error("wrong sum");
       },
       2 * (cy::ldc + cy::stl) + loop_of(10)},
      {"the lambda form: seq_for(ws, 0, 10, body)",
       [](Workspace& ws) {
         Int s(ws);
         t800::seq_for(ws, 0, 10, [&](const Int& i) { s = s + i; });
       },
       2 * (cy::ldc + cy::stl) + loop_of(10)},
      {"a 40-byte body: lend's ldc needs a pfix",
       [](Workspace& ws) {
         Int s(ws);
         for (const Int& i : SeqFor(ws, 0, 10, CodeBytes{40})) s = s + i;
       },
       2 * (cy::ldc + cy::stl) + loop_of(10) + 10 * kPrefix},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int n(ws, -1);
  CHECK_THROWS_AS(SeqFor(ws, 0, n), RunTimeError);
}

TEST_CASE("declarations in a loop body take the same slots in every iteration", "[costs][sdk][seqfor]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int s(ws);
  std::vector<std::uint16_t> slots;
  for (const Int& i : SeqFor(ws, 0, 3)) {  // i at 1, its count at 2
    Int t(ws);
    slots.push_back(t.slot());
    for (const Int& k : SeqFor(ws, 0, 2)) s = s + k + i;  // k at 4 in every iteration
    (void)t;
  }
  CHECK(slots == std::vector<std::uint16_t>{3, 3, 3});
  Int after(ws);  // the loop's control block is free again
  CHECK(after.slot() == 1);
  CHECK(s.value() == 9);  // the sum over i = 0..2 of (0 + i) + (1 + i)
}

TEST_CASE("a CASE tests up to three values in turn and chops more in halves", "[costs][sdk][case]") {
  // CASE j
  //   1        -- ldc 1; ldl j; diff; cj L1
  //   3, 5     -- ldc 3; ldl j; diff; cj L2; ldl j; eqc 5; cj Lelse; j L2 (5: the last value)
  //   ELSE
  // and the branch's closing j
  const auto case3 = [](int sel) {
    return [sel](Workspace& ws) {
      Int j(ws, sel), x(ws);
      switch (case_of(ws, j, {{1}, {3, 5}}, t800::with_else)) {
        case 0: x = 1; break;
        case 1: x = 2; break;
        default: x = 3; break;
      }
    };
  };
  const std::uint64_t seq_test = cy::ldc + cy::ldl + cy::diff;  // ldc v; ldl j; diff
  const std::uint64_t last_test = cy::ldl + cy::eqc;            // ldl j; eqc v
  const std::uint64_t x_is = cy::ldc + cy::stl;
  run_table({
      {"selector 1", case3(1), seq_test + cy::cj_taken + cy::j + x_is},
      {"selector 3", case3(3), seq_test + cy::cj_not + seq_test + cy::cj_taken + cy::j + x_is},
      {"selector 5 (the last value: eqc, then j)", case3(5),
       2 * (seq_test + cy::cj_not) + last_test + cy::cj_not + cy::j + cy::j + x_is},
      {"selector 7 (ELSE)", case3(7), 2 * (seq_test + cy::cj_not) + last_test + cy::cj_taken + cy::j + x_is},
      // CASE j with 1, 3 5, 7, 9: `ldl j; ldc 5; gt; cj lower` (5 = the middle value), then 7, 9 in turn
      {"five values, selector 9 (binary chop, then two tests)",
       [](Workspace& ws) {
         Int j(ws, 9);
         (void)case_of(ws, j, {{1}, {3, 5}, {7}, {9}}, t800::with_else);
       },
       (cy::ldl + cy::ldc + cy::gt + cy::cj_not) + (seq_test + cy::cj_not) + (last_test + cy::cj_not) + cy::j + cy::j},
      {"five values, selector 3",
       [](Workspace& ws) {
         Int j(ws, 3);
         (void)case_of(ws, j, {{1}, {3, 5}, {7}, {9}}, t800::with_else);
       },
       (cy::ldl + cy::ldc + cy::gt + cy::cj_taken) + (seq_test + cy::cj_not) + (seq_test + cy::cj_taken) + cy::j},
      {"selector j + 1 goes to a temporary first: ldl j; adc 1; stl t; then ldl t",
       [](Workspace& ws) {
         Int j(ws, 0);
         (void)case_of(ws, j + 1, {{1}, {0}});
       },
       // ldl j; adc 1; stl t; ldl t; cj (0: not taken); ldl t; eqc 1; cj (not taken); j; j
       cy::ldl + cy::adc + cy::stl + cy::ldl + cy::cj_not + last_test + cy::cj_not + cy::j + cy::j},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int j(ws, 4);
  CHECK_THROWS_AS(case_of(ws, j, {{1}, {3, 5}}), RunTimeError);  // no ELSE: STOP
}

TEST_CASE("a subscript charges its range check, which the error checks decide", "[costs][sdk][array]") {
  // [8]BYTE bs is in the workspace (ldlp); [20]BYTE w and [6]INT v are in the vector space (ldl p).
  run_table({
      {"c := bs[i]: ldl i; ldc 8; csub0; ldlp bs; bsub; lb; stl c",
       [](Workspace& ws) { Int i(ws, 3); Byte c(ws); Array<Byte, 8> bs(ws); c = bs[i]; },
       cy::ldl + cy::ldc + cy::csub0 + cy::ldlp + cy::bsub + cy::lb + cy::stl},
      {"c := bs[i] without checks: ldl i; ldlp bs; bsub; lb; stl c",
       [](Workspace& ws) { Int i(ws, 3); Byte c(ws); Array<Byte, 8> bs(ws); c = bs[i]; },
       cy::ldl + cy::ldlp + cy::bsub + cy::lb + cy::stl, kNoChecks},
      {"bs[i] := c: ldl c; ldl i; ldc 8; csub0; ldlp bs; bsub; sb",
       [](Workspace& ws) { Int i(ws, 3); Byte c(ws, 7); Array<Byte, 8> bs(ws); bs[i] = c; },
       2 * cy::ldl + cy::ldc + cy::csub0 + cy::ldlp + cy::bsub + cy::sb},
      {"bs[i] := c without checks", [](Workspace& ws) { Int i(ws, 3); Byte c(ws, 7); Array<Byte, 8> bs(ws); bs[i] = c; },
       2 * cy::ldl + cy::ldlp + cy::bsub + cy::sb, kNoChecks},
      {"bs[3] := 'a': pfix 6; ldc 1; ldlp bs; adc 3; sb",
       [](Workspace& ws) { Array<Byte, 8> bs(ws); bs[3] = 'a'; },
       cy::ldc + 1 * kPrefix + cy::ldlp + cy::adc + cy::sb},
      {"w[i] := c, w in the vector space: ldl c; ldl i; pfix 1; ldc 4; csub0; ldl w; bsub; sb",
       [](Workspace& ws) { Int i(ws, 3); Byte c(ws, 7); Array<Byte, 20> w(ws); w[i] = c; },
       2 * cy::ldl + cy::ldc + 1 * kPrefix + cy::csub0 + cy::ldl + cy::bsub + cy::sb},
      {"x := w[4]: ldl w; ldnlp 1; lb; stl x",
       [](Workspace& ws) { Byte x(ws); Array<Byte, 20> w(ws); x = w[4]; },
       cy::ldl + cy::ldnlp + cy::lb + cy::stl},
      {"v[i] := v[j] + 1: ldl j; ldc 6; csub0; ldl v; wsub; ldnl 0; adc 1; ldl i; ldc 6; csub0; ldl v; wsub; stnl 0",
       [](Workspace& ws) {
         Int i(ws, 1), j(ws, 2);
         Array<Int, 6> v(ws, {0, 0, 41});
         v[i] = v[j] + 1;
         if (v.value(1) != 42) throw std::logic_error("not stored");
       },
       2 * (cy::ldl + cy::ldc + cy::csub0 + cy::ldl + cy::wsub) + cy::ldnl + cy::adc + cy::stnl},
      {"x := v[3]: ldl v; ldnl 3; stl x", [](Workspace& ws) { Int x(ws); Array<Int, 6> v(ws); x = v[3]; },
       cy::ldl + cy::ldnl + cy::stl},
      {"x := u[1], [2]INT u in the workspace: ldl u+1; stl x",
       [](Workspace& ws) { Int x(ws); Array<Int, 2> u(ws); x = u[1]; }, cy::ldl + cy::stl},
      {"y IS v[k]: ldl k; ldc 6; csub0; ldl v; wsub; stl y. y := y + 1: ldl y; ldnl 0; adc 1; ldl y; stnl 0",
       [](Workspace& ws) {
         Int k(ws, 4);
         Array<Int, 6> v(ws);
         Abbreviation<Int, 6> y = t800::abbreviate(v[k]);
         y = y + 1;
         if (v.value(4) != 1) throw std::logic_error("not stored");
       },
       (cy::ldl + cy::ldc + cy::csub0 + cy::ldl + cy::wsub + cy::stl) + (cy::ldl + cy::ldnl + cy::adc + cy::ldl + cy::stnl)},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int i(ws, 8), x(ws);
  Array<Byte, 8> bs(ws);
  Array<Int, 6> v(ws);
  Byte c(ws);
  CHECK_THROWS_AS(c = bs[i], RunTimeError);
  CHECK_THROWS_AS(bs[i] = c, RunTimeError);
  CHECK_THROWS_AS(x = v[i], RunTimeError);
  // the right side of AND does not run when the left fails: no error from v[i]
  Bool f(ws);
  f = (i < 6) && (v[i] == 0);
  CHECK_FALSE(f.value());
}

TEST_CASE("INT64 arithmetic is the T800's long arithmetic, word by word", "[costs][sdk][int64]") {
  // INT64 a, b, c at slots 0-1, 2-3, 4-5.
  const auto with = [](auto code) {
    return [code](Workspace& ws) {
      Int64 a(ws, 0x1'0000'0005), b(ws, 7), c(ws);
      code(ws, a, b, c);
    };
  };
  run_table({
      {"c := a + b: ldc 0; ldl a; ldl b; lsum; stl c; ldl a+1; ldl b+1; ladd; stl c+1",
       with([](Workspace&, Int64& a, Int64& b, Int64& c) { c = a + b; }),
       cy::ldc + 4 * cy::ldl + cy::lsum + cy::ladd + 2 * cy::stl},
      {"c := a - b (ldiff, lsub)", with([](Workspace&, Int64& a, Int64& b, Int64& c) { c = a - b; }),
       cy::ldc + 4 * cy::ldl + cy::ldiff + cy::lsub + 2 * cy::stl},
      {"c := a PLUS b (lsum twice)", with([](Workspace&, Int64& a, Int64& b, Int64& c) { c = plus(a, b); }),
       cy::ldc + 4 * cy::ldl + 2 * cy::lsum + 2 * cy::stl},
      {"c := a + 1: ldc 0; ldl a; ldc 1; lsum; stl c; ldl a+1; ldc 0; ladd; stl c+1",
       with([](Workspace&, Int64& a, Int64&, Int64& c) { c = a + 1; }),
       cy::ldc + 2 * cy::ldl + 2 * cy::ldc + cy::lsum + cy::ladd + 2 * cy::stl},
      {"c := a TIMES b: ldc 0; ldl b; ldl a; lmul; stl c; ldl b; ldl a+1; lmul; ldl b+1; ldl a; lmul; stl c+1",
       with([](Workspace&, Int64& a, Int64& b, Int64& c) { c = times(a, b); }),
       cy::ldc + 6 * cy::ldl + 3 * cy::lmul + 2 * cy::stl},
      {"c := a << 3: ldl a+1; ldl a; ldc 3; lshl; stl c; stl c+1",
       with([](Workspace&, Int64& a, Int64&, Int64& c) { c = a << 3; }),
       2 * cy::ldl + cy::ldc + (cy::lshl + 3) + 2 * cy::stl},
      {"c := a: ldl; stl; ldl; stl", with([](Workspace&, Int64& a, Int64&, Int64& c) { c = a; }),
       2 * (cy::ldl + cy::stl)},
      {"c := INT64 x: ldl x; xdble; stl c; stl c+1",
       with([](Workspace& ws, Int64&, Int64&, Int64& c) {
         Int x(ws, -3);
         c = t800::to_int64(x);
         if (c.value() != -3) throw std::logic_error("not extended");
       }),
       cy::ldl + cy::xdble + 2 * cy::stl},
      {"x := INT b: ldl b+1; ldl b; csngl; stl x",
       with([](Workspace& ws, Int64&, Int64& b, Int64&) {
         Int x(ws);
         x = t800::to_int(b);
       }),
       2 * cy::ldl + cy::csngl + cy::stl},
      {"f := a = b: ldl a; ldl b; diff; ldl a+1; ldl b+1; diff; or; eqc 0; stl f",
       with([](Workspace& ws, Int64& a, Int64& b, Int64&) {
         Bool f(ws);
         f = a == b;
       }),
       4 * cy::ldl + 2 * cy::diff + cy::or_ + cy::eqc + cy::stl},
      // a > b: a.hi; b.hi; gt; eqc 0; cj L1; a.hi; b.hi; diff; eqc 0; cj L2; ldc 1; a.lo; b.lo;
      // ldiff; rev; L1: eqc 0; L2: stl f
      {"f := a > b, the high words differ (a.hi > b.hi): the first cj is taken",
       with([](Workspace& ws, Int64& a, Int64& b, Int64&) {
         Bool f(ws);
         f = a > b;
         if (!f.value()) throw std::logic_error("wrong");
       }),
       (2 * cy::ldl + cy::gt + cy::eqc) + cy::cj_taken + cy::eqc + cy::stl},
      {"f := b > a (b.hi < a.hi): the second cj is taken",
       with([](Workspace& ws, Int64& a, Int64& b, Int64&) {
         Bool f(ws);
         f = b > a;
       }),
       (2 * cy::ldl + cy::gt + cy::eqc) + cy::cj_not + (2 * cy::ldl + cy::diff + cy::eqc) + cy::cj_taken + cy::stl},
      {"f := c > b, equal high words: the low words compared with ldiff",
       with([](Workspace& ws, Int64&, Int64& b, Int64& c) {
         Bool f(ws);
         c = 9;
         f = c > b;
       }),
       2 * (cy::ldc + cy::stl) + (2 * cy::ldl + cy::gt + cy::eqc) + cy::cj_not + (2 * cy::ldl + cy::diff + cy::eqc) +
           cy::cj_not + (cy::ldc + 2 * cy::ldl + cy::ldiff + cy::rev) + cy::eqc + cy::stl},
  });
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Int64 a(ws, INT64_MAX), c(ws);
  Int x(ws);
  CHECK_THROWS_AS(c = a + 1, RunTimeError);
  CHECK_THROWS_AS(x = t800::to_int(a), RunTimeError);
  c = plus(a, 1);
  CHECK(c.value() == INT64_MIN);
}

namespace {

// A process whose loop and IF bodies wait (co_await): the SDK's objects are plain C++ control
// flow, so a coroutine can use them.
sim::Task counting_process(occam::Process& p, std::uint64_t& cycles_before_waits, int& sum) {
  Workspace ws(p, MemoryConfig{}, {});
  Int s(ws), n(ws, 3);
  for (const Int& i : SeqFor(ws, 0, n)) {
    s = s + i;
    cycles_before_waits += p.pending();
    co_await p.spend();
    if (when(ws, i == 1)) {
      s = s + 10;
      cycles_before_waits += p.pending();
      co_await p.spend();
    }
  }
  While loop(ws);
  while (loop.test(s < 20)) {
    s = s + 1;
    cycles_before_waits += p.pending();
    co_await p.spend();
  }
  cycles_before_waits += p.pending();
  sum = s.value();
}

}  // namespace

TEST_CASE("a coroutine's loops and branches may wait inside their bodies", "[costs][sdk][coroutine]") {
  Machine m;
  std::uint64_t cycles = 0;
  int sum = 0;
  m.cpu.start(m.p, counting_process(m.p, cycles, sum));
  CHECK(m.kernel.run() == sim::Kernel::Outcome::finished);
  CHECK(sum == 20);  // 0 + 1 + 2 + 10 = 13, then 7 more
  // SEQ i = 0 FOR n: ldc 0; stl i; ldl n; stl i+1; ldl i+1; mint; csub0; cj — then per iteration
  // s := s + i (6), the IF: ldl i; eqc 1; cj (taken 4 or, i = 1, not taken 2 + s := s + 10 and j),
  // and ldlp i; ldc 0; lend.
  const std::uint64_t setup = cy::ldc + cy::stl + cy::ldl + cy::stl + cy::ldl + cy::mint + cy::csub0 + cy::cj_not;
  const std::uint64_t add_i = 2 * cy::ldl + cy::add + cy::stl, add_k = cy::ldl + cy::adc + cy::stl;
  const std::uint64_t test = cy::ldl + cy::eqc;
  const std::uint64_t seq_for = setup + 3 * add_i + 2 * (test + cy::cj_taken) + (test + cy::cj_not + add_k + cy::j) +
                                2 * (cy::ldlp + cy::ldc + cy::lend_loop) + (cy::ldlp + cy::ldc + cy::lend_exit);
  // WHILE s < 20 from 13: 7 tests not taken, 7 bodies, 7 jumps back, 1 test taken.
  const std::uint64_t while_test = cy::ldc + 1 * kPrefix + cy::ldl + cy::gt;  // pfix 1; ldc 4; ldl s; gt
  const std::uint64_t while_loop = 7 * (while_test + cy::cj_not + add_k + cy::j) + while_test + cy::cj_taken;
  CHECK(cycles == seq_for + while_loop);
}
