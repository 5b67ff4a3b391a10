// Whose fault a failure in a process is (sim/process_error.hpp): a broken invariant of the
// emulator (sim::InvariantError, or any std::logic_error) is internal; a program breaking an
// occam rule (occam::UsageError) or failing in its own way (a runtime_error) is not. The
// ProcessError keeps the exception itself.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "emulator/occam/usage_error.hpp"
#include "emulator/sim/invariant_error.hpp"
#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::Channel;
using t800emu::occam::UsageError;
using t800emu::sim::InvariantError;
using t800emu::sim::Kernel;
using t800emu::sim::ProcessError;
using t800emu::sim::Task;
using t800emu::t800::Clock;
using t800emu::t800::Processor;

namespace {

Task break_invariant(Kernel& k) {
  co_await k.delay(Duration::us(1));
  throw InvariantError("a wire carries two packets at once");
}

// Runs k to its failure and returns the ProcessError (REQUIREs one).
ProcessError failure_of(Kernel& k) {
  try {
    k.run();
  } catch (const ProcessError& e) {
    return e;
  }
  FAIL("run() returned without a ProcessError");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("a broken invariant in a process is a ProcessError that says it is internal and keeps its cause",
          "[kernel][error]") {
  Kernel k;
  k.spawn(break_invariant(k), "engine");
  const ProcessError e = failure_of(k);
  CHECK(e.internal());
  CHECK(e.process() == "engine");
  CHECK(std::string(e.what()) == "process 'engine': a wire carries two packets at once");
  REQUIRE(e.cause() != nullptr);
  CHECK_THROWS_MATCHES(std::rethrow_exception(e.cause()), InvariantError,
                       Catch::Message("a wire carries two packets at once"));
}

TEST_CASE("a process failing with a runtime_error is not an internal error", "[kernel][error]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Process& w = cpu.create("worker", Priority::low);
  cpu.start(w, fail_after(w, 10, "sensor out of range"));
  const ProcessError e = failure_of(k);
  CHECK_FALSE(e.internal());
  CHECK_THROWS_AS(std::rethrow_exception(e.cause()), std::runtime_error);
}

TEST_CASE("two processes outputting to one channel are the program's fault, not an internal error", "[channel][error]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Channel<int> c{"c"};
  Time t1, t2;
  Process& w1 = cpu.create("w1", Priority::high);
  cpu.start(w1, send(w1, c, 1, 0, t1));
  Process& w2 = cpu.create("w2", Priority::high);
  cpu.start(w2, send(w2, c, 2, 0, t2));
  const ProcessError e = failure_of(k);
  CHECK_FALSE(e.internal());
  CHECK(std::string(e.what()) == "process 'cpu:w2': two processes output to channel c");
  CHECK_THROWS_AS(std::rethrow_exception(e.cause()), UsageError);
}

TEST_CASE("two processes inputting from one channel are the program's fault, not an internal error", "[channel][error]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Channel<int> c{"c"};
  int v1 = 0, v2 = 0;
  Time t1, t2;
  Process& r1 = cpu.create("r1", Priority::high);
  cpu.start(r1, receive(r1, c, v1, 0, t1));
  Process& r2 = cpu.create("r2", Priority::high);
  cpu.start(r2, receive(r2, c, v2, 0, t2));
  const ProcessError e = failure_of(k);
  CHECK_FALSE(e.internal());
  CHECK(std::string(e.what()) == "process 'cpu:r2': two processes input from channel c");
  CHECK_THROWS_AS(std::rethrow_exception(e.cause()), UsageError);
}
