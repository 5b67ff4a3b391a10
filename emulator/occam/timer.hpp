#pragma once
// occam TIMER: `tim ? t` reads the clock of the process's priority (timer 0 at high priority,
// 1 us a tick; timer 1 at low priority, 64 us a tick); `tim ? AFTER t` waits until the clock is
// AFTER t, i.e. (clock MINUS t) > 0 as a signed 32-bit value (occam 2 reference manual).
#include <cstdint>

#include "emulator/occam/process.hpp"

namespace t800emu::occam {

// Modular comparison of transputer clock values.
constexpr bool after(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::int32_t>(a - b) > 0;
}

class Timer {
 public:
  // tim ? t : spends pending cycles first, so the value read is the time the ldtimer executes.
  // An awaiter, not a Task: timer reads sit in the controller's inner loop (no frame to allocate).
  struct ReadAwaiter {
    Process& p;
    std::uint32_t& t;
    bool await_ready() {
      p.charge(Operation::timer_read);
      return p.spend().await_ready();
    }
    std::coroutine_handle<> await_suspend(std::coroutine_handle<> h) { return p.where().spend(p, h); }
    void await_resume() { t = p.where().timer(p.priority()); }
  };
  static ReadAwaiter read(Process& p, std::uint32_t& t) { return {p, t}; }
  static sim::Task wait_after(Process& p, std::uint32_t t);
};

}  // namespace t800emu::occam
