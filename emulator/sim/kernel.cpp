#include "emulator/sim/kernel.hpp"

#include <algorithm>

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
  if (p.owner != nullptr) p.owner->task_finished(p.slot);
  return std::noop_coroutine();
}

Kernel::~Kernel() {
  for (auto& s : spawned_) {
    if (s.handle) s.handle.destroy();
  }
}

void Kernel::push(Event e) {
  queue_.push_back(e);
  std::push_heap(queue_.begin(), queue_.end(), Later{});
}

void Kernel::resume_at(Time t, std::coroutine_handle<> h, Guard g) {
  push(Event{t, next_seq_++, &resume_handle, h.address(), 0, g});
}

void Kernel::call_at(Time t, Callback fn, void* target, std::uint64_t arg, Guard g) {
  push(Event{t, next_seq_++, fn, target, arg, g});
}

void Kernel::spawn(Task task, std::string name) {
  auto h = task.release();
  std::size_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
    spawned_[slot] = Spawned{h, std::move(name)};
  } else {
    slot = spawned_.size();
    spawned_.push_back(Spawned{h, std::move(name)});
  }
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
    failed_name_ = s.name;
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
  while (!queue_.empty()) {
    if (stop_requested_) return Outcome::stopped;
    if (queue_.front().at > limit) {
      limit_ = Time::max();
      return Outcome::time_limit;
    }
    std::pop_heap(queue_.begin(), queue_.end(), Later{});
    Event e = queue_.back();
    queue_.pop_back();
    if (!e.guard.live()) continue;
    now_ = e.at;
    ++events_processed_;
    e.fn(e.target, e.arg);
    if (failure_) {
      auto f = std::exchange(failure_, nullptr);
      try {
        std::rethrow_exception(f);
      } catch (const std::exception& ex) {
        throw ProcessError(failed_name_, ex.what());
      } catch (...) {
        throw ProcessError(failed_name_, "unknown exception");
      }
    }
  }
  limit_ = Time::max();
  return unfinished() == 0 ? Outcome::finished : Outcome::idle;
}

}  // namespace t800emu::sim
