#pragma once
// The discrete-event kernel: one queue of events in a total order, (time, sequence), so that the
// same input always runs the same way (architecture.md §2). It knows nothing of the T800.
#include <coroutine>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "emulator/sim/process_error.hpp"
#include "emulator/sim/task.hpp"
#include "emulator/sim/time.hpp"

namespace t800emu::sim {

// Cancellation is lazy (as SystemC's sc_event::cancel): an event may carry a guard, a counter
// owned by whoever scheduled it; the event fires only if the counter still holds the value it
// had when the event was scheduled. Bumping the counter cancels every event guarded by it.
struct Guard {
  const std::uint64_t* counter = nullptr;
  std::uint64_t expected = 0;
  bool live() const { return counter == nullptr || *counter == expected; }
};

class Kernel {
 public:
  using Callback = void (*)(void* target, std::uint64_t arg);

  enum class Outcome {
    finished,    // every spawned task ran to its end
    idle,        // nothing left to do but some tasks never finished: they are blocked
    time_limit,  // the next event lies beyond the limit given to run()
    stopped,     // stop() was called
  };

  Kernel() = default;
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;
  ~Kernel();

  Time now() const { return now_; }

  void resume_at(Time t, std::coroutine_handle<> h, Guard g = {});
  void call_at(Time t, Callback fn, void* target, std::uint64_t arg = 0, Guard g = {});
  // Like call_at, but the event runs after the call_at/resume_at events at t, whenever those
  // were scheduled: it runs only when no ordinary event at t is queued (one that a late event
  // schedules for t runs before the remaining late ones). Late events at one instant run in
  // the order they were scheduled. For decisions that must see everything that happens at an
  // instant, whatever the order of its events: a link wire choosing between an ack and a data
  // packet ready at the same time.
  void call_late_at(Time t, Callback fn, void* target, std::uint64_t arg = 0, Guard g = {});
  // Whether every ordinary event at now() has run: false inside an ordinary event, and
  // otherwise true unless one at now() is still queued (after stop(), say).
  bool ordinary_events_done() const {
    if (in_ordinary_event_ || !now_ordinary_.empty()) return false;
    return heap_.empty() || heap_.front().at != now_ || (heap_.front().seq & kLate) != 0;
  }

  // Takes ownership of a top-level task; it first runs at the current time, in spawn order.
  // The frame is destroyed as soon as the task ends (its exception, if any, kept for run()), so
  // a program that starts processes for ever (a PAR in a loop) runs in bounded memory.
  void spawn(Task task, std::string name);
  // The same, with the name made only if the task fails (name(context), called while the task
  // ends): processes start at every PAR, and most never need a name.
  using Namer = std::string (*)(const void* context);
  void spawn(Task task, Namer name, const void* context);

  // The coroutine to run, by symmetric transfer, once the top-level task now ending has been
  // destroyed: a task's last act, such as handing its CPU to the next process (a direct
  // switch; occam::run_process). Cleared as it is taken.
  void hand_over_at_end(std::coroutine_handle<> next) { successor_ = next; }

  // Runs events up to and including `limit`; throws ProcessError if a task throws. When it
  // returns time_limit, now() is the limit (every event up to it has run, none after).
  Outcome run(Time limit = Time::max());
  void stop() { stop_requested_ = true; }

  // Moves the clock to t at once if no event could come before it (the queue's next event is
  // later than t, t is within the run's limit and stop() was not called): a burst of CPU time
  // with nothing to interfere needs no event, and gives the same times as if it had one. What
  // runs next stands for that event, an ordinary one (ordinary_events_done() is false), even
  // when the caller is a late event.
  bool try_advance(Time t) {
    if (t > limit_ || stop_requested_ || !now_ordinary_.empty() || !now_late_.empty() ||
        (!heap_.empty() && heap_.front().at <= t)) {
      return false;
    }
    now_ = t;
    in_ordinary_event_ = true;
    return true;
  }

  // Direct transfers (one coroutine handing over to another by symmetric transfer instead of by
  // an event, t800::Processor's direct switches) are counted from the event that began them.
  // Symmetric transfer keeps the stack flat only where the compiler makes it a tail call, which
  // GCC does when optimising and not at -O0: a chain that could run for ever (a ring of processes
  // on one CPU with nothing else due) takes an event every kMaxTransfers hand-overs, and so stays
  // within a bounded stack in every build. The event path gives the same times.
  static constexpr unsigned kMaxTransfers = 128;
  bool may_transfer() const { return transfers_ < kMaxTransfers; }
  void count_transfer() { ++transfers_; }

  // Destroys the frame of every top-level task that has not ended (blocked at a deadlock or
  // the time bound), and drops every pending event, as some would resume those frames: the run
  // cannot go on (a later run() finds nothing to do). Calling it again does nothing. ~Kernel
  // calls it, but an owner must call it sooner when a frame may reference what it destroys
  // before the kernel (task.hpp, "Coroutine rules"): net::Network does, before its members go.
  void destroy_unfinished();

  std::size_t unfinished() const { return live_; }
  // Frames of top-level tasks alive now (spawned, not yet ended), and the bookkeeping slots held
  // for them (reused as tasks end): both stay bounded when processes end as fast as they start.
  std::size_t live_frames() const { return live_; }
  std::size_t frame_slots() const { return spawned_.size(); }
  std::uint64_t events_processed() const { return events_processed_; }
  // Events the queue's storage can hold without growing: it follows the events queued at once,
  // not the events run (an instant of a million zero-time rendezvous stays small).
  std::size_t queued_capacity() const {
    return heap_.capacity() + now_ordinary_.events.capacity() + now_late_.events.capacity();
  }

  // co_await kernel.delay(d): resume after d of simulated time.
  struct DelayAwaiter {
    Kernel& k;
    Duration d;
    bool await_ready() const noexcept { return d <= Duration{}; }
    void await_suspend(std::coroutine_handle<> h) { k.resume_at(k.now() + d, h); }
    void await_resume() const noexcept {}
  };
  DelayAwaiter delay(Duration d) { return {*this, d}; }

 private:
  friend struct Task::FinalAwaiter;
  struct Event {
    Time at;
    std::uint64_t seq;
    Callback fn;
    void* target;
    std::uint64_t arg;
    Guard guard;
  };
  // The kernel's total order of events: (time, sequence number). A late event's sequence
  // number has kLate set, so it comes after every ordinary event at its time.
  static constexpr std::uint64_t kLate = std::uint64_t{1} << 63;
  static bool before(const Event& a, const Event& b) { return a.at != b.at ? a.at < b.at : a.seq < b.seq; }
  struct Spawned {
    Task::Handle handle;
    std::string name;
    Namer namer = nullptr;  // if set, makes the name from context instead
    const void* context = nullptr;
  };
  std::size_t add_spawned(Spawned s);

  // Events scheduled for the time the clock stands at, in the order scheduled; emptied (and so
  // holding one time only) before the clock moves on. An instant can run for ever (zero-time
  // rendezvous on the Environment), so the consumed events are dropped, not only at its end:
  // when the vector is full and they fill half of it, the rest moves to the front instead of
  // the vector growing. It grows only when more than half of it is live, so its capacity stays
  // below four times the most events queued at once; each move of m events follows at least m
  // pops, so the cost per event stays constant, and only on a push that would reallocate.
  struct NowQueue {
    std::vector<Event> events;
    std::size_t head = 0;  // the first unprocessed event
    bool empty() const { return head == events.size(); }
    const Event& front() const { return events[head]; }
    void push(const Event& e) {
      if (events.size() == events.capacity()) [[unlikely]] make_room();
      events.push_back(e);
    }
    void make_room();  // out of line: push's common path stays as short as a plain push_back
    void pop_into(Event& out) {
      out = events[head++];
      if (head == events.size()) {
        events.clear();
        head = 0;
      }
    }
  };

  void push(const Event& e);
  void heap_push(const Event& e);
  void heap_pop_into(Event& out);  // removes the heap's first event
  bool pending() const { return !now_ordinary_.empty() || !now_late_.empty() || !heap_.empty(); }
  void task_finished(std::size_t slot);

  Time now_;
  Time limit_ = Time::max();
  std::uint64_t next_seq_ = 0;
  std::uint64_t events_processed_ = 0;
  // The queue is split in three, for speed only: ordinary events scheduled for the current
  // time while the clock stands at it go to now_ordinary_, late ones to now_late_ (FIFOs: their
  // sequence numbers rise, and every event of the same kind in heap_ at that time was scheduled
  // earlier, so has a lower one); all others go to heap_, a 4-ary min-heap by (time, sequence).
  // run() always takes the first of the three fronts, so the order is exactly (time, sequence)
  // as with one heap.
  std::vector<Event> heap_;
  NowQueue now_ordinary_, now_late_;
  std::vector<Spawned> spawned_;          // a null handle marks a free slot
  std::vector<std::size_t> free_slots_;   // slots of ended tasks, reused by spawn
  std::size_t live_ = 0;
  std::coroutine_handle<> successor_;  // hand_over_at_end
  std::exception_ptr failure_;
  std::string failed_name_;
  unsigned transfers_ = 0;  // direct transfers since the current event began
  bool stop_requested_ = false;
  bool in_ordinary_event_ = false;
};

}  // namespace t800emu::sim
