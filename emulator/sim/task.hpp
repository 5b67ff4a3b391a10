#pragma once
// The coroutine type every emulated process and sub-process is written as.
//
// Coroutine rules (style habit 5):
//  - A Task starts suspended. Top-level tasks are handed to Kernel::spawn, which owns the frame
//    from then on and destroys it as soon as the task ends; a Task that is co_awaited is owned by
//    the awaiting expression and runs at once (symmetric transfer), resuming the awaiter when it
//    finishes.
//  - So nothing may resume a frame after its task has ended: an event that resumes a coroutine
//    is scheduled only while that coroutine waits for it, and events that may outlive the wait
//    call a scheduler that checks a guard (burst epoch, wake epoch by slot), never a handle.
//  - An exception escaping a task is stored in its promise. An awaited task rethrows it in the
//    awaiter; a top-level task's exception leaves Kernel::run() as a ProcessError naming it.
//  - Coroutines take their parameters by value (or by reference to objects that outlive the
//    run, such as processors and channels); never write a capturing lambda as a coroutine.
//  - Frames die before anything they reference. A task that never ends (blocked at a deadlock
//    or the time bound) keeps its frame until Kernel::destroy_unfinished(), which ~Kernel
//    calls, too late for a kernel declared before what its frames use. So whoever owns the
//    kernel together with such objects calls destroy_unfinished() before destroying them:
//    ~net::Network does so first, before its links, processors, processes and environment go;
//    an owner of channels or records that are destroyed before the Network (a program instance
//    declared after it, say) must call network.kernel().destroy_unfinished() before them.
#include <array>
#include <coroutine>
#include <cstddef>
#include <exception>
#include <new>
#include <utility>

namespace t800emu::sim {

class Kernel;

// Coroutine frames come and go at every channel operation (each awaited Task is one frame), so
// they are recycled per size class instead of going to malloc each time: for speed only. Freed
// frames stay on their thread's lists until the thread ends.
class FramePool {
 public:
  static void* allocate(std::size_t n) {
    if (n > kLargest) return ::operator new(n);
    Node*& head = lists().heads[n / kGrain];
    if (head == nullptr) return ::operator new((n / kGrain + 1) * kGrain);
    Node* f = head;
    head = f->next;
    return f;
  }
  static void release(void* p, std::size_t n) noexcept {
    if (n > kLargest) {
      ::operator delete(p);
      return;
    }
    Node*& head = lists().heads[n / kGrain];
    head = ::new (p) Node{head};
  }

 private:
  static constexpr std::size_t kGrain = 16, kLargest = 2048;
  struct Node {
    Node* next;
  };
  struct Lists {
    std::array<Node*, kLargest / kGrain + 1> heads{};
    Lists() = default;
    Lists(const Lists&) = delete;
    Lists& operator=(const Lists&) = delete;
    ~Lists() {
      for (Node*& h : heads) {
        while (h != nullptr) ::operator delete(std::exchange(h, h->next));
      }
    }
  };
  static Lists& lists() {
    thread_local Lists l;
    return l;
  }
};

class [[nodiscard]] Task {
 public:
  struct promise_type;
  using Handle = std::coroutine_handle<promise_type>;

  struct FinalAwaiter {
    bool await_ready() const noexcept { return false; }
    std::coroutine_handle<> await_suspend(Handle h) noexcept;
    void await_resume() const noexcept {}
  };

  struct promise_type {
    std::coroutine_handle<> continuation;  // the awaiting coroutine, if awaited
    std::exception_ptr error;
    Kernel* owner = nullptr;  // set by Kernel::spawn for top-level tasks
    std::size_t slot = 0;     // the owner's index for this task

    static void* operator new(std::size_t n) { return FramePool::allocate(n); }
    static void operator delete(void* p, std::size_t n) noexcept { FramePool::release(p, n); }

    Task get_return_object() { return Task{Handle::from_promise(*this)}; }
    std::suspend_always initial_suspend() noexcept { return {}; }
    FinalAwaiter final_suspend() noexcept { return {}; }
    void return_void() noexcept {}
    void unhandled_exception() noexcept { error = std::current_exception(); }
  };

  Task() = default;  // no coroutine: a place for one, filled later (awaiting it does nothing)
  Task(Task&& o) noexcept : h_(std::exchange(o.h_, {})) {}
  Task& operator=(Task&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, {});
    }
    return *this;
  }
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  ~Task() { reset(); }

  // Awaiting a task runs it as a sub-process of the awaiter.
  bool await_ready() const noexcept { return !h_ || h_.done(); }
  std::coroutine_handle<> await_suspend(std::coroutine_handle<> awaiter) noexcept {
    h_.promise().continuation = awaiter;
    return h_;
  }
  void await_resume() {
    if (h_ && h_.promise().error) std::rethrow_exception(h_.promise().error);
  }

  Handle release() { return std::exchange(h_, {}); }

 private:
  explicit Task(Handle h) : h_(h) {}
  void reset() {
    if (h_) h_.destroy();
    h_ = {};
  }
  Handle h_;
};

}  // namespace t800emu::sim
