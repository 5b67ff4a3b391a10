// occam PAR (occam/par.hpp): the parent starts each branch (ldc ldlp startp), waits, and goes on
// after the last branch's endp (ldlp endp). Processes run on a 20 MHz processor (50 ns a cycle).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::Channel;
using t800emu::occam::Par;
using t800emu::occam::WaitState;
using t800emu::sim::Kernel;
using t800emu::sim::ProcessError;
using t800emu::sim::Task;
using t800emu::t800::Clock;
using t800emu::t800::Processor;

namespace {

struct ParLog {
  Time branch_done[2];
  Time parent_done;
  std::vector<std::string> names;
  std::vector<Priority> priorities;
  WaitState parent_state;
  int value = 0;
  Time received;
  Time sent;
};

Task two_computing_branches(Process& p, std::uint64_t work, ParLog& log) {
  Par par("par");
  par.add([work, &log](Process& q) { return compute_then_mark(q, work, log.branch_done[0]); });
  par.add([work, &log](Process& q) { return compute_then_mark(q, work, log.branch_done[1]); });
  co_await par.run(p);
  log.parent_done = p.now();
}

Task note_self(Process& q, Process& parent, ParLog& log) {
  log.names.push_back(q.name());
  log.priorities.push_back(q.priority());
  log.parent_state = parent.wait_state();
  co_return;
}

Task named_branches(Process& p, ParLog& log) {
  Par par("par");
  for (int i = 0; i < 2; ++i) par.add([&p, &log](Process& q) { return note_self(q, p, log); });
  co_await par.run(p);
  log.parent_done = p.now();
}

Task empty_par(Process& p, ParLog& log) {
  Par par("nothing");
  co_await par.run(p);
  log.parent_done = p.now();
}

Task producer_consumer(Process& p, Channel<int>& c, ParLog& log) {
  Par par("pc");
  par.add([&c, &log](Process& q) { return send(q, c, 42, 0, log.sent); });
  par.add([&c, &log](Process& q) { return receive(q, c, log.value, 0, log.received); });
  co_await par.run(p);
  log.parent_done = p.now();
}

Task one_failing_branch(Process& p, ParLog& log) {
  Par par("par");
  par.add([&log](Process& q) { return compute_then_mark(q, 10, log.branch_done[0]); });
  par.add([](Process& q) { return fail_after(q, 10, "no solution"); });
  co_await par.run(p);
  log.parent_done = p.now();
}

}  // namespace

TEST_CASE("a PAR starts its branches with startp and resumes the parent after the last endp", "[par]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  ParLog log;
  Process& m = cpu.create("main", Priority::high);
  cpu.start(m, two_computing_branches(m, 100, log));
  CHECK(k.run() == Kernel::Outcome::finished);
  // Parent: 2 x startp (ldc + ldlp + startp = 1 + 1 + 12 = 14) = 28 cycles, then waits (1.4 us).
  // Branch 0: 100 cycles -> done at 128 cycles (6.4 us); endp (ldlp + endp = 1 + 13 = 14) -> 142.
  // Branch 1: 100 cycles -> done at 242 cycles (12.1 us); endp -> 256 cycles: the parent goes on
  // at 12.8 us.
  const std::uint64_t start = 2 * costs::startp();
  CHECK(start == 28);
  CHECK(costs::endp() == 14);
  CHECK(log.branch_done[0] == at_cycles20(start + 100));
  CHECK(log.branch_done[1] == at_cycles20(start + 100 + costs::endp() + 100));
  CHECK(log.parent_done == at_cycles20(start + 2 * (100 + costs::endp())));
  CHECK(log.parent_done == at_ns(12'800));
}

TEST_CASE("PAR branches are named after their parent and the PAR and run at the parent's priority", "[par]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  ParLog log;
  Process& m = cpu.create("main", Priority::low);
  cpu.start(m, named_branches(m, log));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(log.names == std::vector<std::string>{"main.par[0]", "main.par[1]"});
  CHECK(log.priorities == std::vector<Priority>{Priority::low, Priority::low});
  // While the branches run the parent waits for the end of the PAR.
  CHECK(log.parent_state.kind == WaitState::Kind::par_join);
  CHECK(log.parent_state.object == "par");
  // 2 startp + 2 endp, the branches themselves doing nothing: 4 x 14 cycles.
  CHECK(log.parent_done == at_cycles20(2 * costs::startp() + 2 * costs::endp()));
}

TEST_CASE("a PAR with no branches ends at once and costs nothing", "[par]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  ParLog log;
  log.parent_done = at_us(99);
  Process& m = cpu.create("main", Priority::high);
  cpu.start(m, empty_par(m, log));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(log.parent_done == Time::zero());
}

TEST_CASE("branches of a PAR communicate over a channel and join when both have ended", "[par][channel]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  Channel<int> c{"c"};
  ParLog log;
  Process& m = cpu.create("main", Priority::high);
  cpu.start(m, producer_consumer(m, c, log));
  CHECK(k.run() == Kernel::Outcome::finished);
  CHECK(log.value == 42);
  // Parent: 2 startp = 28 cycles. Producer: out 27 cycles, waits at 55 cycles (2.75 us).
  // Consumer: in 25 cycles, completes at 80 cycles (4 us), endp 14 -> 94 cycles, ends.
  // Producer resumes at 94 cycles (4.7 us), endp 14 -> 108 cycles: the parent goes on at 5.4 us.
  const std::uint64_t start = 2 * costs::startp();
  CHECK(log.received == at_cycles20(start + costs::out_word() + costs::in_word()));
  CHECK(log.sent == at_cycles20(start + costs::out_word() + costs::in_word() + costs::endp()));
  CHECK(log.parent_done == at_cycles20(start + costs::out_word() + costs::in_word() + 2 * costs::endp()));
  CHECK(log.parent_done == at_ns(5'400));
}

TEST_CASE("an exception in a PAR branch is reported with the branch's name", "[par][error]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  ParLog log;
  Process& m = cpu.create("main", Priority::high);
  cpu.start(m, one_failing_branch(m, log));
  try {
    k.run();
    FAIL("run() returned");
  } catch (const ProcessError& e) {
    CHECK(e.process() == "cpu:main.par[1]");
    CHECK(std::string(e.what()) == "process 'cpu:main.par[1]': no solution");
  }
}

// --- memory over long runs -----------------------------------------------------------------

namespace {

struct FrameWatch {
  std::size_t most_live = 0;   // the most top-level frames alive at once, seen by a branch
  std::size_t most_slots = 0;  // the most kernel slots held for them
  void look(Kernel& k) {
    most_live = std::max(most_live, k.live_frames());
    most_slots = std::max(most_slots, k.frame_slots());
  }
};

Task look_and_compute(Process& q, FrameWatch& watch) {
  watch.look(q.where().kernel());
  q.charge(10);
  co_await q.spend();
}

// PAR (branch; branch) n times in sequence: 2n short processes, each ending before the next PAR.
Task par_in_a_loop(Process& p, int n, FrameWatch& watch) {
  for (int i = 0; i < n; ++i) {
    Par par("step");
    par.add([&watch](Process& q) { return look_and_compute(q, watch); });
    par.add([&watch](Process& q) { return look_and_compute(q, watch); });
    co_await par.run(p);
  }
}

}  // namespace

TEST_CASE("a PAR inside a loop frees each finished branch's frame: 100 000 processes in bounded memory", "[par][memory]") {
  Kernel k;
  Processor cpu(k, "cpu", Clock::mhz20());
  FrameWatch watch;
  Process& m = cpu.create("main", Priority::high);
  cpu.start(m, par_in_a_loop(m, 50'000, watch));
  CHECK(k.run() == Kernel::Outcome::finished);
  // The most frames alive at once: main and the two branches of one PAR, seen by the first
  // branch, which runs after the parent has started both. The second branch sees 2 (the first
  // has ended and was freed). Frames kept until the kernel's end would make this 100 001.
  CHECK(watch.most_live == 3);
  // The kernel's slots are reused: three, for main and one PAR's two branches.
  CHECK(watch.most_slots == 3);
  CHECK(k.frame_slots() == 3);
  CHECK(k.live_frames() == 0);
  CHECK(cpu.processes().empty());
  // Time: per iteration 2 startp (14 each) + per branch 10 cycles + endp 14 = 28 + 2 x 24 = 76
  // cycles, so 50 000 iterations take 3 800 000 cycles = 190 ms; then main's own end.
  CHECK(k.now() == at_cycles20(50'000 * (2 * costs::startp() + 2 * (10 + costs::endp()))));
}
