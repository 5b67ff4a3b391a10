#include "emulator/occam/timer.hpp"

namespace t800emu::occam {

sim::Task Timer::wait_after(Process& p, std::uint32_t t) {
  co_await p.spend();  // tin looks at the clock when it executes
  auto& where = p.where();
  if (after(where.timer(p.priority()), t)) {
    p.charge(Operation::timer_wait_past);
    co_await p.spend();
    co_return;
  }
  p.charge(Operation::timer_wait_block);
  co_await p.spend();
  where.wake_at(where.time_after(p.priority(), t), p);
  static const std::string kWhat = "AFTER";  // reported as "timer AFTER t"
  co_await p.block_until(WaitState::Kind::timer, kWhat, t);
}

}  // namespace t800emu::occam
