// The REAL64 routines of this branch (DTAN, DATAN, DATAN2, their divisions REAL64OP) run from
// occam source: values worked out by hand (tan 0.5 = 0.54630248984, tan 2 = -2.18503986326,
// atan 0.5 = 0.46364760900, DATAN2 (-1, 1) = atan2 (1, -1) = 3 pi / 4 = 2.35619449019), cycles kernels::call_cost (the
// library's own cycles from the argument's load to the result on the FPU stack) plus the store of
// the result, as routine_tests.cpp checks DSIN.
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

TEST_CASE("DTAN of a REAL64 variable passes its address like DSIN and costs the library call") {
  // REAL64 x, y: x at slots 0 and 1 (call_cost's ldlp x included), y at 2
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", "REAL64 x, y:\n", "x := 0.5(REAL64)\n", "y := DTAN (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "546302 ",
        library("DTAN", 0.5) + store);
  // |X| > pi/4: N = 1, odd, so -XDen / XNum
  check({"", "REAL64 x, y:\n", "x := 2.0(REAL64)\n", "y := DTAN (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "-2185040 ",
        library("DTAN", 2.0) + store);
}

TEST_CASE("DATAN of a REAL64 variable and DATAN2 of two pass their addresses, the last first") {
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", "REAL64 x, y:\n", "x := 0.5(REAL64)\n", "y := DATAN (x)\n", print("INT ROUND (y * 1000000.0(REAL64))")}, "463648 ",
        library("DATAN", 0.5) + store);
  // REAL64 u, v, y: slots 0-1, 2-3, 4-5; `ldlp v; ldlp u` as call_cost passes them
  const std::int64_t store64 = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", "REAL64 u, v, y:\n", "u, v := -1.0(REAL64), 1.0(REAL64)\n", "y := DATAN2 (u, v)\n",
         print("INT ROUND (y * 1000000.0(REAL64))")},
        "2356194 ", library("DATAN2", -1.0, 1.0) + store64);
}
