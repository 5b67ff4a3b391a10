// IF, WHILE, CASE and replicated SEQ run from occam source: the branch taken and the loop
// counts worked out by hand, the cycles summed from docs/cost-model.md rows C1-C5 and F1-F7
// (every jump short: the SDK lays out no code, so cj, j and lend's ldc have no prefix).
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// INT x, a, b, c, d: slots 0 to 4.
constexpr const char* kDecls = "INT x, a, b, c, d:\n";
const std::int64_t la = cyc(Instr::ldl, 1), lb = cyc(Instr::ldl, 2), lc = cyc(Instr::ldl, 3), ld = cyc(Instr::ldl, 4);
const std::int64_t stl_x = cyc(Instr::stl, 0);
const std::int64_t taken = cyc(Instr::cj_taken), not_taken = cyc(Instr::cj_not_taken), j = cyc(Instr::j);
const std::int64_t gt = cyc(Instr::gt), eqc0 = cyc(Instr::eqc, 0);

// IF c: x := 1, TRUE: x := 2
std::string if_else(const std::string& c) { return "IF\n  " + c + "\n    x := 1\n  TRUE\n    x := 2\n"; }
// the two branches' bodies, each ending with its j (F1: the last one too)
const std::int64_t first_branch = cyc(Instr::ldc, 1) + stl_x + j, true_branch = cyc(Instr::ldc, 2) + stl_x + j;

}  // namespace

TEST_CASE("IF a > b runs the first branch with cj not taken and the TRUE branch after cj taken") {
  check({"", kDecls, "a, b := 3, 2\n", if_else("a > b"), print("x")}, "1 ", la + lb + gt + not_taken + first_branch);
  check({"", kDecls, "a, b := 2, 3\n", if_else("a > b"), print("x")}, "2 ", la + lb + gt + taken + true_branch);
  // F1: a > b, first branch: 6 + 2 + B + 3
  CHECK(la + lb + gt + not_taken == 6 + 2);
}

TEST_CASE("IF conditions before a cj are the leaf codes of the comparisons") {
  const std::string setup = "a, b := 3, 2\n";
  check({"", kDecls, setup, if_else("a < b"), print("x")}, "2 ", lb + la + gt + taken + true_branch);
  check({"", kDecls, setup, if_else("a <= b"), print("x")}, "2 ", la + lb + gt + eqc0 + taken + true_branch);
  check({"", kDecls, setup, if_else("a >= b"), print("x")}, "1 ", lb + la + gt + eqc0 + not_taken + first_branch);
  check({"", kDecls, setup, if_else("a = b"), print("x")}, "2 ", la + lb + cyc(Instr::diff) + eqc0 + taken + true_branch);
  check({"", kDecls, setup, if_else("a = 3"), print("x")}, "1 ", la + cyc(Instr::eqc, 3) + not_taken + first_branch);
  // <> before a cj: diff alone (C3); <> 0: the variable alone
  check({"", kDecls, setup, if_else("a <> b"), print("x")}, "1 ", la + lb + cyc(Instr::diff) + not_taken + first_branch);
  check({"", kDecls, setup, if_else("a <> 0"), print("x")}, "1 ", la + not_taken + first_branch);
}

TEST_CASE("IF with AND tests the right side only when the left holds") {
  const std::string both = "(a > b) AND (c > d)";
  check({"", kDecls, "a, b, c, d := 3, 2, 5, 4\n", if_else(both), print("x")}, "1 ",
        la + lb + gt + not_taken + lc + ld + gt + not_taken + first_branch);
  check({"", kDecls, "a, b, c, d := 3, 2, 4, 5\n", if_else(both), print("x")}, "2 ",
        la + lb + gt + not_taken + lc + ld + gt + taken + true_branch);
  // the left fails: the cj jumps to the next branch, c > d is not evaluated
  check({"", kDecls, "a, b, c, d := 2, 3, 5, 4\n", if_else(both), print("x")}, "2 ", la + lb + gt + taken + true_branch);
}

TEST_CASE("IF with OR jumps past the right side when the left holds") {
  const std::string either = "(a > b) OR (c > d)";
  // the left inverted (gt, eqc 0) and cj to the branch: taken when the left holds
  check({"", kDecls, "a, b, c, d := 3, 2, 4, 5\n", if_else(either), print("x")}, "1 ", la + lb + gt + eqc0 + taken + first_branch);
  check({"", kDecls, "a, b, c, d := 2, 3, 5, 4\n", if_else(either), print("x")}, "1 ",
        la + lb + gt + eqc0 + not_taken + lc + ld + gt + not_taken + first_branch);
  check({"", kDecls, "a, b, c, d := 2, 3, 4, 5\n", if_else(either), print("x")}, "2 ",
        la + lb + gt + eqc0 + not_taken + lc + ld + gt + taken + true_branch);
}

TEST_CASE("IF of three branches tests each condition in turn until one holds") {
  const std::string three = "IF\n  a = 1\n    x := 10\n  a = 2\n    x := 20\n  TRUE\n    x := 30\n";
  const std::int64_t test1 = la + cyc(Instr::eqc, 1), test2 = la + cyc(Instr::eqc, 2);
  check({"", kDecls, "a := 2\n", three, print("x")}, "20 ", test1 + taken + test2 + not_taken + cyc(Instr::ldc, 20) + stl_x + j);
  check({"", kDecls, "a := 7\n", three, print("x")}, "30 ", test1 + taken + test2 + taken + cyc(Instr::ldc, 30) + stl_x + j);
}

TEST_CASE("WHILE i < n is test, cj, body, j back an iteration and the test and cj taken at the exit") {
  // INT i, n: i at 0, n at 1. i < n is `ldl n; ldl i; gt` (C1).
  const Program p{"", "INT i, n:\n", "i, n := 0, 3\n", "WHILE i < n\n  i := i + 1\n", print("i")};
  const std::int64_t test = cyc(Instr::ldl, 1) + cyc(Instr::ldl, 0) + gt;
  const std::int64_t body = cyc(Instr::ldl, 0) + cyc(Instr::adc, 1) + cyc(Instr::stl, 0);
  const std::int64_t iteration = test + not_taken + body + j;
  check(p, "3 ", 3 * iteration + test + taken);
  CHECK(test + not_taken + j == 11);  // F2: 11 + B an iteration, 10 at the exit
  CHECK(test + taken == 10);
  // no iteration: the test and its cj taken only
  check({"", "INT i, n:\n", "i, n := 5, 3\n", "WHILE i < n\n  i := i + 1\n", print("i")}, "5 ", test + taken);
}

TEST_CASE("CASE of up to three values tests them in ascending order") {
  // INT s, x: s at 0, x at 1
  const std::string decls = "INT s, x:\n";
  const std::string choice = "CASE s\n  3\n    x := 30\n  1\n    x := 10\n  ELSE\n    x := 0\n";
  const std::int64_t ls = cyc(Instr::ldl, 0), stl = cyc(Instr::stl, 1);
  const std::int64_t test1 = cyc(Instr::ldc, 1) + ls + cyc(Instr::diff);  // ldc 1; ldl s; diff; cj branch
  const std::int64_t last3 = ls + cyc(Instr::eqc, 3);                      // ldl s; eqc 3; cj else; j branch
  // each branch ends with its j
  check({"", decls, "s := 1\n", choice, print("x")}, "10 ", test1 + taken + cyc(Instr::ldc, 10) + stl + j);
  check({"", decls, "s := 3\n", choice, print("x")}, "30 ", test1 + not_taken + last3 + not_taken + j + cyc(Instr::ldc, 30) + stl + j);
  check({"", decls, "s := 5\n", choice, print("x")}, "0 ", test1 + not_taken + last3 + taken + cyc(Instr::ldc, 0) + stl + j);
  // F6: a test passed 6, matching 8; the last 6 + 3 (8 to ELSE)
  CHECK(test1 + not_taken == 6);
  CHECK(last3 + taken == 8);
  // a branch of two values, and 0 tested by the variable alone (ldl s; cj)
  const std::string pair = "CASE s\n  0\n    x := 1\n  2, 4\n    x := 2\n  ELSE\n    x := 3\n";
  check({"", decls, "s := 4\n", pair, print("x")}, "2 ",
        ls + not_taken + cyc(Instr::ldc, 2) + ls + cyc(Instr::diff) + not_taken + ls + cyc(Instr::eqc, 4) + not_taken + j +
            cyc(Instr::ldc, 2) + stl + j);
  check({"", decls, "s := 0\n", pair, print("x")}, "1 ", ls + taken + cyc(Instr::ldc, 1) + stl + j);
}

TEST_CASE("CASE of four values chops the range with gt before the sequential tests") {
  const std::string decls = "INT s, x:\n";
  const std::string choice = "CASE s\n  1\n    x := 1\n  2\n    x := 2\n  3\n    x := 3\n  4\n    x := 4\n";
  const std::int64_t ls = cyc(Instr::ldl, 0), stl = cyc(Instr::stl, 1);
  // the middle value of 1 2 3 4 is 2 (the lower middle): s > 2 goes to the upper half 3 4
  const std::int64_t chop = ls + cyc(Instr::ldc, 2) + gt;
  check({"", decls, "s := 4\n", choice, print("x")}, "4 ",
        chop + not_taken + cyc(Instr::ldc, 3) + ls + cyc(Instr::diff) + not_taken + ls + cyc(Instr::eqc, 4) + not_taken + j +
            cyc(Instr::ldc, 4) + stl + j);
  // s <= 2: cj taken to the lower half 1 2
  check({"", decls, "s := 1\n", choice, print("x")}, "1 ",
        chop + taken + cyc(Instr::ldc, 1) + ls + cyc(Instr::diff) + taken + cyc(Instr::ldc, 1) + stl + j);
  CHECK(chop + not_taken == 7);  // F7: 7 a chop, 9 to the lower half
}

TEST_CASE("SEQ i = 0 FOR n sets up the index and count, checks the count and loops with lend") {
  // INT x, n: x at 0, n at 1; the replicator's index at 2 and its count at 3
  const std::int64_t i = 2, count = 3;
  const std::int64_t setup = cyc(Instr::ldc, 0) + cyc(Instr::stl, i) + cyc(Instr::ldl, 1) + cyc(Instr::stl, count);
  const std::int64_t count_test = cyc(Instr::ldl, count) + cyc(Instr::mint) + cyc(Instr::csub0);
  const std::int64_t body = cyc(Instr::ldl, 0) + cyc(Instr::ldl, i) + cyc(Instr::add) + cyc(Instr::stl, 0);
  const std::int64_t loops = cyc(Instr::ldlp, i) + cyc(Instr::ldc, 0) + cyc(Instr::lend_loop);
  const std::int64_t exits = cyc(Instr::ldlp, i) + cyc(Instr::ldc, 0) + cyc(Instr::lend_exit);
  const std::string loop = "SEQ i = 0 FOR n\n  x := x + i\n";
  check({"", "INT x, n:\n", "x, n := 0, 3\n", loop, print("x")}, "3 ", setup + count_test + not_taken + 3 * body + 2 * loops + exits);
  CHECK(setup + count_test + not_taken == 14);  // F3: 14, then n B + 13 (n - 1) + 8
  CHECK(loops == 13);
  CHECK(exits == 8);
  // n = 0: the cj past the loop is taken (F3: 16)
  check({"", "INT x, n:\n", "x, n := 7, 0\n", loop, print("x")}, "7 ", setup + count_test + taken);
}

TEST_CASE("SEQ i = b FOR n also checks that b + n - 1 does not overflow and a constant count needs no test") {
  const std::int64_t i = 3, count = 4;  // INT x, b, n: then the index and count
  const std::int64_t body = cyc(Instr::ldl, 0) + cyc(Instr::ldl, i) + cyc(Instr::add) + cyc(Instr::stl, 0);
  const std::int64_t loops = cyc(Instr::ldlp, i) + cyc(Instr::ldc, 0) + cyc(Instr::lend_loop);
  const std::int64_t exits = cyc(Instr::ldlp, i) + cyc(Instr::ldc, 0) + cyc(Instr::lend_exit);
  const std::int64_t setup = cyc(Instr::ldl, 1) + cyc(Instr::stl, i) + cyc(Instr::ldl, 2) + cyc(Instr::stl, count);
  const std::int64_t overflow = cyc(Instr::ldl, count) + cyc(Instr::adc, -1) + cyc(Instr::ldl, i) + cyc(Instr::add);
  const std::int64_t count_test = cyc(Instr::ldl, count) + cyc(Instr::mint) + cyc(Instr::csub0) + not_taken;
  CHECK(setup + overflow + count_test == 22);  // F4
  // 10 + 11 + 12 = 33
  check({"", "INT x, b, n:\n", "x, b, n := 0, 10, 3\n", "SEQ i = b FOR n\n  x := x + i\n", print("x")}, "33 ",
        setup + overflow + count_test + 3 * body + 2 * loops + exits);
  // SEQ i = 0 FOR 4: ldc 0; stl i; ldc 4; stl i+1, no test (F4: 4); 0 + 1 + 2 + 3 = 6
  const std::int64_t constant = cyc(Instr::ldc, 0) + cyc(Instr::stl, i) + cyc(Instr::ldc, 4) + cyc(Instr::stl, count);
  check({"", "INT x, b, n:\n", "x := 0\n", "SEQ i = 0 FOR 4\n  x := x + i\n", print("x")}, "6 ",
        constant + 4 * body + 3 * loops + exits);
}

TEST_CASE("IF of a BOOL variable tests it with ldl before the cj") {
  // BOOL g: INT x: g at 0, x at 1
  const std::string body = "IF\n  g\n    x := 1\n  TRUE\n    x := 2\n";
  const std::int64_t lg = cyc(Instr::ldl, 0), stl = cyc(Instr::stl, 1);
  check({"", "BOOL g:\nINT x:\n", "g := TRUE\n", body, print("x")}, "1 ", lg + not_taken + cyc(Instr::ldc, 1) + stl + j);
  check({"", "BOOL g:\nINT x:\n", "g := FALSE\n", body, print("x")}, "2 ", lg + taken + cyc(Instr::ldc, 2) + stl + j);
  // NOT g: ldl g; eqc 0 before the cj
  check({"", "BOOL g:\nINT x:\n", "g := FALSE\n", "IF\n  NOT g\n    x := 1\n  TRUE\n    x := 2\n", print("x")}, "1 ",
        lg + eqc0 + not_taken + cyc(Instr::ldc, 1) + stl + j);
}

namespace {
// CASE a with options 0..13 (x := 20 + v) and ELSE (x := 1): 14 dense values, a jump table.
std::string case_of_14() {
  std::string s = "CASE a\n";
  for (int v = 0; v < 14; ++v) s += "  " + std::to_string(v) + "\n    x := " + std::to_string(20 + v) + "\n";
  return s + "  ELSE\n    x := 1\n";
}
// The table's bounds (F8): `ldc 0; ldl a; gt; eqc 0; cj` and `ldl a; ldc 13; gt; eqc 0; cj`.
const std::int64_t below_test = cyc(Instr::ldc, 0) + la + gt + eqc0;
const std::int64_t above_test = la + cyc(Instr::ldc, 13) + gt + eqc0;
// The jump: `ldl a; ldc 2; prod; ldc 2; ldpi; bsub; gcall` (prod's A is 2: b = 1), the entry's
// `pfix; j`.
const std::int64_t table_jump = la + cyc(Instr::ldc, 2) + cyc(Instr::prod_base) + 1 + cyc(Instr::ldc, 2) + cyc(Instr::ldpi) +
                                cyc(Instr::bsub) + cyc(Instr::gcall) + cyc(Instr::j, 16);
}  // namespace

TEST_CASE("CASE of 13 or more dense values is occ21's jump table") {
  const std::int64_t branch = stl_x + j;  // x := 20 + v, then the branch's closing j
  check({"", kDecls, "a := 3\n", case_of_14(), print("x")}, "23 ",
        below_test + not_taken + above_test + not_taken + table_jump + cyc(Instr::ldc, 23) + branch);
  check({"", kDecls, "a := 13\n", case_of_14(), print("x")}, "33 ",
        below_test + not_taken + above_test + not_taken + table_jump + cyc(Instr::ldc, 33) + branch);
  // above the table: its cj goes straight to the ELSE
  check({"", kDecls, "a := 20\n", case_of_14(), print("x")}, "1 ",
        below_test + not_taken + above_test + taken + cyc(Instr::ldc, 1) + branch);
  // below it: the first cj
  check({"", kDecls, "a := -4\n", case_of_14(), print("x")}, "1 ", below_test + taken + cyc(Instr::ldc, 1) + branch);
  CHECK(table_jump == 21);
}

TEST_CASE("CASE of 13 spread-out values has no table: a binary chop") {
  // 0, 10, ..., 120: 120 apart, more than 3 entries a value; the chop tests the middle (60)
  // first, then 90, then sequential tests among 70, 80, 90 (F6, F7)
  std::string s = "CASE a\n";
  for (int v = 0; v <= 120; v += 10) s += "  " + std::to_string(v) + "\n    x := " + std::to_string(v / 10) + "\n";
  const std::int64_t chop_mid = la + cyc(Instr::ldc, 60) + gt + not_taken;  // 80 > 60: no jump
  const std::int64_t chop_90 = la + cyc(Instr::ldc, 90) + gt + taken;       // 80 <= 90: to the lower half
  const std::int64_t seq_70 = cyc(Instr::ldc, 70) + la + cyc(Instr::diff) + not_taken;
  const std::int64_t seq_80 = cyc(Instr::ldc, 80) + la + cyc(Instr::diff) + taken;
  check({"", kDecls, "a := 80\n", s, print("x")}, "8 ", chop_mid + chop_90 + seq_70 + seq_80 + cyc(Instr::ldc, 8) + stl_x + j);
}
