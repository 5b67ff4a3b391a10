// COPYSIGN, LOGB, NEXTAFTER, SCALEB and their D twins run from occam source: library calls
// (occ21 compiles none inline), their arguments passed as occ21-asm shows for a two-argument
// FUNCTION (the last loaded first: `ldl z; ldl x; call`), the routine's own cycles taken from
// kernels::call_cost (tests/costs/ieee_recommended_tests.cpp sums those by hand).
#include <catch2/catch.hpp>

#include "occam_kernels/maths/call_cost.hpp"
#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// call_cost's cycles: from its first argument load (X at slot 0, the second at the next slot,
// as `REAL32 x, z, y:` places x and z) to the result on the FPU stack.
std::int64_t library(const char* name, double x, double y = 0) {
  const auto c = t800emu::kernels::call_cost(name, x, y);
  REQUIRE(c);
  return static_cast<std::int64_t>(c->cycles);
}

}  // namespace

TEST_CASE("COPYSIGN, NEXTAFTER and SCALEB take two arguments, passed last first") {
  // REAL32 x, z, y: slots 0, 1, 2; y := F (x, z) stores at slot 2
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  const std::string decls = "REAL32 x, z, y:\n";
  check({"", decls, "x, z := 1.5(REAL32), -2.0(REAL32)\n", "y := COPYSIGN (x, z)\n", print("INT ROUND (y * 10.0(REAL32))")}, "-15 ",
        library("COPYSIGN", 1.5, -2.0) + store);
  // the next REAL32 above 1.0 is 1 + 2^-23: (y - 1) * 2^23 = 1
  check({"", decls, "x, z := 1.0(REAL32), 2.0(REAL32)\n", "y := NEXTAFTER (x, z)\n",
         print("INT ROUND ((y - 1.0(REAL32)) * 8388608.0(REAL32))")},
        "1 ", library("NEXTAFTER", 1.0, 2.0) + store);
  // SCALEB (X, n): REAL32 x, y and INT n at slots 0, 1, 2: `ldl n; ldl x`, as call_cost places
  // them; 1.5 * 2^10 = 1536
  check({"", "REAL32 x, y:\nINT n:\n", "x, n := 1.5(REAL32), 10\n", "y := SCALEB (x, n)\n", print("INT ROUND y")}, "1536 ",
        library("SCALEB", 1.5, 10) + cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr) - cyc(Instr::ldl, 1) +
            cyc(Instr::ldl, 2));
}

TEST_CASE("LOGB and the REAL64 twins run like the one-argument routines") {
  const std::int64_t store = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // logb 1000 = 9 (2^9 = 512 <= 1000 < 1024)
  check({"", "REAL32 x, y:\n", "x := 1000.0(REAL32)\n", "y := LOGB (x)\n", print("INT ROUND y")}, "9 ", library("LOGB", 1000.0) + store);
  // REAL64 x, z, y: slots 0-1, 2-3, 4-5; the addresses passed: `ldlp z; ldlp x`
  const std::int64_t store64 = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  check({"", "REAL64 x, z, y:\n", "x, z := 2.5(REAL64), -1.0(REAL64)\n", "y := DCOPYSIGN (x, z)\n", print("INT ROUND (y * 10.0(REAL64))")},
        "-25 ", library("DCOPYSIGN", 2.5, -1.0) + store64);
  // the next REAL64 below 1.0 is 1 - 2^-53: (1 - y) * 2^53 = 1
  check({"", "REAL64 x, z, y:\n", "x, z := 1.0(REAL64), 0.0(REAL64)\n", "y := DNEXTAFTER (x, z)\n",
         print("INT ROUND ((1.0(REAL64) - y) * 9007199254740992.0(REAL64))")},
        "1 ", library("DNEXTAFTER", 1.0, 0.0) + store64);
  // dlogb 0.001 = -10 (2^-10 = 0.000977 <= 0.001)
  check({"", "REAL64 x, y:\n", "x := 0.001(REAL64)\n", "y := DLOGB (x)\n", print("INT ROUND y")}, "-10 ",
        library("DLOGB", 0.001) + cyc(Instr::ldlp, 2) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr));
}

TEST_CASE("a two-argument routine's expression arguments go through temporaries of their own") {
  // COPYSIGN (x + x, z - x): x + x to t (slot 3), z - x to t + 1, then ldl t + 1; ldl t
  const std::int64_t add = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 0) + cyc(Instr::fpldnladdsn);
  const std::int64_t sub = cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + cyc(Instr::fpsub);
  const std::int64_t to_temps = 2 * (cyc(Instr::ldlp, 3) + cyc(Instr::fpstnlsn));
  const std::int64_t store = cyc(Instr::ldlp, 2) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  // 1.5 + 1.5 = 3, with the sign of 1 - 1.5: -3
  check({"", "REAL32 x, z, y:\n", "x, z := 1.5(REAL32), 1.0(REAL32)\n", "y := COPYSIGN (x + x, z - x)\n", print("INT ROUND y")}, "-3 ",
        add + sub + to_temps + library("COPYSIGN", 3.0, -0.5) + store);
}
