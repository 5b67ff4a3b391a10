#include "emulator/occam/process.hpp"

namespace t800emu::occam {

const char* to_string(WaitState::Kind k) {
  switch (k) {
    case WaitState::Kind::running: return "running";
    case WaitState::Kind::ready: return "ready";
    case WaitState::Kind::channel_input: return "input from channel";
    case WaitState::Kind::channel_output: return "output to channel";
    case WaitState::Kind::alt: return "ALT on";
    case WaitState::Kind::timer: return "timer";
    case WaitState::Kind::par_join: return "end of PAR";
  }
  return "?";
}

namespace {
// Suspends a fresh process until its processor dispatches it.
struct FirstDispatch {
  Process& p;
  bool await_ready() const noexcept { return false; }
  void await_suspend(std::coroutine_handle<> h) {
    p.set_resume_point(h);
    p.where().make_ready(p);
  }
  void await_resume() const noexcept {}
};
}  // namespace

sim::Task run_process(Process& p, sim::Task body) {
  co_await FirstDispatch{p};
  co_await body;
  co_await p.spend();
  p.set_finished();
  sim::Kernel& k = p.where().kernel();
  k.hand_over_at_end(p.where().terminate(p));  // p is gone: touch nothing of it from here
}

}  // namespace t800emu::occam
