// REAL32 and REAL64 expressions and conversions run from occam source: values worked out by
// hand (printed a thousandfold, rounded to an INT), cycles summed from docs/cost-model.md rules
// 1-16 (costed.hpp) and "occam 2 programs" (Conversions).
#include <bit>

#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// ldc #40; ldpi: a constant's address in the constant table (rule 2: one pfix)
const std::int64_t constant_address = cyc(Instr::ldc, 0x40) + cyc(Instr::ldpi);
// ldc n; fpentry; op (rule 14)
std::int64_t selector(Instr op) { return static_cast<std::int64_t>(t800emu::t800::selector_cost(op).cycles()); }

}  // namespace

TEST_CASE("REAL32 + - * / of two variables are the fused or plain FPU operations and a checked store") {
  // REAL32 x, y, z: slots 0, 1, 2
  const std::string decls = "REAL32 x, y, z:\n";
  const std::string setup = "x := 1.5(REAL32)\ny := 2.5(REAL32)\n";
  const std::string shown = print("INT ROUND (z * 1000.0(REAL32))");
  const std::int64_t lx = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn), ly = cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlsn);
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  check({"", decls, setup, "z := x + y\n", shown}, "4000 ", lx + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnladdsn) + store);
  check({"", decls, setup, "z := x - y\n", shown}, "-1000 ", lx + ly + cyc(Instr::fpsub) + store);
  check({"", decls, setup, "z := x * y\n", shown}, "3750 ", lx + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlmulsn) + store);
  check({"", decls, setup, "z := x / y\n", shown}, "600 ", lx + ly + cyc(Instr::fpdivsn) + store);
  // (x + y) * (x - y): both on the stack, 2 registers each, no spill; the plain fpmul
  check({"", decls, setup, "z := (x + y) * (x - y)\n", shown}, "-4000 ",
        lx + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnladdsn) + lx + ly + cyc(Instr::fpsub) + cyc(Instr::fpmulsn) + store);
  // docs/cost-model.md worked example: a := (b * c) + d is 35; here x + y is 20
  CHECK(lx + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnladdsn) + store == 20);
}

TEST_CASE("REAL32 with constants uses the constant table and x times or divided by 2.0 a selector op") {
  const std::string decls = "REAL32 x, y, z:\n";
  const std::string setup = "x := 1.5(REAL32)\n";
  const std::string shown = print("INT ROUND (z * 1000.0(REAL32))");
  const std::int64_t lx = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn);
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  check({"", decls, setup, "z := x + 0.25(REAL32)\n", shown}, "1750 ", lx + constant_address + cyc(Instr::fpldnladdsn) + store);
  check({"", decls, setup, "z := 3.0(REAL32) - x\n", shown}, "1500 ",
        constant_address + cyc(Instr::fpldnlsn) + lx + cyc(Instr::fpsub) + store);
  // rule 4a: fpumulby2 (#12) and fpudivby2 (#11), each selector code with one pfix on its ldc
  check({"", decls, setup, "z := x * 2.0(REAL32)\n", shown}, "3000 ", lx + selector(Instr::fpumulby2) + store);
  check({"", decls, setup, "z := 2.0(REAL32) * x\n", shown}, "3000 ", lx + selector(Instr::fpumulby2) + store);
  check({"", decls, setup, "z := x / 2.0(REAL32)\n", shown}, "750 ", lx + selector(Instr::fpudivby2) + store);
  CHECK(selector(Instr::fpumulby2) == 1 + 1 + 2 + 6);
  // rule 12: no negate, 0 - x
  check({"", decls, setup, "z := -x\n", shown}, "-1500 ", cyc(Instr::fpldzerosn) + lx + cyc(Instr::fpsub) + store);
  // rule 10: a folded constant's bits through the integer registers
  check({"", decls, "", "z := 2.5(REAL32)\n", shown}, "2500 ", cyc(Instr::ldc, std::bit_cast<std::int32_t>(2.5F)) + cyc(Instr::stl, 2));
  check_value({"", decls, setup, "z := x\n", shown}, "1500 ");
}

// docs/cost-model.md rule 11 (and Real::operator= of costed.hpp): x := y, both variables, is
// `ldl y; stl x` per word, 3 for REAL32 and 6 for REAL64 (not through the FPU, `ldlp y; fpldnl;
// ldlp x; fpstnl; fpchkerr`, 10 and 12, as the interpreter first charged it).
TEST_CASE("REAL32 copy of a variable is ldl, stl") {
  check_cycles({"", "REAL32 x, y, z:\n", "x := 1.5(REAL32)\n", "z := x\n", ""}, cyc(Instr::ldl, 0) + cyc(Instr::stl, 2));
}
TEST_CASE("REAL64 copy of a variable is ldl, stl for each word") {
  check_cycles({"", "REAL64 x, y, z:\n", "x := 1.5(REAL64)\n", "z := x\n", ""},
               cyc(Instr::ldl, 0) + cyc(Instr::stl, 4) + cyc(Instr::ldl, 1) + cyc(Instr::stl, 5));
}

TEST_CASE("REAL64 + - * / and x times 2.0 and unary minus are the db operations") {
  // REAL64 x, y, z: slots 0, 2, 4
  const std::string decls = "REAL64 x, y, z:\n";
  const std::string setup = "x := 1.5(REAL64)\ny := 2.5(REAL64)\n";
  const std::string shown = print("INT ROUND (z * 1000.0(REAL64))");
  const std::int64_t lx = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnldb), ly = cyc(Instr::ldlp, 2) + cyc(Instr::fpldnldb);
  const std::int64_t store = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", decls, setup, "z := x + y\n", shown}, "4000 ", lx + cyc(Instr::ldlp, 2) + cyc(Instr::fpldnladddb) + store);
  check({"", decls, setup, "z := x - y\n", shown}, "-1000 ", lx + ly + cyc(Instr::fpsub) + store);
  check({"", decls, setup, "z := x * y\n", shown}, "3750 ", lx + cyc(Instr::ldlp, 2) + cyc(Instr::fpldnlmuldb) + store);
  check({"", decls, setup, "z := x / y\n", shown}, "600 ", lx + ly + cyc(Instr::fpdivdb) + store);
  check({"", decls, setup, "z := x * 2.0(REAL64)\n", shown}, "3000 ", lx + selector(Instr::fpumulby2) + store);
  check({"", decls, setup, "z := -x\n", shown}, "-1500 ", cyc(Instr::fpldzerodb) + lx + cyc(Instr::fpsub) + store);
  check({"", decls, setup, "z := x + 0.25(REAL64)\n", shown}, "1750 ", lx + constant_address + cyc(Instr::fpldnladddb) + store);
  check_value({"", decls, setup, "z := x\n", shown}, "1500 ");
}

TEST_CASE("REAL32 comparison in an IF is fpgt before the cj") {
  // REAL32 x, y: INT n: slots 0, 1, 2
  const std::string body = "IF\n  x > y\n    n := 1\n  TRUE\n    n := 2\n";
  const std::int64_t test = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlsn) + cyc(Instr::fpgt);
  check({"", "REAL32 x, y:\nINT n:\n", "x := 1.5(REAL32)\ny := 2.5(REAL32)\n", body, print("n")}, "2 ",
        test + cyc(Instr::cj_taken) + cyc(Instr::ldc, 2) + cyc(Instr::stl, 2) + cyc(Instr::j));
  check({"", "REAL32 x, y:\nINT n:\n", "x := 3.5(REAL32)\ny := 2.5(REAL32)\n", body, print("n")}, "1 ",
        test + cyc(Instr::cj_not_taken) + cyc(Instr::ldc, 1) + cyc(Instr::stl, 2) + cyc(Instr::j));
}

TEST_CASE("Conversions REAL32 ROUND n and INT TRUNC and INT ROUND and REAL64 of REAL32 and back") {
  // REAL32 r: REAL64 d: INT n: slots 0, 1-2, 3; a conversion's temporary at 4, the next free slot
  const std::string decls = "REAL32 r:\nREAL64 d:\nINT n:\n";
  const std::int64_t lr = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn), ld = cyc(Instr::ldlp, 1) + cyc(Instr::fpldnldb);
  const std::int64_t store_r = cyc(Instr::ldlp, 0) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  const std::int64_t store_d = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  // REAL to INT: fprtoi32 (after fpint for TRUNC), then through the temporary: ldlp t; fpstnli32; ldl t
  const std::int64_t to_int = cyc(Instr::fprtoi32) + cyc(Instr::ldlp, 4) + cyc(Instr::fpstnli32) + cyc(Instr::ldl, 4) + cyc(Instr::stl, 3);
  // INT to REAL: ldlp n; fpi32tor32 (rule 15)
  check({"", decls, "n := 7\n", "r := REAL32 ROUND n\n", print("INT ROUND (r * 10.0(REAL32))")}, "70 ",
        cyc(Instr::ldlp, 3) + cyc(Instr::fpi32tor32) + store_r);
  check({"", decls, "r := 2.7(REAL32)\n", "n := INT TRUNC r\n", print("n")}, "2 ", lr + cyc(Instr::fpint) + to_int);
  check({"", decls, "r := -2.7(REAL32)\n", "n := INT TRUNC r\n", print("n")}, "-2 ", lr + cyc(Instr::fpint) + to_int);
  check({"", decls, "r := 2.7(REAL32)\n", "n := INT ROUND r\n", print("n")}, "3 ", lr + to_int);
  check({"", decls, "r := 2.5(REAL32)\n", "n := INT ROUND r\n", print("n")}, "2 ", lr + to_int);  // to the even neighbour
  // the selector ops fpur32tor64 (#7) and fpur64tor32 (#8)
  check({"", decls, "r := 2.5(REAL32)\n", "d := REAL64 r\n", print("INT ROUND (d * 10.0(REAL64))")}, "25 ",
        lr + selector(Instr::fpur32tor64) + store_d);
  check({"", decls, "d := 1.25(REAL64)\n", "r := REAL32 ROUND d\n", print("INT ROUND (r * 100.0(REAL32))")}, "125 ",
        ld + selector(Instr::fpur64tor32) + store_r);
}

TEST_CASE("SQRT and DSQRT are the FPU's square-root sequence, 2 steps for REAL32 and 5 for REAL64") {
  // z := SQRT (x): x pushed, fpusqrtfirst, fpusqrtstep (2 or 5), fpusqrtlast, each `ldc n;
  // fpentry; op` (t800-timing.md §4), then the checked store. sqrt 2.25 = 1.5, exactly.
  const std::int64_t steps32 = selector(Instr::fpusqrtfirst) + 2 * selector(Instr::fpusqrtstep) + selector(Instr::fpusqrtlast);
  const std::int64_t steps64 = selector(Instr::fpusqrtfirst) + 5 * selector(Instr::fpusqrtstep) + selector(Instr::fpusqrtlast);
  check({"", "REAL32 x, y, z:\n", "x := 2.25(REAL32)\n", "z := SQRT (x)\n", print("INT ROUND (z * 1000.0(REAL32))")}, "1500 ",
        cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + steps32 + cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr));
  // REAL64 x, y, z: slots 0, 2, 4
  check({"", "REAL64 x, y, z:\n", "x := 2.25(REAL64)\n", "z := DSQRT (x)\n", print("INT ROUND (z * 1000.0(REAL64))")}, "1500 ",
        cyc(Instr::ldlp, 0) + cyc(Instr::fpldnldb) + steps64 + cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr));
}

TEST_CASE("REAL REM is fpremfirst, and an fpremstep for each 32 more bits of the quotient") {
  // IEEE 754's remainder: x - n*y with n = x/y to the nearest integer (occ21-asm: fpremfirst;
  // eqc 0; fpchkerr; cj done; loop: fpremstep; cj loop)
  const std::string decls = "REAL32 x, y, z:\n";
  const std::string shown = print("INT ROUND (z * 1000.0(REAL32))");
  const std::int64_t lx = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn), ly = cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlsn);
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  const std::int64_t first = cyc(Instr::fpremfirst) + cyc(Instr::eqc, 0) + cyc(Instr::fpchkerr);
  // 5.5 / 2.0 = 2.75, n = 3: -0.5. Exponents 2 and 1: fpremfirst alone
  check({"", decls, "x, y := 5.5(REAL32), 2.0(REAL32)\n", "z := x \\ y\n", shown}, "-500 ",
        lx + ly + first + cyc(Instr::cj_taken) + store);
  // 1.0E30 REM 7.0: the REAL32 nearest 1.0E30 is 1000000015047466219876688855040, which is 1
  // more than a multiple of 7 (long division); exponents 99 and 2, a difference of 97: 3 steps
  const std::int64_t steps = 3 * cyc(Instr::fpremstep) + 2 * cyc(Instr::cj_taken) + cyc(Instr::cj_not_taken);
  check({"", decls, "x, y := 1.0E30(REAL32), 7.0(REAL32)\n", "z := x \\ y\n", shown}, "1000 ",
        lx + ly + first + cyc(Instr::cj_not_taken) + steps + store);
  CHECK(cyc(Instr::fpremfirst) == 37);  // t800-timing.md §4: 36 typ + pfix
}

TEST_CASE("REAL64 REM rounds the quotient half to even") {
  // 7.0 / 2.0 = 3.5, n = 4 (even): 7 - 8 = -1
  const std::string decls = "REAL64 x, y, z:\n";  // slots 0-1, 2-3, 4-5
  const std::int64_t lx = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnldb), ly = cyc(Instr::ldlp, 2) + cyc(Instr::fpldnldb);
  const std::int64_t store = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", decls, "x, y := 7.0(REAL64), 2.0(REAL64)\n", "z := x \\ y\n", print("INT ROUND z")}, "-1 ",
        lx + ly + cyc(Instr::fpremfirst) + cyc(Instr::eqc, 0) + cyc(Instr::fpchkerr) + cyc(Instr::cj_taken) + store);
}
