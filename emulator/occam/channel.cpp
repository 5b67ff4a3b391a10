#include "emulator/occam/channel.hpp"

#include "emulator/occam/usage_error.hpp"

namespace t800emu::occam {

void ChannelBase::set_external_ready(bool r) {
  external_ready_ = r;
  // A link's byte in the buffer: the ALT wakes with the instant's other link wake-ups.
  if (r && alter_ != nullptr && alter_->alt_guard_ready()) alter_->where().make_ready_after_instant(*alter_);
}

void ChannelBase::notify_alter() {
  if (alter_ != nullptr && alter_->alt_guard_ready()) alter_->where().make_ready(*alter_);
}

bool ChannelBase::output_meets(Process& p, const void* src) {
  if (writer_ != nullptr) throw UsageError("two processes output to channel " + name_);
  if (reader_ != nullptr) {
    // Second to arrive: copy, reschedule the reader, continue.
    copy(reader_dst_, src);
    Process* r = std::exchange(reader_, nullptr);
    ++messages;
    r->where().make_ready(*r);
    return true;
  }
  writer_ = &p;
  writer_src_ = src;
  notify_alter();
  return false;
}

bool ChannelBase::input_meets(Process& p, void* dst) {
  if (reader_ != nullptr) throw UsageError("two processes input from channel " + name_);
  if (writer_ != nullptr) {
    copy(dst, writer_src_);
    Process* w = std::exchange(writer_, nullptr);
    ++messages;
    w->where().make_ready(*w);
    return true;
  }
  reader_ = &p;
  reader_dst_ = dst;
  return false;
}

sim::Task ChannelBase::output_rest(Process& p, const void* src) {
  co_await p.spend();
  if (!output_meets(p, src)) co_await p.block(WaitState::Kind::channel_output, name_);
}

sim::Task ChannelBase::input_rest(Process& p, void* dst) {
  co_await p.spend();
  if (!input_meets(p, dst)) co_await p.block(WaitState::Kind::channel_input, name_);
}

sim::Task ChannelBase::output_bytes(Process& p, const void* src, std::uint32_t bytes) {
  if (transport_ != nullptr) {
    co_await transport_->output(p, *this, src, bytes);
    co_return;
  }
  p.charge(Operation::output, bytes);
  co_await output_rest(p, src);
}

sim::Task ChannelBase::input_bytes(Process& p, void* dst, std::uint32_t bytes) {
  if (transport_ != nullptr) {
    co_await transport_->input(p, *this, dst, bytes);
    co_return;
  }
  p.charge(Operation::input, bytes);
  co_await input_rest(p, dst);
}

bool ChannelBase::Exchange::await_ready() {
  if (c_.transport_ != nullptr) return false;
  p_.charge(output_ ? Operation::output : Operation::input, bytes_);
  if (!p_.spend().await_ready()) return false;  // the CPU is not free now: the rest waits for it
  blocks_ = output_ ? !c_.output_meets(p_, src_) : !c_.input_meets(p_, dst_);
  return !blocks_;
}

std::coroutine_handle<> ChannelBase::Exchange::await_suspend(std::coroutine_handle<> h) {
  if (blocks_) {
    return p_.block(output_ ? WaitState::Kind::channel_output : WaitState::Kind::channel_input, c_.name_).await_suspend(h);
  }
  if (c_.transport_ != nullptr) {
    rest_ = output_ ? c_.transport_->output(p_, c_, src_, bytes_) : c_.transport_->input(p_, c_, dst_, bytes_);
  } else {
    rest_ = output_ ? c_.output_rest(p_, src_) : c_.input_rest(p_, dst_);
  }
  return rest_.await_suspend(h);
}

}  // namespace t800emu::occam
