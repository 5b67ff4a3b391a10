#pragma once
// Shared pieces of the link tests: processes that record when their communication completed,
// in/out instruction costs from the cost table, packet times in half bit times, and printing of
// simulated times for Catch.
//
// The expected times in these tests are derived, in each test's comment, from the protocol
// rule (link.hpp) with these packet lengths; the static_asserts say which values the
// derivations assume, so a change to the table points here.
#include <catch2/catch.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "emulator/link/link.hpp"
#include "emulator/occam/channel.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::link_test {

using link::Link;
using link::PacketEvent;
using link::Side;
using occam::Channel;
using occam::Operation;
using occam::Priority;
using occam::Process;
using sim::Duration;
using sim::Time;
using t800::Clock;
using t800::Processor;

// Derivations below count in half bit times (h): data packet 22 h, ack 4 h, ack start 11 h
// after the data start (so ack end 15 h), next data no sooner than 12 h after the start of the
// last ack received (so 11 + 12 = 23 h a byte one way).
static_assert(t800::facts::link_data_bits == 11);
static_assert(t800::facts::link_ack_bits == 2);
static_assert(t800::facts::link_ack_delay_half_bits == 11);
static_assert(t800::facts::link_ack_to_data_half_bits == 12);

inline Duration half_bits(const Link& l, std::int64_t n) { return Duration::ps(l.bit_time().ps() * n / 2); }

// The CPU time of an instruction sequence, priced by the processor from the cost table.
inline Duration cost(const Processor& cpu, Operation op, std::uint32_t bytes = 0) {
  return cpu.clock().cycles(cpu.cycles(op, bytes));
}

template <std::size_t N>
using Bytes = std::array<std::uint8_t, N>;

// A message whose bytes all differ from their neighbours, so a misplaced byte shows.
template <std::size_t N>
Bytes<N> pattern(std::uint8_t seed = 11) {
  Bytes<N> b{};
  for (std::size_t i = 0; i < N; ++i) b[i] = static_cast<std::uint8_t>(seed + 37 * i);
  return b;
}

// The times of one kind of packet edge of messages from `from`, in trace order.
inline std::vector<Time> times(const Link& l, Side from, PacketEvent::Kind kind) {
  std::vector<Time> out;
  for (const auto& e : l.trace()) {
    if (e.from == from && e.kind == kind) out.push_back(e.at);
  }
  return out;
}

// --- processes ---------------------------------------------------------------------------------

// Creates a process on cpu and starts the body make(process) builds (make is not a coroutine;
// it calls one, whose parameters outlive the run).
template <class Make>
Process& launch(Processor& cpu, std::string name, Make make, Priority pri = Priority::low) {
  Process& p = cpu.create(std::move(name), pri);
  cpu.start(p, make(p));
  return p;
}

// Burns `cycles` of CPU time first (a late arrival), then outputs once.
template <class T>
sim::Task output_once(Process& p, Channel<T>& c, T value, Time& done, std::uint64_t cycles = 0) {
  p.charge(cycles);
  co_await p.spend();
  co_await c.out(p, value);
  done = p.now();
}

template <class T>
sim::Task input_once(Process& p, Channel<T>& c, T& dst, Time& done, std::uint64_t cycles = 0) {
  p.charge(cycles);
  co_await p.spend();
  co_await c.in(p, dst);
  done = p.now();
}

// in from one channel, out to the next: one stage of a relay chain.
template <class T>
sim::Task relay_once(Process& p, Channel<T>& from, Channel<T>& to, Time& received, Time& sent) {
  T value{};
  co_await from.in(p, value);
  received = p.now();
  co_await to.out(p, value);
  sent = p.now();
}

}  // namespace t800emu::link_test

namespace Catch {
template <>
struct StringMaker<t800emu::sim::Duration> {
  static std::string convert(t800emu::sim::Duration d) { return std::to_string(d.ps()) + " ps"; }
};
template <>
struct StringMaker<t800emu::sim::Time> {
  static std::string convert(t800emu::sim::Time t) { return "t=" + std::to_string(t.ps()) + " ps"; }
};
template <>
struct StringMaker<t800emu::link::PacketEvent> {
  static std::string convert(const t800emu::link::PacketEvent& e) {
    return "{" + std::to_string(e.at.ps()) + " ps, from " + t800emu::link::to_string(e.from) + ", " +
           t800emu::link::to_string(e.kind) + ", byte " + std::to_string(e.byte) + ", message " +
           std::to_string(e.message) + "}";
  }
};
}  // namespace Catch
