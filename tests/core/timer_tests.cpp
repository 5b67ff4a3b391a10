// occam TIMERs on the T800 (occam/timer.hpp, t800-timing.md §5): timer 0 at high priority ticks
// every 1 us, timer 1 at low priority every 64 us; tim ? AFTER t waits until the clock is AFTER
// t, i.e. (clock MINUS t) > 0 as a signed 32-bit value, so it wakes when the clock reads t + 1,
// across the wrap-around too. 20 MHz processors, 50 ns a cycle.
#include <catch2/catch.hpp>

#include <cstdint>
#include <utility>
#include <vector>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::after;
using t800emu::occam::Timer;
using t800emu::sim::Kernel;
using t800emu::sim::Task;
using t800emu::t800::Clock;
using t800emu::t800::Processor;

namespace {

struct Sampler {
  Kernel* kernel;
  const Processor* cpu;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> values;  // (timer 0, timer 1)
};
void sample(void* target, std::uint64_t) {
  auto& s = *static_cast<Sampler*>(target);
  s.values.emplace_back(s.cpu->timer(Priority::high), s.cpu->timer(Priority::low));
}

struct Reading {
  std::uint32_t value = 0;
  Time at;
};

// Computes `work` cycles, then tim ? t.
Task compute_then_read(Process& p, std::uint64_t work, Reading& r) {
  p.charge(work);
  co_await p.spend();
  co_await Timer::read(p, r.value);
  r.at = p.now();
}

// Computes `work` cycles, tim ? t, tim ? AFTER t + delta, tim ? t again.
Task read_wait_read(Process& p, std::uint64_t work, std::uint32_t delta, Reading& first, Time& woke, Reading& second) {
  p.charge(work);
  co_await p.spend();
  co_await Timer::read(p, first.value);
  first.at = p.now();
  co_await Timer::wait_after(p, first.value + delta);
  woke = p.now();
  co_await Timer::read(p, second.value);
  second.at = p.now();
}

Task wait_and_log(Process& p, std::uint32_t t, std::vector<std::pair<std::string, Time>>& log) {
  co_await Timer::wait_after(p, t);
  log.emplace_back(p.name(), p.now());
}

}  // namespace

TEST_CASE("occam AFTER compares clock values modulo 2^32", "[timer][after]") {
  static_assert(after(5, 4));
  static_assert(!after(4, 4));
  static_assert(!after(4, 5));
  CHECK(after(0, 0xFFFF'FFFFu));           // 0 comes just after -1
  CHECK_FALSE(after(0xFFFF'FFFFu, 0));
  CHECK(after(0x7FFF'FFFFu, 0));           // up to half the range ahead is "after"
  CHECK_FALSE(after(0x8000'0000u, 0));     // exactly half way is not (MINUS gives MOSTNEG INT)
  CHECK(after(0, 0x8000'0001u));
  CHECK(after(5, 0xFFFF'FFFBu));           // 5 - (-5) = 10
}

TEST_CASE("timer 0 counts microseconds and timer 1 counts 64-microsecond ticks", "[timer]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Sampler s{&k, &cpu, {}};
  for (std::int64_t ps : {std::int64_t{0}, std::int64_t{999'999}, std::int64_t{1'000'000}, std::int64_t{63'999'999},
                          std::int64_t{64'000'000}, std::int64_t{128'000'000}, std::int64_t{1'000'000'000'000}}) {
    k.call_at(at_ps(ps), &sample, &s);
  }
  k.run();
  using V = std::pair<std::uint32_t, std::uint32_t>;
  CHECK(s.values == std::vector<V>{{0, 0}, {0, 0}, {1, 0}, {63, 0}, {64, 1}, {128, 2}, {1'000'000, 15'625}});
}

TEST_CASE("a process reads the timer of its own priority", "[timer]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading hr, lr;
  // h: 4000 cycles (200 us), then ldtimer + stl (4 cycles): timer 0 at 200.2 us reads 200.
  // l: from 200.2 us, 4000 cycles, then 4 cycles: timer 1 at 400.4 us reads 400.4 / 64 = 6.
  Process& h = cpu.create("h", Priority::high);
  cpu.start(h, compute_then_read(h, 4000, hr));
  Process& l = cpu.create("l", Priority::low);
  cpu.start(l, compute_then_read(l, 4000, lr));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(costs::timer_read() == 4);
  CHECK(hr.at == at_cycles20(4000 + costs::timer_read()));
  CHECK(hr.value == 200);
  CHECK(lr.at == at_cycles20(2 * (4000 + costs::timer_read())));
  CHECK(lr.value == 6);
}

TEST_CASE("tim ? AFTER t wakes a high-priority process when timer 0 reads t + 1", "[timer][after]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading first, second;
  Time woke;
  // tim ? t: 4 cycles, t = 0. tim ? AFTER t + 10: ldl + tin (waits) = 33 cycles, descheduled at
  // 1.85 us; woken when timer 0 reads 11, at 11 us. tim ? t: 11 at 11.2 us.
  Process& h = cpu.create("h", Priority::high);
  cpu.start(h, read_wait_read(h, 0, 10, first, woke, second));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(first.value == 0);
  CHECK(woke == at_us(11));
  CHECK(second.value == 11);
  CHECK(second.at == at_us(11) + cycles20(costs::timer_read()));
  CHECK(after(second.value, first.value + 10));
}

TEST_CASE("tim ? AFTER a time already past costs ldl + tin (past) and does not deschedule", "[timer][after]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading first, second;
  Time woke;
  // 100 cycles (5 us), tim ? t reads 5 at 5.2 us; AFTER 5 - 1 is past: ldl + tin (past) = 2 + 5
  // = 7 cycles, done at 5.55 us.
  Process& h = cpu.create("h", Priority::high);
  cpu.start(h, read_wait_read(h, 100, static_cast<std::uint32_t>(-1), first, woke, second));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(first.value == 5);
  CHECK(costs::tin_past() == 7);
  CHECK(woke == first.at + cycles20(costs::tin_past()));
  CHECK(woke == at_ns(5'550));
}

TEST_CASE("tim ? AFTER a time that comes while tin executes ends when tin does", "[timer][after]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading first, second;
  Time woke;
  // tim ? t reads 5 at 5.2 us; AFTER 5 is not yet true, so tin waits: 33 cycles to 6.85 us, by
  // which time timer 0 reads 6, AFTER 5: the process goes on at 6.85 us.
  Process& h = cpu.create("h", Priority::high);
  cpu.start(h, read_wait_read(h, 100, 0, first, woke, second));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(first.value == 5);
  CHECK(woke == first.at + cycles20(costs::tin_wait()));
  CHECK(woke == at_ns(6'850));
}

TEST_CASE("tim ? AFTER at low priority wakes on timer 1's 64-microsecond ticks", "[timer][after]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading first, second;
  Time woke;
  // tim ? t: 0; AFTER t + 2: woken when timer 1 reads 3, at 3 x 64 = 192 us.
  Process& l = cpu.create("l", Priority::low);
  cpu.start(l, read_wait_read(l, 0, 2, first, woke, second));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(first.value == 0);
  CHECK(woke == at_us(192));
  CHECK(second.value == 3);
}

TEST_CASE("processes waiting on the timer wake in the order of their times", "[timer]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  std::vector<std::pair<std::string, Time>> log;
  Process& a = cpu.create("a", Priority::high);
  cpu.start(a, wait_and_log(a, 30, log));
  Process& b = cpu.create("b", Priority::high);
  cpu.start(b, wait_and_log(b, 10, log));
  Process& c = cpu.create("c", Priority::high);
  cpu.start(c, wait_and_log(c, 20, log));
  CHECK(k.run() == Kernel::Outcome::finished);
  // AFTER 10, 20, 30: woken at 11, 21 and 31 us (each finds the CPU free).
  using E = std::pair<std::string, Time>;
  CHECK(log == std::vector<E>{{"b", at_us(11)}, {"c", at_us(21)}, {"a", at_us(31)}});
}

TEST_CASE("a wait across the wrap-around of the timer wakes at the right time", "[timer][after][wrap]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Reading first, second;
  Time woke;
  SECTION("timer 0") {
    // Compute up to 2^32 - 5 us (20 cycles a us); tim ? t reads 0xFFFFFFFB. AFTER t + 10 = 5
    // (wrapped) is first true when the clock reads 6 again, at 2^32 + 6 us.
    const std::int64_t start_us = (std::int64_t{1} << 32) - 5;
    Process& h = cpu.create("h", Priority::high);
    cpu.start(h, read_wait_read(h, static_cast<std::uint64_t>(start_us) * 20, 10, first, woke, second));
    CHECK(k.run() == Kernel::Outcome::finished);
    CHECK(first.value == 0xFFFF'FFFBu);
    CHECK(woke == at_us((std::int64_t{1} << 32) + 6));
    CHECK(second.value == 6);
    CHECK(after(second.value, first.value + 10));
  }
  SECTION("timer 1") {
    // Compute up to (2^32 - 2) x 64 us; tim ? t reads 0xFFFFFFFE; AFTER t + 3 = 1 is first true
    // when timer 1 reads 2, at (2^32 + 2) x 64 us.
    const std::int64_t start_ticks = (std::int64_t{1} << 32) - 2;
    Process& l = cpu.create("l", Priority::low);
    cpu.start(l, read_wait_read(l, static_cast<std::uint64_t>(start_ticks) * 64 * 20, 3, first, woke, second));
    CHECK(k.run() == Kernel::Outcome::finished);
    CHECK(first.value == 0xFFFF'FFFEu);
    CHECK(woke == at_us(((std::int64_t{1} << 32) + 2) * 64));
    CHECK(second.value == 2);
  }
}
