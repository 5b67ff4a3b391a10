#include "emulator/sim/kernel.hpp"

#include <algorithm>
#include <utility>

namespace t800emu::sim {

namespace {
void resume_handle(void* target, std::uint64_t) {
  std::coroutine_handle<>::from_address(target).resume();
}
}  // namespace

std::coroutine_handle<> Task::FinalAwaiter::await_suspend(Handle h) noexcept {
  auto& p = h.promise();
  if (p.continuation) return p.continuation;
  // A top-level task: the kernel destroys the frame now (it is suspended at its final point, so
  // this is allowed); nothing here may touch the frame afterwards.
  if (p.owner != nullptr) {
    Kernel& k = *p.owner;
    k.task_finished(p.slot);
    if (k.successor_) return std::exchange(k.successor_, {});
  }
  return std::noop_coroutine();
}

Kernel::~Kernel() { destroy_unfinished(); }

void Kernel::destroy_unfinished() {
  // By index, and each handle taken from its slot first: a destructor in a frame may use the
  // kernel (spawn, say) while this runs.
  for (std::size_t slot = 0; slot < spawned_.size(); ++slot) {
    if (!spawned_[slot].handle) continue;
    const Task::Handle h = std::exchange(spawned_[slot].handle, {});
    spawned_[slot].name.clear();
    free_slots_.push_back(slot);
    --live_;
    h.destroy();
  }
  heap_.clear();
  now_ordinary_ = {};
  now_late_ = {};
}

void Kernel::NowQueue::make_room() {
  if (head == 0 || 2 * head < events.size()) return;  // more than half is live: let it grow
  events.erase(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(head));
  head = 0;
}

void Kernel::push(const Event& e) {
  if (e.at == now_) {
    // Each FIFO holds events of one time only, so it stays in (time, sequence) order.
    NowQueue& q = (e.seq & kLate) == 0 ? now_ordinary_ : now_late_;
    if (q.empty() || q.events.back().at == now_) {
      q.push(e);
      return;
    }
  }
  heap_push(e);
}

// Hole-based sift up and down in a 4-ary heap: fewer levels than a binary heap, and each level
// moves one event instead of swapping two. Sequence numbers are unique, so no two events tie.
void Kernel::heap_push(const Event& e) {
  std::size_t i = heap_.size();
  heap_.emplace_back();
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(e, heap_[parent])) break;
    heap_[i] = heap_[parent];
    i = parent;
  }
  heap_[i] = e;
}

void Kernel::heap_pop_into(Event& out) {
  out = heap_.front();
  const std::size_t n = heap_.size() - 1;
  if (n == 0) {
    heap_.pop_back();
    return;
  }
  const Event last = heap_.back();
  heap_.pop_back();
  std::size_t i = 0;
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t end = std::min(first + 4, n);
    for (std::size_t c = first + 1; c < end; ++c) {
      if (before(heap_[c], heap_[best])) best = c;
    }
    if (!before(heap_[best], last)) break;
    heap_[i] = heap_[best];
    i = best;
  }
  heap_[i] = last;
}

void Kernel::resume_at(Time t, std::coroutine_handle<> h, Guard g) {
  push(Event{t, next_seq_++, &resume_handle, h.address(), 0, g});
}

void Kernel::call_at(Time t, Callback fn, void* target, std::uint64_t arg, Guard g) {
  push(Event{t, next_seq_++, fn, target, arg, g});
}

void Kernel::call_late_at(Time t, Callback fn, void* target, std::uint64_t arg, Guard g) {
  push(Event{t, kLate | next_seq_++, fn, target, arg, g});
}

std::size_t Kernel::add_spawned(Spawned s) {
  if (!free_slots_.empty()) {
    const std::size_t slot = free_slots_.back();
    free_slots_.pop_back();
    spawned_[slot] = std::move(s);
    return slot;
  }
  spawned_.push_back(std::move(s));
  return spawned_.size() - 1;
}

void Kernel::spawn(Task task, Namer name, const void* context) {
  auto h = task.release();
  const std::size_t slot = add_spawned(Spawned{h, {}, name, context});
  h.promise().owner = this;
  h.promise().slot = slot;
  ++live_;
  resume_at(now_, h);
}

void Kernel::spawn(Task task, std::string name) {
  auto h = task.release();
  const std::size_t slot = add_spawned(Spawned{h, std::move(name)});
  h.promise().owner = this;
  h.promise().slot = slot;
  ++live_;
  resume_at(now_, h);
}

// A top-level task has ended: keep its exception for run(), free its frame and its slot. No
// event can still resume it or one of its sub-tasks: a scheduler resumes a process only from
// the point where it waits, and the lazy-cancel guards (burst epochs, wake epochs by slot)
// void the events it left behind without touching its frame.
void Kernel::task_finished(std::size_t slot) {
  Spawned& s = spawned_[slot];
  auto& p = s.handle.promise();
  if (p.error && !failure_) {
    failure_ = p.error;
    failed_name_ = s.namer != nullptr ? s.namer(s.context) : s.name;
  }
  s.handle.destroy();
  s.handle = {};
  s.name.clear();
  s.name.shrink_to_fit();
  free_slots_.push_back(slot);
  --live_;
}

Kernel::Outcome Kernel::run(Time limit) {
  stop_requested_ = false;
  limit_ = limit;
  Event e;
  while (pending()) {
    if (stop_requested_) return Outcome::stopped;
    // The first of the three fronts (an ordinary FIFO event comes before any late one).
    NowQueue* fifo = !now_ordinary_.empty() ? &now_ordinary_ : !now_late_.empty() ? &now_late_ : nullptr;
    if (fifo != nullptr && !heap_.empty() && before(heap_.front(), fifo->front())) fifo = nullptr;
    if ((fifo != nullptr ? fifo->front().at : heap_.front().at) > limit) {
      // Everything up to the limit has happened: the clock stands there (the FIFOs are empty,
      // as their events are at now_, which is not beyond the limit).
      now_ = std::max(now_, limit);
      limit_ = Time::max();
      return Outcome::time_limit;
    }
    if (fifo != nullptr) {
      fifo->pop_into(e);
    } else {
      heap_pop_into(e);
    }
    if (!e.guard.live()) continue;
    now_ = e.at;
    ++events_processed_;
    transfers_ = 0;
    {
      struct Phase {
        bool& in_ordinary;
        ~Phase() { in_ordinary = false; }  // also when the callback throws
      } phase{in_ordinary_event_};
      in_ordinary_event_ = (e.seq & kLate) == 0;
      e.fn(e.target, e.arg);
    }
    if (failure_) throw ProcessError(failed_name_, std::exchange(failure_, nullptr));
  }
  limit_ = Time::max();
  return unfinished() == 0 ? Outcome::finished : Outcome::idle;
}

}  // namespace t800emu::sim
