// Whose fault a failure is decides how the command line ends: a broken invariant of the
// emulator itself leaves session::run as a std::logic_error, which t800emu's last catch reports
// as an internal error (exit 3; no input reaches one from the command line); an emulated program that breaks an occam rule (two processes
// outputting to one channel) is an EmulationError (exit 1), as a deadlock is.
#include <catch2/catch.hpp>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "emulator/net/topology.hpp"
#include "emulator/occam/channel.hpp"
#include "emulator/session/scenario.hpp"

using namespace t800emu;

namespace {

using Word = occam::Channel<std::int32_t>;

// As the link model's checks do when its state is inconsistent, after 10 cycles of work.
sim::Task break_an_invariant(occam::Process& p) {
  p.charge(10);
  co_await p.spend();
  throw std::logic_error("link L: two acks waiting on one wire");
}

sim::Task output_one(occam::Process& p, Word& c) { co_await c.out(p, 1); }

struct Channels final : session::ProgramInstance {
  Word c{"shared"};
};

void start(net::Network& n, const std::string& name, auto body) {
  t800::Processor& cpu = *n.processor("cpu");
  occam::Process& p = cpu.create(name, occam::Priority::high);
  cpu.start(p, body(p));
}

constexpr const char* kOneNode = "NODE cpu : T800\nPROGRAM faulty\nPLACE worker ON cpu\n";

void run_faulty(session::ProgramSpec::Builder build) {
  session::Registry registry;
  registry.add(session::ProgramSpec{"faulty", "a test's faulty program", false, false, {}, std::move(build)});
  session::run(registry, session::Scenario{net::parse_topology(kOneNode, "faulty.top"), {}});
}

}  // namespace

TEST_CASE("a broken invariant inside a process ends the run as an internal error, not an emulation error",
          "[networks][errors]") {
  const auto programs = [](const session::ProgramContext& ctx) {
    net::Network& n = ctx.network;
    start(n, "worker", [](occam::Process& p) { return break_an_invariant(p); });
    return std::unique_ptr<session::ProgramInstance>(std::make_unique<Channels>());
  };
  std::string internal, emulation;
  try {
    run_faulty(programs);
  } catch (const session::EmulationError& e) {
    emulation = e.what();
  } catch (const std::logic_error& e) {
    internal = e.what();
  }
  CHECK(emulation.empty());
  // The time and the process, as for any failure: 10 cycles at 20 MHz.
  CHECK(internal == "emulation error at 0.500 us: process 'cpu:worker': link L: two acks waiting on one wire");
}

TEST_CASE("two processes outputting to one channel are the program's fault: an emulation error", "[networks][errors]") {
  const auto programs = [](const session::ProgramContext& ctx) {
    net::Network& n = ctx.network;
    auto ch = std::make_unique<Channels>();
    Word& c = ch->c;
    start(n, "worker", [&c](occam::Process& p) { return output_one(p, c); });
    start(n, "other", [&c](occam::Process& p) { return output_one(p, c); });
    return std::unique_ptr<session::ProgramInstance>(std::move(ch));
  };
  CHECK_THROWS_MATCHES(run_faulty(programs), session::EmulationError,
                       Catch::Message("emulation error at 2.700 us: process 'cpu:other': two processes output to channel shared"));
}
