#include "emulator/occam/alt.hpp"

#include <optional>

#include "emulator/occam/timer.hpp"

namespace t800emu::occam {

// The T800 sequence (t800-timing.md §2b, §8): alt (talt if the ALT has a timer guard) sets the
// ALT state to Enabling; each enbc, as it executes, either finds a writer (state Ready) or leaves
// the process's descriptor in the channel word, so a writer arriving from then on marks the
// process Ready (or reschedules it, if it already waits); enbt notes the earliest time; enbs
// sets Ready. altwt (taltwt) deschedules unless the state is Ready (or the earliest time is
// past). disc/dist/diss look at their guard as they execute and select the first ready one in
// textual order; altend ends the ALT. The model spends the cycles charged so far before each
// guard's sequence, so each guard is looked at when its sequence starts.
sim::Task Alt::select(Process& p, int& chosen) {
  auto& where = p.where();
  // The compiler emits talt/taltwt for an ALT with a timer guard, whatever the preconditions.
  bool timer_alt = false;
  for (const auto& g : guards_) {
    if (g.kind == Guard::Kind::timer) timer_alt = true;
  }
  p.charge(timer_alt ? Operation::timer_alt_start : Operation::alt_start);
  co_await p.spend();
  p.set_alt_state(Process::AltState::enabling);

  // Enable, in textual order.
  std::optional<std::uint32_t> earliest;  // the earliest enabled AFTER time
  for (const auto& g : guards_) {
    if (!g.enabled) continue;
    co_await p.spend();
    switch (g.kind) {
      case Guard::Kind::input:
        if (g.channel->output_waiting()) {
          p.charge(Operation::enable_channel_ready);
          p.set_alt_state(Process::AltState::ready);
        } else {
          p.charge(Operation::enable_channel_not_ready);
          g.channel->enable_alt(p);
        }
        break;
      case Guard::Kind::timer:
        p.charge(Operation::enable_timer);
        if (!earliest || after(*earliest, g.after)) earliest = g.after;
        break;
      case Guard::Kind::skip:
        p.charge(Operation::enable_skip);
        p.set_alt_state(Process::AltState::ready);
        break;
    }
  }
  co_await p.spend();

  // Wait: taltwt also finds the ALT ready when its earliest time is already past.
  const bool time_past = earliest && after(where.timer(p.priority()), *earliest);
  if (p.alt_state() == Process::AltState::ready || time_past) {
    p.charge(timer_alt ? Operation::timer_alt_wait_ready : Operation::alt_wait_ready);
    co_await p.spend();
  } else {
    p.charge(timer_alt ? Operation::timer_alt_wait_block : Operation::alt_wait_block);
    co_await p.spend();
    // A writer that arrived during these cycles has made the state Ready: no need to wait.
    if (p.alt_state() != Process::AltState::ready) {
      p.set_alt_state(Process::AltState::waiting);
      // What the ALT waits for, in deadlock reports: its channels' names once per ALT, the
      // timer's time each wait.
      if (channel_names_.empty()) {
        for (const auto& g : guards_) {
          if (g.enabled && g.kind == Guard::Kind::input) channel_names_ += (channel_names_.empty() ? "" : ", ") + g.channel->name();
        }
      }
      if (earliest) {
        // The timer queue wakes the process (at once, if the time passed during taltwt).
        where.wake_at(where.time_after(p.priority(), *earliest), p);
        const std::string names = channel_names_ + (channel_names_.empty() ? "" : ", ") + "timer AFTER " + std::to_string(*earliest);
        co_await p.block(WaitState::Kind::alt, names);
      } else if (!channel_names_.empty()) {
        co_await p.block(WaitState::Kind::alt, channel_names_);
      } else {
        static const std::string kStop = "no enabled guard (STOP)";
        co_await p.block(WaitState::Kind::alt, kStop);
      }
    }
  }
  p.set_alt_state(Process::AltState::ready);

  // Disable, in textual order; the first ready guard is selected.
  chosen = -1;
  for (std::size_t i = 0; i < guards_.size(); ++i) {
    const auto& g = guards_[i];
    if (!g.enabled) continue;
    co_await p.spend();
    bool is_ready = false;
    switch (g.kind) {
      case Guard::Kind::input:
        p.charge(Operation::disable_channel);
        g.channel->disable_alt();
        is_ready = g.channel->output_waiting();
        break;
      case Guard::Kind::timer:
        p.charge(Operation::disable_timer);
        is_ready = after(where.timer(p.priority()), g.after);
        break;
      case Guard::Kind::skip:
        p.charge(Operation::disable_skip);
        is_ready = true;
        break;
    }
    if (is_ready && chosen < 0) chosen = static_cast<int>(i);
  }
  if (earliest) where.cancel_wake(p);
  p.set_alt_state(Process::AltState::none);
  p.charge(Operation::alt_end);
  co_await p.spend();
}

}  // namespace t800emu::occam
