#include "commstime.hpp"

#include <cstdint>
#include <memory>
#include <string>

#include "emulator/occam/channel.hpp"
#include "emulator/occam/par.hpp"
#include "emulator/occam/timer.hpp"
#include "emulator/t800/kernel_sdk.hpp"

namespace commstime {

namespace {

using namespace t800emu;
using Chan = occam::Channel<std::int32_t>;  // CHAN OF INT
using t800::Int;
using t800::SeqFor;
using t800::Workspace;

// in ? x: the value lands in the variable; the input's cost is the channel's.
sim::Task input(occam::Process& p, Chan& c, Int& x) {
  std::int32_t v = 0;
  co_await c.in(p, v);
  x.preset(v);
}

// PROC prefix (VAL INT n, CHAN OF INT in, out): out ! 0, then copy. Its last input is not
// passed on, so that the ring drains and the run ends (Welch's loops run for ever).
sim::Task prefix(occam::Process& p, t800::MemoryConfig m, std::int32_t values, Chan& in, Chan& out) {
  Workspace ws(p, m);
  Int x(ws);
  co_await out.out(p, 0);
  for (const Int& i : SeqFor(ws, 0, values - 1)) {
    (void)i;
    co_await input(p, in, x);
    co_await out.out(p, x.value());
  }
  co_await input(p, in, x);
}

sim::Task output(occam::Process& p, Chan& c, std::int32_t v) { co_await c.out(p, v); }

// PROC delta (CHAN OF INT in, out.0, out.1): in ? x; then out.0 ! x; out.1 ! x in SEQ or PAR.
sim::Task delta(occam::Process& p, t800::MemoryConfig m, std::int32_t values, bool par, Chan& in, Chan& to_consume,
                Chan& to_succ) {
  Workspace ws(p, m);
  Int x(ws);
  for (const Int& i : SeqFor(ws, 0, values)) {
    (void)i;
    co_await input(p, in, x);
    if (par) {
      const std::int32_t v = x.value();
      occam::Par both("delta.out");
      both.add([&to_consume, v](occam::Process& q) { return output(q, to_consume, v); });
      both.add([&to_succ, v](occam::Process& q) { return output(q, to_succ, v); });
      co_await both.run(p);
    } else {
      co_await to_consume.out(p, x.value());
      co_await to_succ.out(p, x.value());
    }
  }
}

// PROC succ (CHAN OF INT in, out): in ? x; x := x PLUS 1; out ! x.
sim::Task succ(occam::Process& p, t800::MemoryConfig m, std::int32_t values, Chan& in, Chan& out) {
  Workspace ws(p, m);
  Int x(ws);
  for (const Int& i : SeqFor(ws, 0, values)) {
    (void)i;
    co_await input(p, in, x);
    x = t800::plus(x, 1);
    co_await out.out(p, x.value());
  }
}

// PROC consume (VAL INT n, CHAN OF INT in): one value to start the ring, then n timed.
sim::Task consume(occam::Process& p, t800::MemoryConfig m, std::int32_t n, Chan& in, program::ProgramRecord& record) {
  Workspace ws(p, m);
  Int x(ws);
  co_await input(p, in, x);
  std::uint32_t t0 = 0, t1 = 0;
  co_await occam::Timer::read(p, t0);
  const sim::Time start = p.now();
  for (const Int& i : SeqFor(ws, 0, n)) {
    (void)i;
    co_await input(p, in, x);
  }
  co_await occam::Timer::read(p, t1);
  const bool high = p.priority() == occam::Priority::high;
  const double tick_us = high ? 1.0 : 64.0;  // timer 0 or timer 1 (the datasheet's tick periods)
  auto& exact = record.metric("us_per_iteration");
  exact.label = "COMMSTIME: emulated time per iteration (4 communications)";
  exact.unit = "us";
  exact.decimals = 3;
  exact.value = (p.now() - start).as_us() / n;
  auto& timer = record.metric("timer_us_per_iteration");
  timer.label = high ? "COMMSTIME: per iteration by timer 0" : "COMMSTIME: per iteration by timer 1";
  timer.unit = "us";
  timer.decimals = 3;
  timer.value = static_cast<double>(t1 - t0) * tick_us / n;
}

struct Ring final : session::ProgramInstance {
  Chan a{"prefix.to.delta"}, b{"delta.to.consume"}, c{"delta.to.succ"}, d{"succ.to.prefix"};
};

std::unique_ptr<session::ProgramInstance> build(const session::ProgramContext& ctx) {
  const net::PlaceSpec* place = nullptr;
  for (const auto& p : ctx.topology.places) {
    if (p.process != "commstime") throw net::TopologyError(p.where, "program commstime has one process: PLACE commstime ON <node>");
    place = &p;
  }
  if (place == nullptr) throw net::TopologyError(ctx.topology.program_where, "program commstime needs: PLACE commstime ON <node>");
  auto ring = std::make_unique<Ring>();
  t800::Processor& cpu = *ctx.network.processor(place->node);
  const auto priority = place->priority == net::Priority::high ? occam::Priority::high : occam::Priority::low;
  const auto n = static_cast<std::int32_t>(ctx.parameters.count("iterations"));
  const bool par = ctx.parameters.is("delta", "PAR");
  const std::int32_t values = n + 1;  // one to start the ring, n timed
  auto start = [&](const std::string& name, auto body) {
    occam::Process& p = cpu.create(name, priority);
    cpu.start(p, body(p));
  };
  start("prefix", [&](occam::Process& p) { return prefix(p, cpu.memory(), values, ring->d, ring->a); });
  start("delta", [&](occam::Process& p) { return delta(p, cpu.memory(), values, par, ring->a, ring->b, ring->c); });
  start("succ", [&](occam::Process& p) { return succ(p, cpu.memory(), values, ring->c, ring->d); });
  start("consume", [&](occam::Process& p) { return consume(p, cpu.memory(), n, ring->b, ctx.record); });
  return ring;
}

}  // namespace

void register_program(t800emu::session::Registry& registry) {
  using t800emu::program::ParameterSpec;
  registry.add(t800emu::session::ProgramSpec{
      "commstime", "Welch's COMMSTIME: prefix, delta, succ and consume in a ring on one T800", false, false,
      {ParameterSpec::count("iterations", "", 1, 10'000'000, "1000", "values consume times"),
       ParameterSpec::choice("delta", {"SEQ", "PAR"}, "SEQ", "delta's two outputs in sequence or in parallel")},
      build});
}

}  // namespace commstime
