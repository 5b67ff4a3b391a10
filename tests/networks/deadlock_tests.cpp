// The classic deadlocks (issue 4), built as programs a topology runs, reported by session::run
// as the command line reports them (EmulationError: exit code 1, tests/cli time_bound): the
// simulated time, and every blocked process with its processor and what it waits for.
#include <catch2/catch.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulator/net/topology.hpp"
#include "emulator/occam/channel.hpp"
#include "emulator/session/scenario.hpp"

using namespace t800emu;

namespace {

using Word = occam::Channel<std::int32_t>;

sim::Task input_then_output(occam::Process& p, Word& in, Word& out) {
  std::int32_t x = 0;
  co_await in.in(p, x);
  co_await out.out(p, x);
}
sim::Task input_only(occam::Process& p, Word& in) {
  std::int32_t x = 0;
  co_await in.in(p, x);
}
sim::Task nothing(occam::Process&) { co_return; }

// The channels live as long as the run (ProgramInstance).
struct Channels final : session::ProgramInstance {
  std::vector<std::unique_ptr<Word>> c;
  Word& add(const std::string& name) { return *c.emplace_back(std::make_unique<Word>(name)); }
};

occam::Process& start(net::Network& n, const std::string& node, const std::string& name, auto body) {
  t800::Processor& cpu = *n.processor(node);
  occam::Process& p = cpu.create(name, occam::Priority::high);
  cpu.start(p, body(p));
  return p;
}

// A registry with only the test's own program, as a user's would be: no controller, no periods.
std::string deadlock_report(const char* text, const std::string& name, session::ProgramSpec::Builder build) {
  session::Registry registry;
  registry.add(session::ProgramSpec{name, "a test's deadlock", false, false, {}, std::move(build)});
  try {
    session::run(registry, session::Scenario{net::parse_topology(text, "deadlock.top"), {}});
  } catch (const session::EmulationError& e) {
    return e.what();
  }
  return "no deadlock reported";
}

}  // namespace

TEST_CASE("two processes each waiting to input from the other", "[networks][deadlock]") {
  const auto build_embrace = [](const session::ProgramContext& ctx) {
    net::Network& n = ctx.network;
    auto ch = std::make_unique<Channels>();
    Word& ab = ch->add("a.to.b");
    Word& ba = ch->add("b.to.a");
    start(n, "cpu", "a", [&](occam::Process& p) { return input_then_output(p, ba, ab); });
    start(n, "cpu", "b", [&](occam::Process& p) { return input_then_output(p, ab, ba); });
    return std::unique_ptr<session::ProgramInstance>(std::move(ch));
  };
  const std::string r = deadlock_report("NODE cpu : T800\nPROGRAM embrace\nPLACE a ON cpu\n", "embrace", build_embrace);
  CHECK_THAT(r, Catch::StartsWith("deadlock at ") && Catch::Contains(" us: every process is blocked"));
  CHECK_THAT(r, Catch::Contains("a on cpu (high priority): waiting for input from channel b.to.a"));
  CHECK_THAT(r, Catch::Contains("b on cpu (high priority): waiting for input from channel a.to.b"));
  // Both block at their first instruction: the report's time is within the first microseconds
  // (two input instructions and a process switch at 50 ns a cycle), not 0 and not later.
  CHECK_THAT(r, !Catch::StartsWith("deadlock at 0.000 us"));
}

TEST_CASE("a cycle of three processes on three transputers joined by links", "[networks][deadlock]") {
  const auto build_ring = [](const session::ProgramContext& ctx) {
    net::Network& n = ctx.network;
    auto ch = std::make_unique<Channels>();
    Word& c01 = ch->add("c0.to.1");
    Word& c12 = ch->add("c1.to.2");
    Word& c20 = ch->add("c2.to.0");
    REQUIRE(n.join(c01, "p[0]", "p[1]"));
    REQUIRE(n.join(c12, "p[1]", "p[2]"));
    REQUIRE(n.join(c20, "p[2]", "p[0]"));
    start(n, "p[0]", "stage[0]", [&](occam::Process& p) { return input_then_output(p, c20, c01); });
    start(n, "p[1]", "stage[1]", [&](occam::Process& p) { return input_then_output(p, c01, c12); });
    start(n, "p[2]", "stage[2]", [&](occam::Process& p) { return input_then_output(p, c12, c20); });
    return std::unique_ptr<session::ProgramInstance>(std::move(ch));
  };
  const std::string r = deadlock_report(
      "[3] NODE p : T800\nPAR i = 0 FOR 3\n  CONNECT p[i][link][0] TO p[(i + 1) \\ 3][link][1] SPEED 20\nPROGRAM ring\n"
      "PAR i = 0 FOR 3\n  PLACE stage[i] ON p[i]\n",
      "ring", build_ring);
  CHECK_THAT(r, Catch::StartsWith("deadlock at "));
  CHECK_THAT(r, Catch::Contains("stage[0] on p[0] (high priority): waiting for input from channel c2.to.0 over link p[2].link0 <-> p[0].link1 (a->b)"));
  CHECK_THAT(r, Catch::Contains("stage[1] on p[1] (high priority): waiting for input from channel c0.to.1 over link p[0].link0 <-> p[1].link1 (a->b)"));
  CHECK_THAT(r, Catch::Contains("stage[2] on p[2] (high priority): waiting for input from channel c1.to.2 over link p[1].link0 <-> p[2].link1 (a->b)"));
}

TEST_CASE("a process waiting on a link channel nobody outputs to", "[networks][deadlock]") {
  const auto build_silence = [](const session::ProgramContext& ctx) {
    net::Network& n = ctx.network;
    auto ch = std::make_unique<Channels>();
    Word& c = ch->add("from.b");
    REQUIRE(n.join(c, "b", "a"));
    start(n, "a", "listener", [&](occam::Process& p) { return input_only(p, c); });
    start(n, "b", "quiet", [](occam::Process& p) { return nothing(p); });
    return std::unique_ptr<session::ProgramInstance>(std::move(ch));
  };
  const std::string r = deadlock_report(
      "NODE a : T800\nNODE b : T800\nCONNECT a[link][0] TO b[link][0] SPEED 10\nPROGRAM silence\nPLACE listener ON a\n"
      "PLACE quiet ON b\n",
      "silence", build_silence);
  CHECK_THAT(r, Catch::StartsWith("deadlock at "));
  CHECK_THAT(r, Catch::Contains("listener on a (high priority): waiting for input from channel from.b over link a.link0 <-> b.link0 (b->a)"));
  // The process that ended is not listed.
  CHECK_THAT(r, !Catch::Contains("quiet"));
}
