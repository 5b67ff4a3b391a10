// PROC and FUNCTION calls and the maths library's routines (SIN, COS, DSIN, ATAN, EXP, ALOG, ...,
// DASIN, DACOS, DEXP ... DTANH) run from occam source: values
// worked out by hand (the sines from their known values), cycles summed from docs/cost-model.md
// "occam 2 programs" (PROC and FUNCTION calls) and, for the library, kernels::call_cost (the
// library's own cycles from the argument's load to the result on the FPU stack) plus the
// argument passing and the store of the result.
#include <catch2/catch.hpp>

#include "occam_kernels/maths/call_cost.hpp"
#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// A PROC defined in the same file: call with one pfix (kProcCallOffset #40).
const std::int64_t call = cyc(Instr::call, 0x40), ret = cyc(Instr::ret);

std::int64_t library(const char* name, double arg) {
  const auto c = t800emu::kernels::call_cost(name, arg);
  REQUIRE(c);
  return static_cast<std::int64_t>(c->cycles);
}

}  // namespace

TEST_CASE("PROC call passes a reference parameter by address and a VAL INT by value") {
  // add.to has no locals: frame 0 words, so ajw -1 and its parameters at slots 1 (acc, a
  // pointer) and 2 (n), above the return address
  const std::string top = "PROC add.to (INT acc, VAL INT n)\n  acc := acc + n\n:\n";
  const std::int64_t args = cyc(Instr::ldlp, 0) + cyc(Instr::ldl, 1);  // ldlp x; ldl a
  const std::int64_t body = cyc(Instr::ldl, 1) + cyc(Instr::ldnl, 0) + cyc(Instr::ldl, 2) + cyc(Instr::add) +  // acc + n
                            cyc(Instr::ldl, 1) + cyc(Instr::stnl, 0);                                     // acc :=
  check({top, "INT x, a:\n", "x, a := 5, 3\n", "add.to (x, a)\n", print("x")}, "8 ",
        args + call + cyc(Instr::ajw, -1) + body + cyc(Instr::ajw, 1) + ret);
  CHECK(cyc(Instr::ajw, -1) == 2);  // one nfix
}

TEST_CASE("PROC call stores a fourth parameter into the new frame") {
  // the first three arguments in the registers, the fourth stored below the caller's Wptr
  // (stl -1: one nfix); sum4's parameters at slots 1 to 4
  const std::string top = "PROC sum4 (INT r, VAL INT p, q, s)\n  r := (p + q) + s\n:\n";
  const std::int64_t la = cyc(Instr::ldl, 1);
  const std::int64_t args = cyc(Instr::ldlp, 0) + la + la + la + cyc(Instr::stl, -1);
  const std::int64_t body = cyc(Instr::ldl, 2) + cyc(Instr::ldl, 3) + cyc(Instr::add) + cyc(Instr::ldl, 4) + cyc(Instr::add) +
                            cyc(Instr::ldl, 1) + cyc(Instr::stnl, 0);
  check({top, "INT x, a:\n", "a := 3\n", "sum4 (x, a, a, a)\n", print("x")}, "9 ",
        args + call + cyc(Instr::ajw, -1) + body + cyc(Instr::ajw, 1) + ret);
}

TEST_CASE("FUNCTION with VALOF runs its body in its own frame and leaves its RESULT in A") {
  // sq's local r at slot 0, so its frame is 1 word: ajw -2, n at slot 2
  const std::string top = "INT FUNCTION sq (VAL INT n)\n  INT r:\n  VALOF\n    r := n * n\n    RESULT r\n:\n";
  const std::int64_t body = cyc(Instr::ldl, 2) + cyc(Instr::ldl, 2) + cyc(Instr::mul) + cyc(Instr::stl, 0);
  check({top, "INT x, a:\n", "a := 7\n", "x := sq (a)\n", print("x")}, "49 ",
        cyc(Instr::ldl, 1) + call + cyc(Instr::ajw, -2) + body + cyc(Instr::ldl, 0) + cyc(Instr::ajw, 2) + ret + cyc(Instr::stl, 0));
}

TEST_CASE("SIN of a REAL32 variable costs the library call and the store of its result") {
  // REAL32 x, y: x at slot 0, as kernels::call_cost places its argument (its `ldl x` included)
  const std::int64_t store = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // sin 0.5 = 0.4794255386: a millionfold, rounded, 479426
  check({"", "REAL32 x, y:\n", "x := 0.5(REAL32)\n", "y := SIN (x)\n", print("INT ROUND (y * 1000000.0(REAL32))")}, "479426 ",
        library("SIN", 0.5) + store);
  // cos 0.5 = 0.8775825619
  check({"", "REAL32 x, y:\n", "x := 0.5(REAL32)\n", "y := COS (x)\n", print("INT ROUND (y * 1000000.0(REAL32))")}, "877583 ",
        library("COS", 0.5) + store);
}

TEST_CASE("ATAN, EXP, ALOG and the other REAL32 library routines run from occam like SIN") {
  // REAL32 x, y as for SIN: call_cost's cycles (its `ldl x` included) and the store of y
  const std::int64_t store = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  struct Case {
    const char* name;
    const char* arg;
    double x;
    const char* printed;  // a millionfold, rounded, from the known values
  };
  // atan 0.5 = 0.4636476090, exp 1 = 2.7182818285, ln 2 = 0.6931471806, log10 2 = 0.3010299957,
  // asin 0.5 = pi/6 = 0.5235987756, acos 0.5 = pi/3 = 1.0471975512, sinh 0.5 = 0.5210953055,
  // cosh 0.5 = 1.1276259652, tanh 0.5 = 0.4621171573
  for (const Case& c : {Case{"ATAN", "0.5", 0.5, "463648 "}, Case{"EXP", "1.0", 1.0, "2718282 "},
                        Case{"ALOG", "2.0", 2.0, "693147 "}, Case{"ALOG10", "2.0", 2.0, "301030 "},
                        Case{"ASIN", "0.5", 0.5, "523599 "}, Case{"ACOS", "0.5", 0.5, "1047198 "},
                        Case{"SINH", "0.5", 0.5, "521095 "}, Case{"COSH", "0.5", 0.5, "1127626 "},
                        Case{"TANH", "0.5", 0.5, "462117 "}}) {
    check({"", "REAL32 x, y:\n", std::string("x := ") + c.arg + "(REAL32)\n", std::string("y := ") + c.name + " (x)\n",
           print("INT ROUND (y * 1000000.0(REAL32))")},
          c.printed, library(c.name, c.x) + store);
  }
}

TEST_CASE("COS of a REAL32 expression passes it through a temporary") {
  // x + x, then ldlp t; fpstnlsn; ldl t (t = 2, the next free slot) in place of call_cost's ldl x
  const std::int64_t sum = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 0) + cyc(Instr::fpldnladdsn);
  const std::int64_t through = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::ldl, 2);
  const std::int64_t store = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // cos 1 = 0.5403023059
  check({"", "REAL32 x, y:\n", "x := 0.5(REAL32)\n", "y := COS (x + x)\n", print("INT ROUND (y * 1000000.0(REAL32))")}, "540302 ",
        sum + through + library("COS", 1.0) - cyc(Instr::ldl, 0) + store);
}

TEST_CASE("DSIN of a REAL64 variable passes its address and costs the library call") {
  // REAL64 x, y: x at slots 0 and 1 (call_cost's ldlp x included), y at 2
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  // sin 0.85 = 0.7512804051
  check({"", "REAL64 x, y:\n", "x := 0.85(REAL64)\n", "y := DSIN (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "751280 ",
        library("DSIN", 0.85) + store);
}

TEST_CASE("DASIN and DACOS of a REAL64 variable pass its address like DSIN") {
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  // asin 0.3 = 0.3046926540, acos 0.3 = 1.2661036728
  check({"", "REAL64 x, y:\n", "x := 0.3(REAL64)\n", "y := DASIN (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "304693 ",
        library("DASIN", 0.3) + store);
  check({"", "REAL64 x, y:\n", "x := 0.3(REAL64)\n", "y := DACOS (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "1266104 ",
        library("DACOS", 0.3) + store);
}

TEST_CASE("DEXP, DALOG, DALOG10, DSINH, DCOSH and DTANH of a REAL64 variable pass its address like DSIN") {
  struct Case {
    const char* name;
    const char* arg;
    double x;
    const char* printed;
  };
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  // e = 2.7182818285, ln 2 = 0.6931471806, log10 2 = 0.3010299957, sinh 0.5 = 0.5210953055,
  // cosh 0.5 = 1.1276259652, tanh 0.5 = 0.4621171573; e^-3 = 0.0497870684, sinh 3 = 10.0178749274
  for (const Case& c : {Case{"DEXP", "1.0", 1.0, "2718282 "}, Case{"DALOG", "2.0", 2.0, "693147 "},
                        Case{"DALOG10", "2.0", 2.0, "301030 "}, Case{"DSINH", "0.5", 0.5, "521095 "},
                        Case{"DCOSH", "0.5", 0.5, "1127626 "}, Case{"DTANH", "0.5", 0.5, "462117 "},
                        Case{"DEXP", "-3.0", -3.0, "49787 "}, Case{"DSINH", "3.0", 3.0, "10017875 "}}) {
    check({"", "REAL64 x, y:\n", std::string("x := ") + c.arg + "(REAL64)\n", std::string("y := ") + c.name + " (x)\n",
           print("INT ROUND (y * 1000000.0(REAL64))")},
          c.printed, library(c.name, c.x) + store);
  }
}

// A VAL of a constant at the top level is a constant in the code (docs/cost-model.md "occam 2
// programs"); declaring one is no code, so two programs that differ only by an unused `VAL INT
// n IS 1000:` take the same cycles. (The interpreter once charged its `ldc 1000`, 3 cycles.)
TEST_CASE("A top-level VAL of a constant costs nothing") {
  const std::string main = "PROC main (CHAN OF BYTE keyboard, screen, error)\n  SKIP\n:\n";
  const Run with = run_source("VAL INT n IS 1000:\n" + main);
  const Run without = run_source(main);
  REQUIRE(with.ended);
  REQUIRE(without.ended);
  CHECK(with.busy_cycles == without.busy_cycles);
}
