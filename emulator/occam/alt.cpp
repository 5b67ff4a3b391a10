#include "emulator/occam/alt.hpp"

#include <optional>

#include "emulator/occam/timer.hpp"

namespace t800emu::occam {

sim::Task Alt::select(Process& p, int& chosen) {
  auto& where = p.where();
  const bool has_timer = [&] {
    for (const auto& g : guards_) if (g.kind == Guard::Kind::timer && g.enabled) return true;
    return false;
  }();
  p.charge(Operation::alt_start);
  co_await p.spend();

  // Enable.
  bool ready = false;
  std::optional<std::uint32_t> earliest;  // the earliest enabled AFTER time
  const std::uint32_t clock = where.timer(p.priority());
  for (const auto& g : guards_) {
    if (!g.enabled) continue;
    switch (g.kind) {
      case Guard::Kind::input:
        if (g.channel->output_waiting()) {
          p.charge(Operation::enable_channel_ready);
          ready = true;
        } else {
          p.charge(Operation::enable_channel_not_ready);
        }
        break;
      case Guard::Kind::timer:
        p.charge(Operation::enable_timer);
        if (after(clock, g.after)) ready = true;
        if (!earliest || after(*earliest, g.after)) earliest = g.after;
        break;
      case Guard::Kind::skip:
        p.charge(Operation::enable_skip);
        ready = true;
        break;
    }
  }

  if (ready) {
    p.charge(Operation::alt_wait_ready);
    co_await p.spend();
  } else {
    p.charge(Operation::alt_wait_block);
    co_await p.spend();
    std::string names;
    for (const auto& g : guards_) {
      if (!g.enabled) continue;
      if (g.kind == Guard::Kind::input) {
        g.channel->enable_alt(p);
        names += (names.empty() ? "" : ", ") + g.channel->name();
      }
    }
    if (earliest) {
      where.wake_at(where.time_after(p.priority(), *earliest), p);
      names += std::string(names.empty() ? "" : ", ") + "timer AFTER " + std::to_string(*earliest);
    }
    if (!has_timer && names.empty()) names = "no enabled guard (STOP)";
    // A writer (or a link byte) that arrived while the enables were being spent has not
    // seen this process waiting: altwt finds the ALT ready instead of descheduling.
    bool arrived = false;
    for (const auto& g : guards_) {
      if (g.enabled && g.kind == Guard::Kind::input && g.channel->output_waiting()) arrived = true;
    }
    if (!arrived) co_await p.block(WaitState::Kind::alt, names);
    else if (earliest) where.cancel_wake(p);
  }

  // Disable, in textual order; the first ready guard is selected.
  chosen = -1;
  const std::uint32_t now_clock = where.timer(p.priority());
  for (std::size_t i = 0; i < guards_.size(); ++i) {
    const auto& g = guards_[i];
    if (!g.enabled) continue;
    bool is_ready = false;
    switch (g.kind) {
      case Guard::Kind::input:
        p.charge(Operation::disable_channel);
        g.channel->disable_alt();
        is_ready = g.channel->output_waiting();
        break;
      case Guard::Kind::timer:
        p.charge(Operation::disable_timer);
        is_ready = after(now_clock, g.after);
        break;
      case Guard::Kind::skip:
        p.charge(Operation::disable_skip);
        is_ready = true;
        break;
    }
    if (is_ready && chosen < 0) chosen = static_cast<int>(i);
  }
  if (earliest) where.cancel_wake(p);
  p.charge(Operation::alt_end);
  co_await p.spend();
}

}  // namespace t800emu::occam
