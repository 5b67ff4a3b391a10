#include "emulator/t800/processor.hpp"

#include <algorithm>
#include <array>

#include "emulator/occam/probe.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::t800 {

namespace {
constexpr int index_of(Priority p) { return p == Priority::high ? 0 : 1; }
constexpr std::uint32_t cyc(Instr i) { return info(i).cycles; }
constexpr std::uint32_t words(std::uint32_t bytes) { return (bytes + 3) / 4; }
}  // namespace

Processor::Processor(sim::Kernel& k, std::string name, Clock clock, MemoryConfig memory)
    : kernel_(k), name_(std::move(name)), clock_(clock), memory_(memory) {
  memory_.use = &memory_use_;
}

Processor::~Processor() = default;

Process& Processor::create(std::string name, Priority pri) {
  return processes_.add(std::make_unique<Process>(std::move(name), pri, *this));
}

Process& Processor::create(occam::BranchName name, Priority pri) {
  return processes_.add(std::make_unique<Process>(name, pri, *this));
}

void Processor::start(Process& p, sim::Task body) {
  kernel_.spawn(occam::run_process(p, std::move(body)), &task_name, &p);
}

std::string Processor::task_name(const void* process) {
  const auto& p = *static_cast<const Process*>(process);
  return p.where().name() + ":" + p.name();
}

Process& Processor::run(std::string name, Priority pri, sim::Task body) {
  Process& p = create(std::move(name), pri);
  start(p, std::move(body));
  return p;
}

std::vector<const Process*> Processor::processes() const { return processes_.live(); }

// --- the CPU ---------------------------------------------------------------------------------

bool Processor::start_burst(Process& p, bool direct) {
  const std::uint64_t cycles = p.take_pending();
  p.busy_cycles += cycles;
  in_burst_ = true;
  burst_start_ = kernel_.now();
  burst_end_ = burst_start_ + clock_.cycles(cycles);
  // A direct switch: the burst runs to its end (no timeslice can cut it) and nothing in the
  // network comes first, so its end event would be the next to run: spend it now instead.
  if (direct && direct_switches_ && !ending_instant_ && kernel_.may_transfer() && advance_to_burst_end()) {
    kernel_.count_transfer();
    account_burst();
    return true;
  }
  schedule_burst_end();
  return false;
}

sim::Time Processor::burst_stop() const {
  if (current_->priority() == Priority::low && !ready_[1].empty()) {
    return std::min(burst_end_, std::max(timeslice_deadline_, kernel_.now()));
  }
  return burst_end_;
}

bool Processor::advance_to_burst_end() { return burst_stop() == burst_end_ && kernel_.try_advance(burst_end_); }

std::coroutine_handle<> Processor::switch_to_next() {
  if (dispatch_next(true)) return current_->resume_point();
  return std::noop_coroutine();
}

// The burst ends when its cycles are spent, or earlier at the timeslice deadline if another
// low-priority process is waiting (t800-timing.md §5: timesliced at a j/lend after 1-2 periods;
// the lazy scheme treats the deadline itself as that jump: docs/cost-model.md).
void Processor::schedule_burst_end() {
  const sim::Time end = burst_stop();
  ++burst_epoch_;
  // on_instant_end decides for a burst started while it makes processes ready: one that ends
  // now it ends at once; with direct switches, it tries any other as a direct switch.
  burst_deferred_ = ending_instant_ && (direct_switches_ || burst_end_ == kernel_.now());
  if (burst_deferred_) return;
  kernel_.call_at(end, &on_burst_end, this, 0, sim::Guard{&burst_epoch_, burst_epoch_});
}

// inline: on the event path of every burst; the probe's test must not keep it out of line.
inline void Processor::account_burst() {
  const sim::Time now = kernel_.now();
  busy_[index_of(current_->priority())] += now - burst_start_;
  in_burst_ = false;
  if (probe_ != nullptr) [[unlikely]] report_burst(*current_, burst_start_, now);
}

void Processor::on_burst_end(void* self, std::uint64_t) {
  auto& cpu = *static_cast<Processor*>(self);
  Process& p = *cpu.current_;
  cpu.account_burst();
  const sim::Time now = cpu.kernel_.now();
  if (now < cpu.burst_end_) {
    // Timesliced: to the back of the low-priority queue with what is left of the burst.
    const std::uint64_t left = cpu.clock_.cycles_in(cpu.burst_end_ - now);
    p.busy_cycles -= left;
    p.set_pending(p.pending() + left);
    p.set_wait_kind(occam::WaitState::Kind::ready);
    cpu.ready_[1].push_back(&p);
    cpu.current_ = nullptr;
    ++cpu.timeslices_;
    cpu.dispatch_next();
    return;
  }
  p.resume_point().resume();
}

void Processor::interrupt_current() {
  Process& lo = *current_;
  if (in_burst_) {
    ++burst_epoch_;  // cancel its burst end
    account_burst();
    const sim::Time now = kernel_.now();
    const std::uint64_t left = burst_end_ > now ? clock_.cycles_in(burst_end_ - now) : 0;
    lo.busy_cycles -= left;
    lo.set_pending(lo.pending() + left);
  }
  lo.set_wait_kind(occam::WaitState::Kind::ready);
  interrupted_ = &lo;
  current_ = nullptr;
  ++preemptions_;
}

bool Processor::dispatch(Process& p, std::uint64_t latency_cycles, bool resumes_interrupted, bool direct) {
  current_ = &p;
  p.set_wait_kind(occam::WaitState::Kind::running);
  if (probe_ != nullptr) [[unlikely]] report_dispatch(p);
  if (p.priority() == Priority::low && !resumes_interrupted) {
    // The deadline is the second timeslice tick after the process took the CPU from the low
    // queue. An interrupted process that gets the CPU back keeps its deadline: the T800 counts
    // timeslice ticks while high-priority work runs (t800-timing.md §5, "one to two periods"),
    // so preemptions do not extend a low process's allowance.
    const std::int64_t period = facts::timeslice_ns * 1000;
    const std::int64_t now = kernel_.now().ps();
    timeslice_deadline_ = sim::Time::at(sim::Duration::ps(
        (now / period + facts::timeslice_ticks_to_yield) * period));
  }
  p.charge(latency_cycles);
  return start_burst(p, direct);
}

bool Processor::dispatch_next(bool direct) {
  if (!ready_[0].empty()) {
    Process* p = ready_[0].front();
    ready_[0].pop_front();
    // The interrupt latency is paid once, by the process that preempts (t800-timing.md §5: the
    // low process's state is saved when it is interrupted); a high process that follows it from
    // the queue is an ordinary hi -> hi switch.
    return dispatch(*p, std::exchange(preempt_latency_due_, false) ? facts::preempt_latency_cycles : 0, false, direct);
  }
  if (interrupted_ != nullptr) return dispatch(*std::exchange(interrupted_, nullptr), 0, true, direct);
  if (!ready_[1].empty()) {
    Process* p = ready_[1].front();
    ready_[1].pop_front();
    return dispatch(*p, 0, false, direct);
  }
  if (probe_ != nullptr) [[unlikely]] report_idle();
  return false;
}

// --- the probe ------------------------------------------------------------------------------

void Processor::report_dispatch(const Process& p) const { probe_->dispatch(name_, p, p.priority(), kernel_.now()); }
void Processor::report_block(const Process& p) const { probe_->block(name_, p, p.priority(), kernel_.now()); }
void Processor::report_idle() const { probe_->idle(name_, kernel_.now()); }
void Processor::report_burst(const Process& p, sim::Time start, sim::Time end) const {
  if (end > start) probe_->burst(name_, p, start, end);
}

// --- occam::Scheduler -------------------------------------------------------------------------

std::coroutine_handle<> Processor::spend(Process& p, std::coroutine_handle<> h) {
  p.set_resume_point(h);
  if (p.yield_requested()) {
    // A high-priority process became ready while p (low) was running its code.
    p.request_yield(false);
    interrupt_current();
    preempt_latency_due_ = true;
    return switch_to_next();
  }
  if (p.priority() == Priority::low && !ready_[1].empty() && kernel_.now() >= timeslice_deadline_) {
    p.set_wait_kind(occam::WaitState::Kind::ready);
    ready_[1].push_back(&p);
    current_ = nullptr;
    ++timeslices_;
    return switch_to_next();
  }
  return start_burst(p, true) ? h : std::noop_coroutine();
}

bool Processor::spend_now(Process& p) {
  if (current_ != &p || in_burst_) return false;
  const std::uint64_t cycles = p.pending();
  const sim::Time start = kernel_.now();
  const sim::Duration d = clock_.cycles(cycles);
  // Another low-priority process waits: this burst must not reach the timeslice deadline
  // (spend would then timeslice it, or its burst end would come at the deadline).
  if (p.priority() == Priority::low && !ready_[1].empty() && !(direct_switches_ && start + d <= timeslice_deadline_)) {
    return false;
  }
  if (!kernel_.try_advance(start + d)) return false;
  p.take_pending();
  p.busy_cycles += cycles;
  busy_[index_of(p.priority())] += d;
  if (probe_ != nullptr) [[unlikely]] report_burst(p, start, start + d);
  return true;
}

std::coroutine_handle<> Processor::block(Process& p, std::coroutine_handle<> h) {
  p.set_resume_point(h);
  p.request_yield(false);
  current_ = nullptr;
  if (probe_ != nullptr) [[unlikely]] report_block(p);
  return switch_to_next();
}

void Processor::make_ready(Process& p) {
  p.set_wait_kind(occam::WaitState::Kind::ready);
  if (current_ == nullptr) {
    dispatch(p, 0);
    return;
  }
  if (p.priority() == Priority::high && current_->priority() == Priority::low) {
    if (in_burst_) {
      interrupt_current();
      dispatch(p, facts::preempt_latency_cycles);
    } else {
      // The low-priority process is executing its code at this instant: it gives way at its
      // next point of spending, with its pending cycles kept.
      current_->request_yield(true);
      ready_[0].push_back(&p);
    }
    return;
  }
  const bool first_low_waiter = p.priority() == Priority::low && ready_[1].empty();
  ready_[index_of(p.priority())].push_back(&p);
  if (first_low_waiter && in_burst_ && current_->priority() == Priority::low) {
    // Someone now waits for the CPU: the running burst may have to end at the timeslice.
    ++burst_epoch_;
    schedule_burst_end();
  }
}

void Processor::continue_after(Process& p, Process& ending) {
  if (current_ != &ending || p.priority() != ending.priority()) {
    make_ready(p);
    return;
  }
  p.set_wait_kind(occam::WaitState::Kind::ready);
  ReadyQueue& queue = ready_[index_of(p.priority())];
  const bool first_low_waiter = p.priority() == Priority::low && queue.empty();
  queue.push_front(&p);
  if (first_low_waiter && in_burst_) {
    ++burst_epoch_;
    schedule_burst_end();
  }
}

void Processor::make_ready_after_instant(Process& p) {
  if (woken_by_links_.empty()) kernel_.call_late_at(kernel_.now(), &on_instant_end, this);
  woken_by_links_.push_back(&p);
}

void Processor::on_instant_end(void* self, std::uint64_t) {
  auto& cpu = *static_cast<Processor*>(self);
  auto& woken = cpu.woken_by_links_;
  if (woken.size() > 1) {
    std::sort(woken.begin(), woken.end(), [](const Process* x, const Process* y) { return x->slot < y->slot; });
  }
  // make_ready only queues or dispatches: nothing here adds to woken. A process that takes the
  // idle CPU with nothing to spend would resume by an event now, the next to run (ordinary
  // events come before the remaining late ones): it resumes here instead, in the same order,
  // without the event (schedule_burst_end leaves such a burst to this function). With direct
  // switches, so does one whose burst ends before anything else happens: this is the event's
  // last act, so nothing can come between.
  cpu.ending_instant_ = true;
  for (Process* p : woken) {
    const auto kind = p->wait_state().kind;
    // An ALT's wake was decided when its guard became ready (alt_guard_ready, which also made
    // its state Ready, so no other wake-up comes for it).
    if (kind == occam::WaitState::Kind::ready || kind == occam::WaitState::Kind::running) continue;
    cpu.make_ready(*p);
  }
  cpu.ending_instant_ = false;
  woken.clear();
  if (!std::exchange(cpu.burst_deferred_, false) || !cpu.in_burst_) return;
  if (cpu.burst_end_ == cpu.kernel_.now() || cpu.advance_to_burst_end()) {
    on_burst_end(&cpu, 0);
    return;
  }
  cpu.schedule_burst_end();
}

std::coroutine_handle<> Processor::terminate(Process& p) {
  current_ = nullptr;
  processes_.remove(p);
  return switch_to_next();
}

std::uint32_t Processor::timer(Priority pri) const {
  const std::int64_t tick_ps = (pri == Priority::high ? facts::timer0_tick_ns : facts::timer1_tick_ns) * 1000;
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(kernel_.now().ps() / tick_ps));
}

sim::Time Processor::time_after(Priority pri, std::uint32_t t) const {
  const std::int64_t tick_ps = (pri == Priority::high ? facts::timer0_tick_ns : facts::timer1_tick_ns) * 1000;
  const std::int64_t now_ticks = kernel_.now().ps() / tick_ps;
  // The first clock value AFTER t is t + 1; find it at or after now, modulo 2^32.
  const auto delta = static_cast<std::int32_t>(t + 1 - static_cast<std::uint32_t>(now_ticks));
  if (delta <= 0) return kernel_.now();
  return sim::Time::at(sim::Duration::ps((now_ticks + delta) * tick_ps));
}

void Processor::wake_at(sim::Time t, Process& p) {
  ++p.wake_epoch;
  const std::uint64_t arg = (static_cast<std::uint64_t>(p.slot) << 32) | p.wake_epoch;
  kernel_.call_at(t, &on_wake, this, arg);
}

void Processor::cancel_wake(Process& p) { ++p.wake_epoch; }

void Processor::on_wake(void* self, std::uint64_t arg) {
  auto& cpu = *static_cast<Processor*>(self);
  const auto slot = static_cast<std::uint32_t>(arg >> 32);
  const auto epoch = static_cast<std::uint32_t>(arg);
  Process* live = cpu.processes_.at(slot);
  if (live == nullptr) return;
  Process& p = *live;
  const auto kind = p.wait_state().kind;
  if (p.wake_epoch != epoch) return;
  if (kind == occam::WaitState::Kind::timer || (kind == occam::WaitState::Kind::alt && p.alt_guard_ready())) {
    cpu.make_ready(p);
  }
}

// Instruction sequences for the occam primitives (docs/cost-model.md, "channels, ALT, PAR").
namespace {
// A PAR branch's workspace offset from its parent's, as `ldlp -k; startp` loads it: any offset
// from -1 to -256 needs one nfix (t800-timing.md §1).
constexpr std::int64_t kBranchWorkspaceOffset = -4;

constexpr Cost operation_cost(occam::Operation op, std::uint32_t bytes) {
  using occam::Operation;
  const auto c = [](Instr i, std::int64_t operand = 0) { return Cost::of(i, operand); };
  const Cost setup = c(Instr::ldlp) + c(Instr::ldl) + c(Instr::ldc, bytes);
  switch (op) {
    case Operation::output:
      if (bytes == 4) return c(Instr::ldl) + c(Instr::ldl) + c(Instr::outword);
      return setup + c(Instr::out_base) + Cost::copy(words(bytes));
    case Operation::input: return setup + c(Instr::in_base) + Cost::copy(words(bytes));
    case Operation::alt_start: return c(Instr::alt);
    case Operation::timer_alt_start: return c(Instr::talt);
    case Operation::enable_channel_ready: return c(Instr::ldl) + c(Instr::ldc) + c(Instr::enbc_ready);
    case Operation::enable_channel_not_ready: return c(Instr::ldl) + c(Instr::ldc) + c(Instr::enbc_not_ready);
    case Operation::enable_timer: return c(Instr::ldl) + c(Instr::ldc) + c(Instr::enbt);
    case Operation::enable_skip: return c(Instr::ldc) + c(Instr::enbs);
    case Operation::alt_wait_ready: return c(Instr::altwt_ready);
    case Operation::alt_wait_block: return c(Instr::altwt_wait);
    case Operation::timer_alt_wait_ready: return c(Instr::taltwt_ready);
    case Operation::timer_alt_wait_block: return c(Instr::taltwt_wait);
    case Operation::disable_channel: return c(Instr::ldc) + c(Instr::ldc) + c(Instr::ldl) + c(Instr::disc);
    case Operation::disable_timer: return c(Instr::ldc) + c(Instr::ldc) + c(Instr::ldl) + c(Instr::dist);
    case Operation::disable_skip: return c(Instr::ldc) + c(Instr::ldc) + c(Instr::diss);
    case Operation::alt_end: return c(Instr::altend);
    case Operation::timer_read: return c(Instr::ldtimer) + c(Instr::stl);
    case Operation::timer_wait_past: return c(Instr::ldl) + c(Instr::tin_past);
    case Operation::timer_wait_block: return c(Instr::ldl) + c(Instr::tin_wait);
    // occ21 -t800 (occ21-asm on a PAR of 2 and of 3 branches): `ldc n; stl count; ldc join -
    // here; ldpi; stl label` once, then `ldc code; ldlp -k; startp` for every branch but the
    // first, which the parent runs itself, and `ldlp label; endp` at the end of every branch. A
    // branch's workspace lies below the parent's, so its ldlp offset is negative: one nfix for
    // offsets down to -256 (kBranchWorkspaceOffset). Jump offsets are taken as short, as
    // everywhere in the SDK (docs/cost-model.md); KRoC's getpas is not T800 code.
    case Operation::par_start: return c(Instr::ldc) + c(Instr::ldc) + c(Instr::stl) + c(Instr::stl) + c(Instr::ldpi);
    case Operation::start_process:
      return c(Instr::ldc) + c(Instr::ldlp, kBranchWorkspaceOffset) + c(Instr::startp);
    case Operation::end_process: return c(Instr::ldlp) + c(Instr::endp);
    // A link channel: the same sequence, with the CPU's part of the instruction only (the link
    // engine moves the words: cost_table.hpp, "in (link channel)").
    case Operation::link_output:
      if (bytes == 4) return c(Instr::ldl) + c(Instr::ldl) + c(Instr::outword_link);
      return setup + c(Instr::out_link);
    case Operation::link_input: return setup + c(Instr::in_link);
  }
  return Cost{};
}

// The sequences without a message, looked up: they are charged at every ALT, timer and PAR.
constexpr std::size_t kOperations = static_cast<std::size_t>(occam::Operation::link_input) + 1;
constexpr auto kOperationCosts = [] {
  std::array<Cost, kOperations> t{};
  for (std::size_t i = 0; i < kOperations; ++i) t[i] = operation_cost(static_cast<occam::Operation>(i), 0);
  return t;
}();
}  // namespace

std::uint32_t Processor::cycles(occam::Operation op, std::uint32_t bytes) const {
  using occam::Operation;
  const Cost c = op == Operation::output || op == Operation::input || op == Operation::link_output || op == Operation::link_input
                     ? operation_cost(op, bytes)
                     : kOperationCosts[static_cast<std::size_t>(op)];
  if (memory_.all_onchip()) [[likely]] return static_cast<std::uint32_t>(c.cycles());
  // External memory (docs/cost-model.md, "External memory"): the sequence's data words in an
  // external workspace, and its instruction fetches from external code, a word of 4 bytes each.
  fetch_bytes_ += c.code_bytes();
  const std::uint32_t fetches = fetch_bytes_ / static_cast<std::uint32_t>(facts::fetch_bytes);
  fetch_bytes_ %= static_cast<std::uint32_t>(facts::fetch_bytes);
  return static_cast<std::uint32_t>(c.cycles() + c.data_words() * memory_.data_extra() + fetches * memory_.fetch_extra());
}

}  // namespace t800emu::t800
