#pragma once
// The T800 process scheduler (t800-timing.md §5, §8): two run queues (high and low priority), a
// high-priority process preempting a low-priority one, low-priority timeslicing, timer 0 and
// timer 1 with their queues. CPU time is spent in bursts: a process charges cycles as its costed
// code runs and spends them at the next point where time matters (mame's execute_run budget,
// without an event per instruction). A burst interrupted by a high-priority process keeps its
// remaining cycles and resumes first when no high-priority work is left (the T800 saves one
// interrupted low-priority process, databook §1.4).
#include <coroutine>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/occam/process_table.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/memory.hpp"
#include "emulator/t800/memory_use.hpp"
#include "emulator/t800/ready_queue.hpp"

namespace t800emu::t800 {

using occam::Priority;
using occam::Process;

class Processor final : public occam::Scheduler {
 public:
  Processor(sim::Kernel& k, std::string name, Clock clock, MemoryConfig memory = {});
  ~Processor() override;

  sim::Kernel& kernel() override { return kernel_; }
  const std::string& name() const override { return name_; }
  const Clock& clock() const { return clock_; }
  // The memory layout, with `use` pointing at this processor's memory map.
  const MemoryConfig& memory() const { return memory_; }
  const MemoryUse& memory_use() const { return memory_use_; }

  Process& create(std::string name, Priority pri) override;
  Process& create(occam::BranchName name, Priority pri) override;
  void start(Process& p, sim::Task body) override;
  // create + start in one.
  Process& run(std::string name, Priority pri, sim::Task body);

  std::coroutine_handle<> spend(Process& p, std::coroutine_handle<> h) override;
  bool spend_now(Process& p) override;
  std::coroutine_handle<> block(Process& p, std::coroutine_handle<> h) override;
  void make_ready(Process& p) override;
  void make_ready_after_instant(Process& p) override;
  void continue_after(Process& p, Process& ending) override;
  std::coroutine_handle<> terminate(Process& p) override;
  std::uint32_t timer(Priority pri) const override;
  sim::Time time_after(Priority pri, std::uint32_t t) const override;
  std::uint32_t cycles(occam::Operation op, std::uint32_t bytes = 0) const override;
  void wake_at(sim::Time t, Process& p) override;
  void cancel_wake(Process& p) override;

  // Direct switches (the default): when a process deschedules or is timesliced and the next
  // one's burst can end before anything else in the network happens, the CPU passes to it by
  // symmetric transfer, without a kernel event (architecture.md, "Execution"). Off, every
  // dispatch waits for its burst's end event: the reference the differential tests compare
  // against. Times are the same either way.
  void set_direct_switches(bool on) { direct_switches_ = on; }
  bool direct_switches() const { return direct_switches_; }

  // Observations for reports.
  sim::Duration busy(Priority pri) const { return busy_[pri == Priority::high ? 0 : 1]; }
  sim::Duration busy() const { return busy_[0] + busy_[1]; }
  std::uint64_t preemptions() const { return preemptions_; }
  std::uint64_t timeslices() const { return timeslices_; }
  // Live processes (not yet ended), in creation order.
  std::vector<const Process*> processes() const;

 private:
  static void on_burst_end(void* self, std::uint64_t);
  static void on_wake(void* self, std::uint64_t arg);
  static void on_instant_end(void* self, std::uint64_t);
  static std::string task_name(const void* process);  // "cpu:name", for failures

  // Each returns whether the burst it started has already ended (a direct switch: the caller
  // resumes the process), which it tries only when `direct` (the caller can transfer to it).
  bool dispatch(Process& p, std::uint64_t latency_cycles, bool resumes_interrupted = false, bool direct = false);
  bool dispatch_next(bool direct = false);
  bool start_burst(Process& p, bool direct = false);
  // dispatch_next(true), as the coroutine to transfer to.
  std::coroutine_handle<> switch_to_next();
  void schedule_burst_end();
  // When the current burst's end event would run: at its end, or at the timeslice deadline (not
  // before now) if another low-priority process waits.
  sim::Time burst_stop() const;
  // A direct switch's test: nothing cuts the burst short and nothing in the network comes
  // before its end, so the clock moves there now (Kernel::try_advance) instead of by its event.
  bool advance_to_burst_end();
  void interrupt_current();  // a high-priority process takes the CPU from a low-priority one
  void account_burst();
  // The probe's reports: out of line and cold, so that with the probe off each place that
  // reports costs a test of probe_ and little else (architecture.md, "Probes").
  [[gnu::cold, gnu::noinline]] void report_dispatch(const Process& p) const;
  [[gnu::cold, gnu::noinline]] void report_block(const Process& p) const;
  [[gnu::cold, gnu::noinline]] void report_burst(const Process& p, sim::Time start, sim::Time end) const;
  [[gnu::cold, gnu::noinline]] void report_idle() const;

  sim::Kernel& kernel_;
  std::string name_;
  Clock clock_;
  MemoryUse memory_use_;
  MemoryConfig memory_;
  mutable std::uint32_t fetch_bytes_ = 0;  // code bytes of the sequences below one fetch, carried

  occam::ProcessTable processes_;
  std::vector<Process*> woken_by_links_;  // at this instant, made ready at its end
  bool ending_instant_ = false;            // on_instant_end is making them ready
  bool burst_deferred_ = false;            // the current burst's end event is on_instant_end's to schedule

  Process* current_ = nullptr;      // holds the CPU (running its code, or spending a burst)
  Process* interrupted_ = nullptr;  // the low-priority process a high one preempted
  bool preempt_latency_due_ = false;  // the next high dispatch is the preemption itself
  ReadyQueue ready_[2];             // [0] high, [1] low
  bool in_burst_ = false;
  bool direct_switches_ = true;
  sim::Time burst_start_, burst_end_;
  std::uint64_t burst_epoch_ = 0;   // guards the pending burst-end event
  sim::Time timeslice_deadline_;    // when the current low-priority process must yield

  sim::Duration busy_[2];
  std::uint64_t preemptions_ = 0;
  std::uint64_t timeslices_ = 0;
};

}  // namespace t800emu::t800
