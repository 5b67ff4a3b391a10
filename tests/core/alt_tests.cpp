// occam ALT (occam/alt.hpp): channel, timer and SKIP guards, boolean preconditions, the
// first-ready-in-textual-order rule, and the cost of the enable/wait/disable sequence. The
// ALTing process runs at high priority on a 20 MHz processor (50 ns a cycle); the processes that
// output to it live in the environment, which takes no time, and keep time in microseconds.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::Alt;
using t800emu::occam::Channel;
using t800emu::occam::Environment;
using t800emu::occam::Timer;
using t800emu::occam::WaitState;
using t800emu::sim::Kernel;
using t800emu::sim::Task;
using t800emu::t800::Clock;
using t800emu::t800::Processor;

namespace {

struct AltResult {
  int chosen = -1;
  Time started;   // when the ALT began (after any work before it)
  Time selected;  // when select() returned
  int value = 0;
  Time received;  // when the chosen branch's input completed
};

Task input_chosen(Process& p, int chosen, Channel<int>& first, Channel<int>& second, AltResult& r) {
  if (chosen == 0) co_await first.in(p, r.value);
  if (chosen == 1) co_await second.in(p, r.value);
  r.received = p.now();
}

// ALT a ? x  /  b ? x, after `before` cycles of work.
Task alt_two_inputs(Process& p, Channel<int>& a, Channel<int>& b, std::uint64_t before, AltResult& r) {
  p.charge(before);
  co_await p.spend();
  r.started = p.now();
  Alt alt{Alt::input(a), Alt::input(b)};
  co_await alt.select(p, r.chosen);
  r.selected = p.now();
  co_await input_chosen(p, r.chosen, a, b, r);
}

// ALT a ? x  /  tim ? AFTER now + delay.
Task alt_input_or_timeout(Process& p, Channel<int>& a, std::uint32_t delay, AltResult& r) {
  std::uint32_t t = 0;
  co_await Timer::read(p, t);
  r.started = p.now();
  Alt alt{Alt::input(a), Alt::timer_after(t + delay)};
  co_await alt.select(p, r.chosen);
  r.selected = p.now();
  if (r.chosen == 0) {
    co_await a.in(p, r.value);
    r.received = p.now();
  }
}

// ALT tim ? AFTER now + 20  /  tim ? AFTER now + 10.
Task alt_two_timers(Process& p, AltResult& r) {
  std::uint32_t t = 0;
  co_await Timer::read(p, t);
  r.started = p.now();
  Alt alt{Alt::timer_after(t + 20), Alt::timer_after(t + 10)};
  co_await alt.select(p, r.chosen);
  r.selected = p.now();
}

// ALT a ? x  /  SKIP, after `before` cycles; preconditions given.
Task alt_input_or_skip(Process& p, Channel<int>& a, bool input_enabled, bool skip_enabled, std::uint64_t before,
                       AltResult& r) {
  p.charge(before);
  co_await p.spend();
  r.started = p.now();
  Alt alt{Alt::input(a, input_enabled), Alt::skip(skip_enabled)};
  co_await alt.select(p, r.chosen);
  r.selected = p.now();
  if (r.chosen == 0) co_await a.in(p, r.value);
}

// ALT SKIP  /  a ? x
Task alt_skip_first(Process& p, Channel<int>& a, std::uint64_t before, AltResult& r) {
  p.charge(before);
  co_await p.spend();
  Alt alt{Alt::skip(), Alt::input(a)};
  co_await alt.select(p, r.chosen);
  if (r.chosen == 1) co_await a.in(p, r.value);
}

// ALT a ? x  /  tim ? AFTER t + 100, then tim ? AFTER t + 200.
Task alt_then_wait(Process& p, Channel<int>& a, AltResult& r, Time& woke) {
  std::uint32_t t = 0;
  co_await Timer::read(p, t);
  Alt alt{Alt::input(a), Alt::timer_after(t + 100)};
  co_await alt.select(p, r.chosen);
  if (r.chosen == 0) co_await a.in(p, r.value);
  co_await Timer::wait_after(p, t + 200);
  woke = p.now();
}

// ALT tim ? AFTER t - 1 (already past), after `before` cycles.
Task alt_past_timer(Process& p, std::uint64_t before, AltResult& r) {
  p.charge(before);
  co_await p.spend();
  std::uint32_t t = 0;
  co_await Timer::read(p, t);
  r.started = p.now();
  Alt alt{Alt::timer_after(t - 1)};
  co_await alt.select(p, r.chosen);
  r.selected = p.now();
}

// An environment device: outputs `value` on c when its clock is AFTER `after_us`.
Task send_after(Process& e, Channel<int>& c, int value, std::uint32_t after_us, Time& done) {
  co_await Timer::wait_after(e, after_us);
  co_await c.out(e, value);
  done = e.now();
}

struct Bench {
  Kernel kernel;
  Processor cpu{kernel, "cpu", Clock::mhz20()};
  Environment env{kernel};
  Channel<int> a{"a"};
  Channel<int> b{"b"};
  Time a_sent, b_sent;
  AltResult r;
};

}  // namespace

TEST_CASE("an ALT chooses the channel whose writer is already waiting", "[alt]") {
  Bench t;
  Process& wb = t.env.create("wb", Priority::high);
  t.env.start(wb, send(wb, t.b, 9, 0, t.b_sent));
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_two_inputs(x, t.a, t.b, 100, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 1);
  CHECK(t.r.value == 9);
  // After 100 cycles of work: alt 3 + enbc a (not ready) 9 + enbc b (ready) 11 + altwt (ready) 6
  // + disc a 13 + disc b 13 + altend 5 = 60 cycles: selected at 160 cycles = 8 us;
  // then the branch's in of a word, 25 cycles: 9.25 us.
  const std::uint64_t alt = costs::alt() + costs::enbc_not_ready() + costs::enbc_ready() + costs::altwt_ready() +
                            2 * costs::disc() + costs::altend();
  CHECK(alt == 60);
  CHECK(t.r.selected == at_cycles20(100 + alt));
  CHECK(t.r.received == at_cycles20(100 + alt + costs::in_word()));
  CHECK(t.r.received == at_ns(9'250));
  CHECK(t.b_sent == t.r.received);
}

TEST_CASE("an ALT with no ready guard waits until a writer arrives", "[alt]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_two_inputs(x, t.a, t.b, 0, t.r));
  Process& wa = t.env.create("wa", Priority::high);
  t.env.start(wa, send_after(wa, t.a, 3, 19, t.a_sent));  // outputs at 20 us
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 0);
  CHECK(t.r.value == 3);
  // alt 3 + enbc 9 + enbc 9 + altwt (waits) 18 = 39 cycles: waiting from 1.95 us.
  // The writer arrives at 20 us and makes x ready; disc 13 + disc 13 + altend 5 = 31 cycles:
  // selected at 20 us + 1.55 us; in 25 cycles: received at 22.8 us.
  const std::uint64_t disable = 2 * costs::disc() + costs::altend();
  CHECK(t.r.selected == at_us(20) + cycles20(disable));
  CHECK(t.r.selected == at_ns(21'550));
  CHECK(t.r.received == at_us(20) + cycles20(disable + costs::in_word()));
  CHECK(t.a_sent == t.r.received);
}

TEST_CASE("a timer guard fires when no channel becomes ready", "[alt][timer]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_input_or_timeout(x, t.a, 10, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 1);
  // tim ? t: ldtimer + stl = 4 cycles, t = 0 at 0.2 us. talt 5 + enbc 9 + enbt 12 + taltwt 49 = 75
  // cycles: waiting from 3.95 us. Timer 0 is AFTER 10 when it reads 11: woken at 11 us.
  // disc 13 + dist 28 + altend 5 = 46 cycles: selected at 11 us + 2.3 us = 13.3 us.
  CHECK(t.r.started == at_cycles20(costs::timer_read()));
  CHECK(t.r.selected == at_us(11) + cycles20(costs::disc() + costs::dist() + costs::altend()));
  CHECK(t.r.selected == at_ns(13'300));
}

TEST_CASE("of two timer guards the earlier wakes the ALT and is the one chosen", "[alt][timer]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_two_timers(x, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  // Guards AFTER 20 and AFTER 10 (t = 0): woken at 11 us, when only the second is ready.
  // dist 28 + dist 28 + altend 5 = 61 cycles after the wake: 14.05 us.
  CHECK(t.r.chosen == 1);
  CHECK(t.r.selected == at_us(11) + cycles20(2 * costs::dist() + costs::altend()));
  CHECK(t.r.selected == at_ns(14'050));
}

TEST_CASE("SKIP is chosen at once when no channel is ready", "[alt][skip]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_input_or_skip(x, t.a, true, true, 0, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 1);
  // alt 3 + enbc (not ready) 9 + enbs 5 + altwt (ready) 6 + disc 13 + diss 7 + altend 5 = 48 cycles = 2.4 us
  const std::uint64_t alt = costs::alt() + costs::enbc_not_ready() + costs::enbs() + costs::altwt_ready() +
                            costs::disc() + costs::diss() + costs::altend();
  CHECK(alt == 48);
  CHECK(t.r.selected == at_cycles20(alt));
}

TEST_CASE("the first ready guard in textual order is chosen", "[alt][order]") {
  SECTION("a ready channel before a SKIP wins") {
    Bench t;
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send(wa, t.a, 4, 0, t.a_sent));
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_input_or_skip(x, t.a, true, true, 100, t.r));
    CHECK(t.kernel.run() == Kernel::Outcome::finished);
    CHECK(t.r.chosen == 0);
    CHECK(t.r.value == 4);
  }
  SECTION("a SKIP before a ready channel wins, and the writer keeps waiting") {
    Bench t;
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send(wa, t.a, 4, 0, t.a_sent));
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_skip_first(x, t.a, 100, t.r));
    CHECK(t.kernel.run() == Kernel::Outcome::idle);
    CHECK(t.r.chosen == 0);
    CHECK(wa.wait_state().kind == WaitState::Kind::channel_output);
  }
  SECTION("of two waiting writers the one on the first guard wins") {
    Bench t;
    Process& wb = t.env.create("wb", Priority::high);
    t.env.start(wb, send(wb, t.b, 2, 0, t.b_sent));
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send(wa, t.a, 1, 0, t.a_sent));
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_two_inputs(x, t.a, t.b, 100, t.r));
    CHECK(t.kernel.run() == Kernel::Outcome::idle);  // wb is never served
    CHECK(t.r.chosen == 0);
    CHECK(t.r.value == 1);
  }
  SECTION("when two writers arrive while the ALT waits, textual order beats arrival order") {
    // b's writer arrives first at 10 us and makes x ready; a's writer arrives at 10 us too, before
    // x has run its disabling sequence, which then finds both ready and picks a.
    Bench t;
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_two_inputs(x, t.a, t.b, 0, t.r));
    Process& wb = t.env.create("wb", Priority::high);
    t.env.start(wb, send_after(wb, t.b, 2, 9, t.b_sent));
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send_after(wa, t.a, 1, 9, t.a_sent));
    CHECK(t.kernel.run() == Kernel::Outcome::idle);  // wb is never served
    CHECK(t.r.chosen == 0);
    CHECK(t.r.value == 1);
    CHECK(t.r.selected == at_us(10) + cycles20(2 * costs::disc() + costs::altend()));
  }
}

TEST_CASE("a false boolean precondition disables its guard", "[alt][precondition]") {
  SECTION("a disabled ready channel is passed over for SKIP") {
    Bench t;
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send(wa, t.a, 4, 0, t.a_sent));
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_input_or_skip(x, t.a, false, true, 100, t.r));
    CHECK(t.kernel.run() == Kernel::Outcome::idle);  // the writer is never served
    CHECK(t.r.chosen == 1);
    CHECK(wa.wait_state().kind == WaitState::Kind::channel_output);
  }
  SECTION("a disabled SKIP leaves the ALT waiting for the channel") {
    Bench t;
    Process& x = t.cpu.create("x", Priority::high);
    t.cpu.start(x, alt_input_or_skip(x, t.a, true, false, 0, t.r));
    Process& wa = t.env.create("wa", Priority::high);
    t.env.start(wa, send_after(wa, t.a, 6, 29, t.a_sent));  // at 30 us
    CHECK(t.kernel.run() == Kernel::Outcome::finished);
    CHECK(t.r.chosen == 0);
    CHECK(t.r.value == 6);
    CHECK(t.r.selected == at_us(30) + cycles20(costs::disc() + costs::altend()));
  }
}

TEST_CASE("an ALT whose guards are all disabled behaves as STOP", "[alt][precondition]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_input_or_skip(x, t.a, false, false, 0, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::idle);
  CHECK(t.r.chosen == -1);
  CHECK(x.wait_state().kind == WaitState::Kind::alt);
  CHECK(x.wait_state().object == "no enabled guard (STOP)");
}

TEST_CASE("a channel that wins an ALT cancels the timer guard's wake-up", "[alt][timer]") {
  Bench t;
  Time woke;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_then_wait(x, t.a, t.r, woke));
  Process& wa = t.env.create("wa", Priority::high);
  t.env.start(wa, send_after(wa, t.a, 8, 19, t.a_sent));  // at 20 us, before the timeout AFTER 100
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 0);
  CHECK(t.r.value == 8);
  // The later tim ? AFTER 200 must not be ended by the ALT's stale wake-up at 101 us: timer 0
  // reads 201 at 201 us.
  CHECK(woke == at_us(201));
}

// On a T800 each enbc, as it executes, leaves the ALTing process's descriptor in a channel with
// no writer (t800-timing.md §8), so a writer that arrives while the ALT is still enabling its
// other guards finds it there, marks the ALT ready, and the altwt that follows does not
// deschedule. (A model that checked every channel first and registered the ALT only after the
// enable and altwt cycles would miss this writer and end idle with x waiting in its ALT.)
//
// Here x (high priority, 20 MHz): alt 3 cycles (0 to 0.15 us); enbc a, not ready, 9 cycles
// (to 0.6 us); enbc b, not ready, 9 cycles (to 1.05 us). The writer on a (environment) outputs at
// 1 us, during enbc b: altwt finds the ALT ready, 6 cycles; disc a 13 (a is ready: chosen),
// disc b 13, altend 5. Selected at 3 + 9 + 9 + 6 + 13 + 13 + 5 = 58 cycles = 2.9 us, then the
// branch's in of a word, 25 cycles: received at 83 cycles = 4.15 us.
TEST_CASE("a writer arriving while an ALT is enabling its guards is not missed", "[alt]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_two_inputs(x, t.a, t.b, 0, t.r));
  Process& wa = t.env.create("wa", Priority::high);
  t.env.start(wa, send_after(wa, t.a, 5, 0, t.a_sent));  // AFTER 0: at 1 us
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 0);
  CHECK(t.r.value == 5);
  const std::uint64_t alt = costs::alt() + 2 * costs::enbc_not_ready() + costs::altwt_ready() + 2 * costs::disc() +
                            costs::altend();
  CHECK(alt == 58);
  CHECK(t.r.selected == at_cycles20(alt));
  CHECK(t.r.received == at_cycles20(alt + costs::in_word()));
  CHECK(t.r.received == at_ns(4'150));
  CHECK(t.a_sent == t.r.received);
}

// A writer arriving during altwt's own cycles finds the ALT registered too. altwt has decided to
// deschedule (18 cycles) and the writer reschedules x at once, so x goes on to disable when the
// altwt ends. Here ALT a ? x / FALSE & SKIP: alt 3 + enbc a (not ready) 9 = 12 cycles (0.6 us),
// altwt (waits) 18 cycles to 30 cycles = 1.5 us, across the writer's output at 1 us; disc a 13
// + altend 5: selected at 48 cycles = 2.4 us.
TEST_CASE("a writer arriving while altwt deschedules the ALT is not missed", "[alt]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_input_or_skip(x, t.a, true, false, 0, t.r));
  Process& wa = t.env.create("wa", Priority::high);
  t.env.start(wa, send_after(wa, t.a, 6, 0, t.a_sent));  // AFTER 0: at 1 us
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 0);
  CHECK(t.r.value == 6);
  const std::uint64_t alt = costs::alt() + costs::enbc_not_ready() + costs::altwt_wait() + costs::disc() + costs::altend();
  CHECK(alt == 48);
  CHECK(t.r.selected == at_cycles20(alt));
}

// An ALT with a timer guard compiles to talt ... taltwt (t800-timing.md §8: talt 4, taltwt 15/48,
// each + pfix), an ALT without one to alt ... altwt (alt 2, altwt 5/17, + pfix).
//
// ALT tim ? AFTER t - 1 (ready at once): talt 5 + enbt 12 + taltwt (time past) 16 + dist 28
// + altend 5 = 66 cycles = 3.3 us.
TEST_CASE("an ALT with a timer guard is priced with talt and taltwt", "[alt][timer][cost]") {
  Bench t;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_past_timer(x, 100, t.r));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 0);
  const std::uint64_t timer_alt = cyc(Instr::talt) + costs::enbt() + cyc(Instr::taltwt_ready) + costs::dist() +
                                  costs::altend();
  CHECK(timer_alt == 66);
  CHECK(t.r.selected - t.r.started == cycles20(timer_alt));
}

// An ALT that waits for its timer guard: talt 5 + enbc a (not ready) 9 + enbt 12 + taltwt (waits)
// 49 = 75 cycles, descheduled from 0.2 + 3.75 = 3.95 us (after tim ? t, 4 cycles, t = 0). Timer 0
// is AFTER 10 at 11 us: disc 13 + dist 28 + altend 5 = 46 cycles, selected at 13.3 us. The wait
// itself is priced by taltwt: the ALT leaves the CPU free from 3.95 us, which a low-priority
// process shows: it starts its 10 cycles then and is done at 4.45 us.
TEST_CASE("an ALT waiting for its timer guard is priced with talt and taltwt (waits)", "[alt][timer][cost]") {
  Bench t;
  Time low_done;
  Process& x = t.cpu.create("x", Priority::high);
  t.cpu.start(x, alt_input_or_timeout(x, t.a, 10, t.r));
  Process& l = t.cpu.create("l", Priority::low);
  t.cpu.start(l, compute_then_mark(l, 10, low_done));
  CHECK(t.kernel.run() == Kernel::Outcome::finished);
  CHECK(t.r.chosen == 1);
  const std::uint64_t blocked = costs::timer_read() + cyc(Instr::talt) + costs::enbc_not_ready() + costs::enbt() +
                                cyc(Instr::taltwt_wait);
  CHECK(blocked == 79);
  CHECK(low_done == at_cycles20(blocked + 10));
  CHECK(low_done == at_ns(4'450));
  CHECK(t.r.selected == at_us(11) + cycles20(costs::disc() + costs::dist() + costs::altend()));
  CHECK(t.r.selected == at_ns(13'300));
}
