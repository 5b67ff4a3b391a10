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

sim::Task ChannelBase::output_bytes(Process& p, const void* src, std::uint32_t bytes) {
  if (transport_ != nullptr) {
    co_await transport_->output(p, *this, src, bytes);
    co_return;
  }
  p.charge(Operation::output, bytes);
  co_await p.spend();
  if (writer_ != nullptr) throw UsageError("two processes output to channel " + name_);
  if (reader_ != nullptr) {
    // Second to arrive: copy, reschedule the reader, continue.
    copy(reader_dst_, src);
    Process* r = std::exchange(reader_, nullptr);
    ++messages;
    r->where().make_ready(*r);
    co_return;
  }
  writer_ = &p;
  writer_src_ = src;
  notify_alter();
  co_await p.block(WaitState::Kind::channel_output, name_);
}

sim::Task ChannelBase::input_bytes(Process& p, void* dst, std::uint32_t bytes) {
  if (transport_ != nullptr) {
    co_await transport_->input(p, *this, dst, bytes);
    co_return;
  }
  p.charge(Operation::input, bytes);
  co_await p.spend();
  if (reader_ != nullptr) throw UsageError("two processes input from channel " + name_);
  if (writer_ != nullptr) {
    copy(dst, writer_src_);
    Process* w = std::exchange(writer_, nullptr);
    ++messages;
    w->where().make_ready(*w);
    co_return;
  }
  reader_ = &p;
  reader_dst_ = dst;
  co_await p.block(WaitState::Kind::channel_input, name_);
}

}  // namespace t800emu::occam
