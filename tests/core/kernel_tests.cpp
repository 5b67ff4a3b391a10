// The discrete-event kernel (sim/kernel.hpp): the (time, sequence) order, lazy cancellation,
// run limits, spawned tasks, exceptions surfacing from run(), and determinism of whole runs.
#include <catch2/catch.hpp>

#include <coroutine>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::Alt;
using t800emu::occam::Channel;
using t800emu::occam::Environment;
using t800emu::occam::Par;
using t800emu::occam::Timer;
using t800emu::sim::format_us;
using t800emu::sim::Guard;
using t800emu::sim::Kernel;
using t800emu::sim::ProcessError;
using t800emu::sim::Task;
using t800emu::t800::Clock;
using t800emu::t800::Processor;

namespace {

// Records (arg, time) for every event that fires.
struct Recorder {
  Kernel* kernel;
  std::vector<std::pair<std::uint64_t, Time>> seen;
};
void record(void* target, std::uint64_t arg) {
  auto& r = *static_cast<Recorder*>(target);
  r.seen.emplace_back(arg, r.kernel->now());
}
// Records, then schedules event 100 for the current time.
void record_and_schedule_now(void* target, std::uint64_t arg) {
  auto& r = *static_cast<Recorder*>(target);
  record(target, arg);
  r.kernel->call_at(r.kernel->now(), &record, target, 100);
}
void stop_kernel(void* target, std::uint64_t) { static_cast<Kernel*>(target)->stop(); }

std::vector<std::uint64_t> args_of(const Recorder& r) {
  std::vector<std::uint64_t> out;
  for (const auto& [arg, at] : r.seen) out.push_back(arg);
  return out;
}

Task sleeper(Kernel& k, Duration d, std::vector<std::string>& log, std::string name) {
  log.push_back(name + " starts at " + format_us(k.now().since_start()));
  co_await k.delay(d);
  log.push_back(name + " wakes at " + format_us(k.now().since_start()));
}

Task never_resumed() { co_await std::suspend_always{}; }

// Notes when it is destroyed. Passed by value to a coroutine, the copy in the frame lives until
// the frame is destroyed (a local would die at the end of the body, frame or no frame).
struct FrameMarker {
  bool* destroyed;
  explicit FrameMarker(bool& d) : destroyed(&d) {}
  FrameMarker(FrameMarker&& o) noexcept : destroyed(std::exchange(o.destroyed, nullptr)) {}
  FrameMarker(const FrameMarker&) = delete;
  FrameMarker& operator=(const FrameMarker&) = delete;
  FrameMarker& operator=(FrameMarker&&) = delete;
  ~FrameMarker() {
    if (destroyed != nullptr) *destroyed = true;
  }
};

Task short_lived(Kernel& k, FrameMarker marker) {
  co_await k.delay(Duration::us(1));
  (void)marker;
}

// After `d`, notes whether the marked frame has been destroyed by then.
Task look_later(Kernel& k, Duration d, const bool& destroyed, bool& seen) {
  co_await k.delay(d);
  seen = destroyed;
}

Task marked_body(Process& p, FrameMarker marker) {
  p.charge(10);
  co_await p.spend();
  (void)marker;
}

Task look_after_cycles(Process& p, std::uint64_t cycles, const bool& destroyed, bool& seen) {
  p.charge(cycles);
  co_await p.spend();
  seen = destroyed;
}

Task throws_after(Kernel& k, Duration d) {
  co_await k.delay(d);
  throw std::runtime_error("sensor out of range");
}

Task throws_non_exception(Kernel& k) {
  co_await k.delay(Duration::ns(1));
  throw 42;
}

Task catches_inner_failure(Kernel& k, std::string& caught) {
  try {
    co_await throws_after(k, Duration::us(1));
  } catch (const std::exception& e) {
    caught = e.what();
  }
  co_await k.delay(Duration::us(1));
}

// --- a scenario exercising most of the scheduler, for determinism ------------------------------

Task controller(Process& p, Channel<int>& sensor, Trace& trace) {
  std::uint32_t t = 0;
  co_await Timer::read(p, t);
  int received = 0;
  while (received < 4) {
    t += 40;
    Alt alt{Alt::input(sensor), Alt::timer_after(t)};
    int chosen = -1;
    co_await alt.select(p, chosen);
    if (chosen == 0) {
      int v = 0;
      co_await sensor.in(p, v);
      ++received;
      trace.log(p, "sample " + std::to_string(v));
    } else {
      trace.log(p, "timeout");
    }
  }
}

Task sensor_device(Process& e, Channel<int>& sensor, Trace& trace) {
  for (int i = 0; i < 4; ++i) {
    co_await Timer::wait_after(e, static_cast<std::uint32_t>(55 * (i + 1)));
    co_await sensor.out(e, i);
    trace.log(e, "sent " + std::to_string(i));
  }
}

Task number_cruncher(Process& p, Trace& trace) {
  for (int i = 0; i < 30; ++i) {
    p.charge(2'000);  // 100 us
    co_await p.spend();
    if (i % 5 == 4) trace.log(p, "chunk " + std::to_string(i));
  }
}

Task farm_worker(Process& q, int n, Trace& trace) {
  q.charge(static_cast<std::uint64_t>(100 * (n + 1)));
  co_await q.spend();
  trace.log(q, "done");
}

Task farm(Process& p, Trace& trace) {
  Par par("workers");
  for (int i = 0; i < 3; ++i) {
    par.add([i, &trace](Process& q) { return farm_worker(q, i, trace); });
  }
  co_await par.run(p);
  trace.log(p, "joined");
}

std::vector<std::string> run_scenario() {
  Kernel kernel;
  Processor cpu(kernel, "cpu", Clock::mhz20());
  Environment env(kernel);
  Channel<int> sensor{"sensor"};
  Trace trace;
  Process& c = cpu.create("controller", Priority::high);
  cpu.start(c, controller(c, sensor, trace));
  Process& f = cpu.create("farm", Priority::high);
  cpu.start(f, farm(f, trace));
  Process& l1 = cpu.create("cruncher1", Priority::low);
  cpu.start(l1, number_cruncher(l1, trace));
  Process& l2 = cpu.create("cruncher2", Priority::low);
  cpu.start(l2, number_cruncher(l2, trace));
  Process& s = env.create("sensor", Priority::high);
  env.start(s, sensor_device(s, sensor, trace));
  const auto outcome = kernel.run();
  trace.lines.push_back("outcome " + std::to_string(static_cast<int>(outcome)) + " at " +
                        format_us(kernel.now().since_start()) + " after " +
                        std::to_string(kernel.events_processed()) + " events, " +
                        std::to_string(cpu.preemptions()) + " preemptions, " +
                        std::to_string(cpu.timeslices()) + " timeslices");
  return trace.lines;
}

}  // namespace

TEST_CASE("events run in time order, and events at the same time in the order they were scheduled", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  k.call_at(at_us(5), &record, &r, 1);
  k.call_at(at_us(3), &record, &r, 2);
  k.call_at(at_us(5), &record, &r, 3);
  k.call_at(at_us(3), &record, &r, 4);
  k.call_at(at_us(0), &record, &r, 5);
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(args_of(r) == std::vector<std::uint64_t>{5, 2, 4, 1, 3});
  CHECK(r.seen[1].second == at_us(3));
  CHECK(r.seen[4].second == at_us(5));
  CHECK(k.now() == at_us(5));
  CHECK(k.events_processed() == 5);
}

TEST_CASE("an event scheduled for the current time runs after the events already due then", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  k.call_at(at_us(3), &record_and_schedule_now, &r, 1);  // schedules 100 for 3 us
  k.call_at(at_us(3), &record, &r, 2);
  k.call_at(at_us(4), &record, &r, 3);
  k.run();
  CHECK(args_of(r) == std::vector<std::uint64_t>{1, 2, 100, 3});
  CHECK(r.seen[2].second == at_us(3));
}

// Records whether every ordinary event at now had run (the late phase), as arg 1000 + flag.
void record_phase(void* target, std::uint64_t arg) {
  auto& r = *static_cast<Recorder*>(target);
  record(target, arg);
  r.seen.emplace_back(1000 + (r.kernel->ordinary_events_done() ? 1 : 0), r.kernel->now());
}

TEST_CASE("a late event runs after every ordinary event at its time, even one scheduled after it", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  k.call_late_at(at_us(3), &record_phase, &r, 1);
  k.call_late_at(at_us(2), &record, &r, 2);
  k.call_at(at_us(3), &record_and_schedule_now, &r, 3);  // schedules 100 for 3 us, after 1
  k.call_late_at(at_us(3), &record, &r, 4);
  k.call_at(at_us(3), &record_phase, &r, 5);
  CHECK(k.run() == Kernel::Outcome::finished);
  // At 3 us: the ordinary 3, 5 and 100 (FIFO after 5), then the late 1 and 4 in the order they
  // were scheduled.
  CHECK(args_of(r) == std::vector<std::uint64_t>{2, 3, 5, 1000, 100, 1, 1001, 4});
  CHECK(k.ordinary_events_done());  // outside run()
}

TEST_CASE("bumping a guard's counter cancels the events it guards", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  std::uint64_t counter = 7;
  k.call_at(at_us(1), &record, &r, 1, Guard{&counter, counter});
  k.call_at(at_us(2), &record, &r, 2, Guard{&counter, counter});
  k.call_at(at_us(3), &record, &r, 3);
  ++counter;  // cancels 1 and 2
  k.call_at(at_us(4), &record, &r, 4, Guard{&counter, counter});
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(args_of(r) == std::vector<std::uint64_t>{3, 4});
  CHECK(k.events_processed() == 2);  // cancelled events are skipped, not counted
}

TEST_CASE("run(limit) runs the events up to and including the limit, and a later run carries on", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  k.call_at(at_us(10), &record, &r, 1);
  k.call_at(at_us(11), &record, &r, 2);
  CHECK(k.run(at_us(10)) == Kernel::Outcome::time_limit);
  CHECK(args_of(r) == std::vector<std::uint64_t>{1});
  CHECK(k.now() == at_us(10));
  // A limit between events: the clock stands at the limit, not at the last event before it.
  CHECK(k.run(at_us(10) + Duration::ns(500)) == Kernel::Outcome::time_limit);
  CHECK(k.now() == at_us(10) + Duration::ns(500));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(args_of(r) == std::vector<std::uint64_t>{1, 2});
  CHECK(k.now() == at_us(11));
}

TEST_CASE("stop() ends run() with Outcome::stopped before the next event, and run() resumes", "[kernel]") {
  Kernel k;
  Recorder r{&k, {}};
  k.call_at(at_us(1), &record, &r, 1);
  k.call_at(at_us(2), &stop_kernel, &k);
  k.call_at(at_us(2), &record, &r, 2);
  k.call_at(at_us(3), &record, &r, 3);
  CHECK(k.run() == Kernel::Outcome::stopped);
  CHECK(args_of(r) == std::vector<std::uint64_t>{1});
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(args_of(r) == std::vector<std::uint64_t>{1, 2, 3});
}

TEST_CASE("spawned tasks first run at the current time, in spawn order", "[kernel]") {
  Kernel k;
  std::vector<std::string> log;
  k.spawn(sleeper(k, Duration::us(5), log, "a"), "a");
  k.spawn(sleeper(k, Duration::us(3), log, "b"), "b");
  k.spawn(sleeper(k, Duration::us(5), log, "c"), "c");
  CHECK(k.unfinished() == 3);
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(k.unfinished() == 0);
  // a and c wake at the same time: a's delay was scheduled first.
  CHECK(log == std::vector<std::string>{"a starts at 0.000 us", "b starts at 0.000 us", "c starts at 0.000 us",
                                        "b wakes at 3.000 us", "a wakes at 5.000 us", "c wakes at 5.000 us"});
}

TEST_CASE("a task that can never go on leaves run() idle with the task unfinished", "[kernel]") {
  Kernel k;
  std::vector<std::string> log;
  k.spawn(never_resumed(), "stuck");
  k.spawn(sleeper(k, Duration::us(2), log, "s"), "s");
  CHECK(k.run() == Kernel::Outcome::idle);
  CHECK(k.unfinished() == 1);
  CHECK(k.now() == at_us(2));
}

TEST_CASE("a spawned task's frame is destroyed when the task ends, not when the kernel does", "[kernel][memory]") {
  Kernel k;
  bool destroyed = false, seen = false;
  k.spawn(short_lived(k, FrameMarker{destroyed}), "short");
  k.spawn(look_later(k, Duration::us(2), destroyed, seen), "watcher");
  CHECK(k.live_frames() == 2);
  CHECK_FALSE(destroyed);
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(seen);  // at 2 us the short task (ended at 1 us) was already gone
  CHECK(k.live_frames() == 0);
}

TEST_CASE("a process's frame, with its body's, is destroyed when the process ends", "[kernel][memory]") {
  // short: high priority, 10 cycles, ends at 0.5 us; the watcher (low) looks after 100 cycles.
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  bool destroyed = false, seen = false;
  Process& s = cpu.create("short", Priority::high);
  cpu.start(s, marked_body(s, FrameMarker{destroyed}));
  Process& w = cpu.create("watcher", Priority::low);
  cpu.start(w, look_after_cycles(w, 100, destroyed, seen));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(seen);
  CHECK(k.now() == at_cycles20(10 + 100));
}

TEST_CASE("an exception in a spawned task leaves run() as a ProcessError naming the task", "[kernel][error]") {
  Kernel k;
  k.spawn(throws_after(k, Duration::us(2)), "faulty");
  try {
    k.run();
    FAIL("run() returned");
  } catch (const ProcessError& e) {
    CHECK(e.process() == "faulty");
    CHECK(std::string(e.what()) == "process 'faulty': sensor out of range");
  }
  CHECK(k.now() == at_us(2));
}

TEST_CASE("an exception that is not a std::exception is reported as unknown", "[kernel][error]") {
  Kernel k;
  k.spawn(throws_non_exception(k), "odd");
  CHECK_THROWS_WITH(k.run(), "process 'odd': unknown exception");
}

TEST_CASE("an exception in an awaited sub-task is rethrown in the awaiter, which may handle it", "[kernel][error]") {
  Kernel k;
  std::string caught;
  k.spawn(catches_inner_failure(k, caught), "careful");
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(caught == "sensor out of range");
  CHECK(k.now() == at_us(2));  // 1 us in the failing sub-task, then 1 us more
}

TEST_CASE("an exception in a process on a processor names the processor and the process", "[kernel][error]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Process& w = cpu.create("worker", Priority::low);
  cpu.start(w, fail_after(w, 10, "sensor out of range"));
  try {
    k.run();
    FAIL("run() returned");
  } catch (const ProcessError& e) {
    CHECK(e.process() == "cpu:worker");
    CHECK(std::string(e.what()) == "process 'cpu:worker': sensor out of range");
  }
  CHECK(k.now() == at_cycles20(10));  // it threw after its 10 cycles: 0.5 us
}

TEST_CASE("the same scenario run twice gives identical event traces", "[kernel][determinism]") {
  const auto first = run_scenario();
  const auto second = run_scenario();
  REQUIRE(first.size() > 20);
  CHECK(first == second);
  // The scenario finishes: every sample was taken and every branch joined.
  CHECK(first.back().rfind("outcome 0 at ", 0) == 0);
}
