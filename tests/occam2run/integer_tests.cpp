// INT, BYTE and BOOL expressions and assignments run from occam source: each value worked out
// by hand, each construct's cycles summed from the sequence of docs/cost-model.md ("The kernel
// SDK: integers and control flow", rows S1-S14 and C1-C5). Slots are the declaration order.
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// INT x, a, b: x at slot 0, a at 1, b at 2.
constexpr const char* kXab = "INT x, a, b:\n";
constexpr std::int64_t x = 0, a = 1, b = 2;

}  // namespace

TEST_CASE("INT assignment of a constant is ldc k, stl x, with the prefixes of k") {
  const std::int64_t stl_x = cyc(Instr::stl, x);
  check({"", kXab, "", "x := 5\n", print("x")}, "5 ", cyc(Instr::ldc, 5) + stl_x);
  // 1000 needs two pfix bytes (#3E8: three nibbles), -1 one nfix
  check({"", kXab, "", "x := 1000\n", print("x")}, "1000 ", cyc(Instr::ldc, 1000) + stl_x);
  CHECK(cyc(Instr::ldc, 1000) == 1 + 2);
  check({"", kXab, "", "x := -1\n", print("x")}, "-1 ", cyc(Instr::ldc, -1) + stl_x);
  CHECK(cyc(Instr::ldc, -1) == 1 + 1);
}

TEST_CASE("INT assignment of a variable is ldl y, stl x") {
  check({"", kXab, "a := 42\n", "x := a\n", print("x")}, "42 ", cyc(Instr::ldl, a) + cyc(Instr::stl, x));
}

TEST_CASE("INT + - * / and REM are add sub mul div rem between two loads") {
  const std::string setup = "a, b := 17, 5\n";
  const std::int64_t loads = cyc(Instr::ldl, a) + cyc(Instr::ldl, b), stl_x = cyc(Instr::stl, x);
  check({"", kXab, setup, "x := a + b\n", print("x")}, "22 ", loads + cyc(Instr::add) + stl_x);
  check({"", kXab, setup, "x := a - b\n", print("x")}, "12 ", loads + cyc(Instr::sub) + stl_x);
  check({"", kXab, setup, "x := a * b\n", print("x")}, "85 ", loads + cyc(Instr::mul) + stl_x);
  check({"", kXab, setup, "x := a / b\n", print("x")}, "3 ", loads + cyc(Instr::div) + stl_x);
  check({"", kXab, setup, "x := a \\ b\n", print("x")}, "2 ", loads + cyc(Instr::rem) + stl_x);
  // occam: / truncates towards zero, REM has the dividend's sign
  check({"", kXab, "a, b := -17, 5\n", "x := a / b\n", print("x")}, "-3 ", loads + cyc(Instr::div) + stl_x);
  check({"", kXab, "a, b := -17, 5\n", "x := a \\ b\n", print("x")}, "-2 ", loads + cyc(Instr::rem) + stl_x);
  // S5, S6 of docs/cost-model.md: 6, 44, 45, 43
  CHECK(loads + cyc(Instr::mul) + stl_x == 44);
  CHECK(loads + cyc(Instr::div) + stl_x == 45);
}

TEST_CASE("INT + and - of a constant are adc, k - a and -a subtract from a load of k") {
  const std::string setup = "a := 17\n";
  const std::int64_t ldl_a = cyc(Instr::ldl, a), stl_x = cyc(Instr::stl, x);
  check({"", kXab, setup, "x := a + 3\n", print("x")}, "20 ", ldl_a + cyc(Instr::adc, 3) + stl_x);
  check({"", kXab, setup, "x := 3 + a\n", print("x")}, "20 ", ldl_a + cyc(Instr::adc, 3) + stl_x);
  check({"", kXab, setup, "x := a - 1\n", print("x")}, "16 ", ldl_a + cyc(Instr::adc, -1) + stl_x);  // adc -1: one nfix
  check({"", kXab, setup, "x := 3 - a\n", print("x")}, "-14 ", cyc(Instr::ldc, 3) + ldl_a + cyc(Instr::sub) + stl_x);
  check({"", kXab, setup, "x := -a\n", print("x")}, "-17 ", cyc(Instr::ldc, 0) + ldl_a + cyc(Instr::sub) + stl_x);
}

TEST_CASE("INT a * 2 is ldl a, dup, add and a product of two sums needs three registers") {
  const std::int64_t ldl_a = cyc(Instr::ldl, a), ldl_b = cyc(Instr::ldl, b), stl_x = cyc(Instr::stl, x);
  check({"", kXab, "a := 17\n", "x := a * 2\n", print("x")}, "34 ", ldl_a + cyc(Instr::dup) + cyc(Instr::add) + stl_x);
  // (a + b) * (a - b): each side needs 2 registers, the left first 3: no spill, no rev
  const std::int64_t sum = ldl_a + ldl_b + cyc(Instr::add), difference = ldl_a + ldl_b + cyc(Instr::sub);
  check({"", kXab, "a, b := 17, 5\n", "x := (a + b) * (a - b)\n", print("x")}, "264 ", sum + difference + cyc(Instr::mul) + stl_x);
}

TEST_CASE("INT PLUS MINUS TIMES are bsub diff prod and wrap around") {
  const std::string setup = "a, b := 17, 5\n";
  const std::int64_t loads = cyc(Instr::ldl, a) + cyc(Instr::ldl, b), stl_x = cyc(Instr::stl, x);
  check({"", kXab, setup, "x := a PLUS b\n", print("x")}, "22 ", loads + cyc(Instr::bsub) + stl_x);
  check({"", kXab, setup, "x := a MINUS b\n", print("x")}, "12 ", loads + cyc(Instr::diff) + stl_x);
  // prod takes b + 4 cycles, b the highest set bit of A, the operand loaded last: 5 = #101, b = 2
  check({"", kXab, setup, "x := a TIMES b\n", print("x")}, "85 ", loads + cyc(Instr::prod_base) + 2 + stl_x);
  // a constant operand of prod is loaded last, so its bits set the time: 6 = #110, b = 2 (S8: 10)
  check({"", kXab, setup, "x := a TIMES 6\n", print("x")}, "102 ",
        cyc(Instr::ldl, a) + cyc(Instr::ldc, 6) + cyc(Instr::prod_base) + 2 + stl_x);
  // wrap-around: MOSTPOS INT PLUS 1 is MOSTNEG INT; a constant operand of bsub is loaded first
  check({"", kXab, "a := MOSTPOS INT\n", "x := a PLUS 1\n", print("x")}, "-2147483648 ",
        cyc(Instr::ldc, 1) + cyc(Instr::ldl, a) + cyc(Instr::bsub) + stl_x);
  check({"", kXab, "a := MOSTNEG INT\n", "x := a MINUS 1\n", print("x")}, "2147483647 ",
        cyc(Instr::ldl, a) + cyc(Instr::ldc, 1) + cyc(Instr::diff) + stl_x);
  // TIMES 2 is the shift-immediate code for one place: dup, bsub (S9)
  check({"", kXab, "a := MOSTPOS INT\n", "x := a TIMES 2\n", print("x")}, "-2 ",
        cyc(Instr::ldl, a) + cyc(Instr::dup) + cyc(Instr::bsub) + stl_x);
}

TEST_CASE("INT bitwise and or xor not are and or xor not") {
  const std::string setup = "a, b := #F0F0, #FF00\n";
  const std::int64_t loads = cyc(Instr::ldl, a) + cyc(Instr::ldl, b), stl_x = cyc(Instr::stl, x);
  check({"", kXab, setup, "x := a /\\ b\n", print("x")}, "61440 ", loads + cyc(Instr::and_) + stl_x);   // #F000
  check({"", kXab, setup, "x := a \\/ b\n", print("x")}, "65520 ", loads + cyc(Instr::or_) + stl_x);    // #FFF0
  check({"", kXab, setup, "x := a >< b\n", print("x")}, "4080 ", loads + cyc(Instr::xor_) + stl_x);     // #0FF0
  check({"", kXab, setup, "x := ~a\n", print("x")}, "-61681 ", cyc(Instr::ldl, a) + cyc(Instr::not_) + stl_x);
  CHECK(loads + cyc(Instr::and_) + stl_x == 7);  // S11
}

TEST_CASE("INT shifts by a constant are the shift-immediate code and by a variable a checked shl") {
  const std::string setup = "a, b := 3, 4\n";
  const std::int64_t ldl_a = cyc(Instr::ldl, a), stl_x = cyc(Instr::stl, x);
  const std::int64_t bcnt = cyc(Instr::bcnt);
  check({"", kXab, setup, "x := a << 1\n", print("x")}, "6 ", ldl_a + cyc(Instr::dup) + cyc(Instr::bsub) + stl_x);
  check({"", kXab, setup, "x := a << 2\n", print("x")}, "12 ", ldl_a + bcnt + stl_x);
  check({"", kXab, setup, "x := a << 3\n", print("x")}, "24 ", ldl_a + cyc(Instr::ldc, 0) + cyc(Instr::wsubdb) + stl_x);
  check({"", kXab, setup, "x := a << 4\n", print("x")}, "48 ", ldl_a + 2 * bcnt + stl_x);
  // shl takes n + 2 cycles (+ its pfix): the row is n = 0, the n added
  check({"", kXab, setup, "x := a << 5\n", print("x")}, "96 ", ldl_a + cyc(Instr::ldc, 5) + cyc(Instr::shl_base) + 5 + stl_x);
  check({"", kXab, setup, "x := a << 6\n", print("x")}, "192 ", ldl_a + 3 * bcnt + stl_x);
  check({"", kXab, "a := 96\n", "x := a >> 3\n", print("x")}, "12 ", ldl_a + cyc(Instr::ldc, 3) + cyc(Instr::shr_base) + 3 + stl_x);
  // a << b: the count checked into 0..32 (ldc 33 has a pfix), then shl of b places (S10: 13 + b)
  const std::int64_t checked = ldl_a + cyc(Instr::ldl, b) + cyc(Instr::ldc, 33) + cyc(Instr::csub0);
  check({"", kXab, setup, "x := a << b\n", print("x")}, "48 ", checked + cyc(Instr::shl_base) + 4 + stl_x);
  CHECK(checked + cyc(Instr::shl_base) + 4 + stl_x == 13 + 4);
  check({"", kXab, "a, b := 96, 4\n", "x := a >> b\n", print("x")}, "6 ", checked + cyc(Instr::shr_base) + 4 + stl_x);
}

TEST_CASE("BYTE arithmetic is checked into 0 to 255 by ldc 256, csub0 and modulo arithmetic masked") {
  // BYTE b, c: INT i: b at slot 0, c at 1, i at 2
  const std::string decls = "BYTE b, c:\nINT i:\n";
  const std::int64_t ldl_b = cyc(Instr::ldl, 0), stl_c = cyc(Instr::stl, 1), check256 = cyc(Instr::ldc, 256) + cyc(Instr::csub0);
  CHECK(cyc(Instr::ldc, 256) == 1 + 2);  // #100: two pfix
  // S14: 12, 10, 9, 3
  check({"", decls, "b := 100\n", "c := b + b\n", print("INT c")}, "200 ", ldl_b + ldl_b + cyc(Instr::add) + check256 + stl_c);
  check({"", decls, "b := 200\n", "c := b PLUS b\n", print("INT c")}, "144 ",
        ldl_b + ldl_b + cyc(Instr::bsub) + cyc(Instr::ldc, 255) + cyc(Instr::and_) + stl_c);  // 400 - 256
  check({"", decls, "i := 65\n", "c := BYTE i\n", print("INT c")}, "65 ", cyc(Instr::ldl, 2) + check256 + stl_c);
  check({"", decls, "c := 'z'\n", "i := INT c\n", print("i")}, "122 ", cyc(Instr::ldl, 1) + cyc(Instr::stl, 2));
  check({"", decls, "", "c := 'A'\n", print("INT c")}, "65 ", cyc(Instr::ldc, 65) + stl_c);
}

TEST_CASE("BOOL values of comparisons, NOT, AND and OR are the leaf codes of docs/cost-model.md C1 to C5") {
  // BOOL f, g: INT a, b: f at slot 0, g at 1, a at 2, b at 3
  const std::string decls = "BOOL f, g:\nINT a, b:\n";
  const std::string setup = "a, b := 3, 2\ng := TRUE\n";
  const std::int64_t la = cyc(Instr::ldl, 2), lb = cyc(Instr::ldl, 3), lg = cyc(Instr::ldl, 1), stl_f = cyc(Instr::stl, 0);
  const std::int64_t gt = cyc(Instr::gt), eqc0 = cyc(Instr::eqc, 0);
  const auto value = [&](const std::string& e, const std::string& printed, std::int64_t cycles) {
    check({"", decls, setup, "f := " + e + "\n", print("INT f")}, printed, cycles);
  };
  value("a > b", "1 ", la + lb + gt + stl_f);
  value("a < b", "0 ", lb + la + gt + stl_f);
  value("a <= b", "0 ", la + lb + gt + eqc0 + stl_f);
  value("a >= b", "1 ", lb + la + gt + eqc0 + stl_f);
  value("a = b", "0 ", la + lb + cyc(Instr::diff) + eqc0 + stl_f);
  value("a = 3", "1 ", la + cyc(Instr::eqc, 3) + stl_f);
  value("a <> b", "1 ", la + lb + cyc(Instr::diff) + eqc0 + eqc0 + stl_f);
  value("TRUE", "1 ", cyc(Instr::ldc, 1) + stl_f);
  value("NOT g", "0 ", lg + eqc0 + stl_f);
  // as a value, g AND r is `g; cj L; r; L:`: g TRUE, so cj is not taken and r runs
  value("g AND (a > b)", "1 ", lg + cyc(Instr::cj_not_taken) + la + lb + gt + stl_f);
  // g OR r is `g inverted; cj L; r inverted; L: eqc 0`: g TRUE, the cj is taken past r
  value("g OR (a < b)", "1 ", lg + eqc0 + cyc(Instr::cj_taken) + eqc0 + stl_f);
}

TEST_CASE("INT multiple assignment takes every value before it stores any") {
  // costed_int.hpp's assign and docs/cost-model.md S13: occ21 loads every value, then stores
  // them last first: `ldl b; ldl a; stl b; stl a`, what the single assignments cost.
  const std::int64_t cycles = cyc(Instr::ldl, b) + cyc(Instr::stl, a) + cyc(Instr::ldl, a) + cyc(Instr::stl, b);
  check({"", kXab, "a, b := 1, 2\n", "a, b := b, a\n", print("a") + print("b")}, "2 1 ", cycles);
}
