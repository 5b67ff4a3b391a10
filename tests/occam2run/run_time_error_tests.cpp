// occam's run-time errors stop the processor (HALT mode) at the statement that raises them,
// reported as "t.occ:LINE:COLUMN: run-time error: WHAT" (docs/occam.md, "Running"). Each
// program is written out whole so that its lines can be counted.
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

constexpr const char* kMain = "PROC main (CHAN OF BYTE keyboard, screen, error)\n";  // line 1

void check_failure(const std::string& body, const std::string& failure) {
  check_failure_of(std::string(kMain) + body + ":\n", failure);
}

}  // namespace

TEST_CASE("Run-time error: a subscript out of range stops at its statement") {
  check_failure("  [4]INT v:\n"   // 2
                "  INT i:\n"      // 3
                "  SEQ\n"         // 4
                "    i := 4\n"    // 5
                "    v[i] := 1\n",  // 6
                "t.occ:6:5: run-time error: subscript out of range");
  check_failure("  [4]INT v:\n"
                "  INT i, x:\n"
                "  SEQ\n"
                "    i := -1\n"
                "    x := v[i]\n",
                "t.occ:6:5: run-time error: subscript out of range");
}

TEST_CASE("Run-time error: INT + - * overflow and division by zero") {
  check_failure("  INT x:\n"                  // 2
                "  SEQ\n"                     // 3
                "    x := MOSTPOS INT\n"      // 4
                "    x := x + 1\n",           // 5
                "t.occ:5:5: run-time error: INT arithmetic overflow");
  check_failure("  INT x:\n"
                "  SEQ\n"
                "    x := MOSTNEG INT\n"
                "    x := x - 1\n",
                "t.occ:5:5: run-time error: INT arithmetic overflow");
  check_failure("  INT x:\n"
                "  SEQ\n"
                "    x := 65536\n"
                "    x := x * x\n",  // 2^32
                "t.occ:5:5: run-time error: INT arithmetic overflow");
  check_failure("  INT x, y:\n"
                "  SEQ\n"
                "    x, y := 1, 0\n"
                "    x := x / y\n",
                "t.occ:5:5: run-time error: division by zero");
}

TEST_CASE("Run-time error: PLUS does not overflow but a later + does") {
  // tests/occam2/run/overflow.occ's program, its lines counted here
  check_failure("  INT x:\n"                 // 2
                "  SEQ\n"                    // 3
                "    x := MOSTPOS INT\n"     // 4
                "    x := x PLUS 1\n"        // 5: MOSTNEG INT
                "    x := x - 1\n",          // 6
                "t.occ:6:5: run-time error: INT arithmetic overflow");
}

TEST_CASE("Run-time error: BYTE arithmetic out of range") {
  check_failure("  BYTE b, c:\n"          // 2
                "  SEQ\n"                 // 3
                "    b := 200\n"          // 4
                "    c := b + b\n",       // 5
                "t.occ:5:5: run-time error: BYTE arithmetic out of range");
}

TEST_CASE("Run-time error: STOP") {
  check_failure("  SEQ\n"        // 2
                "    SKIP\n"     // 3
                "    STOP\n",    // 4
                "t.occ:4:5: run-time error: STOP");
}

TEST_CASE("Run-time error: IF with no TRUE condition stops at the IF") {
  check_failure("  INT x:\n"         // 2
                "  SEQ\n"            // 3
                "    x := 3\n"       // 4
                "    IF\n"           // 5
                "      x = 1\n"      // 6
                "        SKIP\n"     // 7
                "      x = 2\n"      // 8
                "        SKIP\n",    // 9
                "t.occ:5:5: run-time error: IF: no condition is TRUE");
}

TEST_CASE("Run-time error: CASE with no matching selection and no ELSE stops at the CASE") {
  check_failure("  INT x:\n"         // 2
                "  SEQ\n"            // 3
                "    x := 3\n"       // 4
                "    CASE x\n"       // 5
                "      1\n"          // 6
                "        SKIP\n"     // 7
                "      2\n"          // 8
                "        SKIP\n",    // 9
                "t.occ:5:5: run-time error: CASE: no selection matches and no ELSE");
}

TEST_CASE("Run-time error: in a called PROC and in a PAR branch, at the statement there") {
  const Run r = run_source(
      "PROC at (VAL INT i, INT x)\n"         // 1
      "  [4]INT v:\n"                        // 2
      "  x := v[i]\n"                        // 3
      ":\n"                                  // 4
      "PROC main (CHAN OF BYTE keyboard, screen, error)\n"  // 5
      "  INT x:\n"                           // 6
      "  at (5, x)\n"                        // 7
      ":\n");
  CHECK_FALSE(r.ended);
  CHECK(r.failure == "t.occ:3:3: run-time error: subscript out of range");
  check_failure("  INT x, y:\n"          // 2
                "  PAR\n"                // 3
                "    x := 1\n"           // 4
                "    SEQ\n"              // 5
                "      y := MOSTNEG INT\n"  // 6
                "      y := y - 1\n",    // 7
                "t.occ:7:7: run-time error: INT arithmetic overflow");
}

TEST_CASE("Run-time error: REAL division by zero, overflow and an invalid operation, at the statement") {
  // the FPU's error flag, set by an infinity or NaN made from finite operands; the store's
  // fpchkerr stops the processor
  check_failure("  REAL32 x, y:\n"  // 2
                "  SEQ\n"           // 3
                "    x, y := 1.0(REAL32), 0.0(REAL32)\n"
                "    x := x / y\n",  // 5
                "t.occ:5:5: run-time error: REAL division by zero");
  check_failure("  REAL32 x, y:\n"
                "  SEQ\n"
                "    x, y := 1.0(REAL32), 0.0(REAL32)\n"
                "    x := x \\ y\n",
                "t.occ:5:5: run-time error: REAL division by zero");
  check_failure("  REAL32 x:\n"
                "  SEQ\n"
                "    x := 3.0E38(REAL32)\n"
                "    x := x * x\n",
                "t.occ:5:5: run-time error: REAL arithmetic overflow");
  check_failure("  REAL64 x, y:\n"
                "  SEQ\n"
                "    x, y := 0.0(REAL64), 0.0(REAL64)\n"
                "    x := (x - y) / y\n",
                "t.occ:5:5: run-time error: REAL division by zero");
}
