// The REAL64 routines whose division is REAL64OP (DTAN) run from occam source: values worked out
// by hand (tan 0.5 = 0.54630248984, tan 2 = -2.18503986326), cycles kernels::call_cost (the
// library's own cycles from the argument's load to the result on the FPU stack) plus the store of
// the result, as routine_tests.cpp checks DSIN.
#include <catch2/catch.hpp>

#include "occam_kernels/maths/call_cost.hpp"
#include "program_run.hpp"

using namespace occam2run_test;

namespace {

std::int64_t library(const char* name, double arg) {
  const auto c = t800emu::kernels::call_cost(name, arg);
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
