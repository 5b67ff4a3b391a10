// TAN, ATAN2 and POWER run from occam source: library calls whose division (TAN, ATAN2) or NaN
// rule goes through REAL32OP, the compiler library's integer IEEE32OP; the arguments passed as
// occ21 passes them (the last loaded first), the routine's own cycles taken from
// kernels::call_cost (tests/costs/maths_library_tan_power_tests.cpp sums one path of each by
// hand), the values worked out from their known values.
#include <catch2/catch.hpp>

#include "occam_kernels/maths/call_cost.hpp"
#include "program_run.hpp"

using namespace occam2run_test;

namespace {

std::int64_t library(const char* name, double x, double y = 0) {
  const auto c = t800emu::kernels::call_cost(name, x, y);
  REQUIRE(c);
  return static_cast<std::int64_t>(c->cycles);
}

}  // namespace

TEST_CASE("TAN of a REAL32 variable runs from occam like SIN") {
  // REAL32 x, y: x at slot 0 (call_cost's ldl x included), y at 1
  const std::int64_t store = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // tan 0.5 = 0.5463024898, tan 1.2 = 2.5721516221 (N = 1: odd, - XDen / XNum)
  check({"", "REAL32 x, y:\n", "x := 0.5(REAL32)\n", "y := TAN (x)\n", print("INT ROUND (y * 1000000.0(REAL32))")}, "546302 ",
        library("TAN", 0.5) + store);
  check({"", "REAL32 x, y:\n", "x := 1.2(REAL32)\n", "y := TAN (x)\n", print("INT ROUND (y * 1000000.0(REAL32))")}, "2572152 ",
        library("TAN", 1.2f) + store);
}

TEST_CASE("ATAN2 takes U and V, passed last first, in all four quadrants") {
  // REAL32 u, v, y: slots 0, 1, 2; y := ATAN2 (u, v) stores at slot 2
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  struct Case {
    const char* u;
    const char* v;
    double uv, vv;
    const char* printed;  // atan2 (v, u), a millionfold, rounded
  };
  // atan (1/2) = 0.4636476090; pi - atan (1/2) = 2.6779450446; atan (1/2) - pi = -2.6779450446;
  // -atan (1/2)
  for (const Case& c : {Case{"2.0", "1.0", 2.0, 1.0, "463648 "}, Case{"-2.0", "1.0", -2.0, 1.0, "2677945 "},
                        Case{"-2.0", "-1.0", -2.0, -1.0, "-2677945 "}, Case{"2.0", "-1.0", 2.0, -1.0, "-463648 "}}) {
    check({"", "REAL32 u, v, y:\n", std::string("u, v := ") + c.u + "(REAL32), " + c.v + "(REAL32)\n", "y := ATAN2 (u, v)\n",
           print("INT ROUND (y * 1000000.0(REAL32))")},
          c.printed, library("ATAN2", c.uv, c.vv) + store);
  }
}

TEST_CASE("POWER takes Base.r and Expn.r, passed last first") {
  // REAL32 b, e, y: slots 0, 1, 2
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // 2^10 = 1024; 10^0.5 = 3.1622776602; 2^1 = 2 (Expn.r = 1: Base.r)
  check({"", "REAL32 b, e, y:\n", "b, e := 2.0(REAL32), 10.0(REAL32)\n", "y := POWER (b, e)\n", print("INT ROUND y")}, "1024 ",
        library("POWER", 2.0, 10.0) + store);
  check({"", "REAL32 b, e, y:\n", "b, e := 10.0(REAL32), 0.5(REAL32)\n", "y := POWER (b, e)\n",
         print("INT ROUND (y * 1000000.0(REAL32))")},
        "3162278 ", library("POWER", 10.0, 0.5) + store);
  check({"", "REAL32 b, e, y:\n", "b, e := 2.0(REAL32), 1.0(REAL32)\n", "y := POWER (b, e)\n", print("INT ROUND y")}, "2 ",
        library("POWER", 2.0, 1.0) + store);
}

TEST_CASE("DPOWER takes the addresses of Base.r and Expn.r, passed last first") {
  // REAL64 b, e, y: slots 0-1, 2-3, 4-5; `ldlp e; ldlp b` as call_cost passes them
  const std::int64_t store = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  // 2^10 = 1024; 10^0.5 = 3.16227766017; 2^1 = 2 (Expn.r = 1: Base.r)
  check({"", "REAL64 b, e, y:\n", "b, e := 2.0(REAL64), 10.0(REAL64)\n", "y := DPOWER (b, e)\n", print("INT ROUND y")}, "1024 ",
        library("DPOWER", 2.0, 10.0) + store);
  check({"", "REAL64 b, e, y:\n", "b, e := 10.0(REAL64), 0.5(REAL64)\n", "y := DPOWER (b, e)\n",
         print("INT ROUND (y * 1000000.0(REAL64))")},
        "3162278 ", library("DPOWER", 10.0, 0.5) + store);
  check({"", "REAL64 b, e, y:\n", "b, e := 2.0(REAL64), 1.0(REAL64)\n", "y := DPOWER (b, e)\n", print("INT ROUND y")}, "2 ",
        library("DPOWER", 2.0, 1.0) + store);
}
