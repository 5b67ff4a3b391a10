// The memory map's code count of a running occam program (docs/cost-model.md, "The memory
// map"): each statement's code counts the first time it runs on its processor, as the compiled
// program holds it once, however often it runs.
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

std::string loop_of(const std::string& count, const std::string& body) {
  return "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
         "  INT x, y:\n"
         "  SEQ\n"
         "    x, y := 0, 0\n"
         "    SEQ i = 0 FOR " + count + "\n" + body + ":\n";
}

}  // namespace

TEST_CASE("A loop's code counts once, however many times it runs") {
  // 20 and 200 both take one pfix in `ldc n`: the same code
  const std::string body = "      x := x + 1\n";
  const Run few = run_source(loop_of("20", body)), many = run_source(loop_of("200", body));
  REQUIRE((few.ended && many.ended));
  CHECK(few.code_bytes > 0);
  CHECK(few.code_bytes == many.code_bytes);
}

TEST_CASE("A WHILE's code counts once") {
  const auto program = [](int n) {
    return "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
           "  INT x:\n"
           "  SEQ\n"
           "    x := 0\n"
           "    WHILE x < " + std::to_string(n) + "\n"
           "      x := x + 1\n"
           ":\n";
  };
  const Run few = run_source(program(20)), many = run_source(program(200));
  REQUIRE((few.ended && many.ended));
  CHECK(few.code_bytes == many.code_bytes);
}

TEST_CASE("A branch first taken in a later iteration still counts, once") {
  const std::string tenth = "      IF\n        i = 9\n          y := 5\n        TRUE\n          SKIP\n";
  const std::string never = "      IF\n        i = 99\n          y := 5\n        TRUE\n          SKIP\n";
  const Run b = run_source(loop_of("20", tenth)), c = run_source(loop_of("20", never));
  REQUIRE((b.ended && c.ended));
  // y := 5 is `ldc 5; stl y` (2 bytes), counted when it first runs, in the tenth iteration;
  // eqc 99 takes a pfix where eqc 9 does not. (The branch's closing `j` is charged with the IF's
  // test, so it counts only if the branch is taken the first time the IF runs: 1 byte left out
  // here, docs/cost-model.md "The memory map".)
  CHECK(c.code_bytes - 1 + 2 == b.code_bytes);
}

TEST_CASE("A PROC called twice counts its body once") {
  const auto program = [](int calls) {
    std::string s = "PROC inc (INT v)\n  v := v + 1\n:\nPROC main (CHAN OF BYTE keyboard, screen, error)\n  INT x:\n  SEQ\n    x := 0\n";
    for (int i = 0; i < calls; ++i) s += "    inc (x)\n";
    return s + ":\n";
  };
  const Run once = run_source(program(1)), twice = run_source(program(2));
  REQUIRE((once.ended && twice.ended));
  // the second call adds its call site only: `ldlp x; call` and the callee's `ajw -n`... `ret`
  // are the call's (the SDK's Frame), so a call site costs what the first one did, less the body
  CHECK(twice.code_bytes > once.code_bytes);
  CHECK(twice.code_bytes - once.code_bytes < once.code_bytes);
}
