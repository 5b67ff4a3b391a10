#include "emulator/link/link.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "emulator/link/link_numbers.hpp"
#include "emulator/t800/cost_table.hpp"

namespace t800emu::link {

namespace t8 = t800::facts;

const char* to_string(Side s) { return s == Side::a ? "a" : "b"; }

const char* to_string(PacketEvent::Kind k) {
  switch (k) {
    case PacketEvent::Kind::data_start: return "data start";
    case PacketEvent::Kind::data_end: return "data end";
    case PacketEvent::Kind::ack_start: return "ack start";
    case PacketEvent::Kind::ack_end: return "ack end";
  }
  return "?";
}

namespace {
std::int64_t bit_ps_for(int mbit_per_s) {
  if (std::find(kSpeedsMbitPerS.begin(), kSpeedsMbitPerS.end(), mbit_per_s) == kSpeedsMbitPerS.end()) {
    throw std::invalid_argument("link speed " + std::to_string(mbit_per_s) +
                                " Mbit/s: a T800 link runs at 5, 10 or 20 Mbit/s");
  }
  return 1'000'000 / mbit_per_s;  // 10^12 ps per s over mbit_per_s * 10^6 bits per s
}
}  // namespace

// --- Link --------------------------------------------------------------------------------------

Link::Link(sim::Kernel& kernel, std::string name, int mbit_per_s)
    : kernel_(kernel),
      name_(std::move(name)),
      mbit_per_s_(mbit_per_s),
      bit_ps_(bit_ps_for(mbit_per_s)),
      // Half bit times are whole picoseconds at every legal speed (bit_ps_ is even).
      data_time_(sim::Duration::ps(bit_ps_ * t8::link_data_bits)),
      ack_time_(sim::Duration::ps(bit_ps_ * t8::link_ack_bits)),
      ack_delay_(sim::Duration::ps(bit_ps_ * t8::link_ack_delay_half_bits / 2)),
      byte_gap_(sim::Duration::ps(bit_ps_ * t8::link_byte_gap_half_bits / 2)),
      directions_{Direction{*this, Side::a}, Direction{*this, Side::b}} {}

Link::~Link() = default;

occam::Transport& Link::transport_from(Side from) { return directions_[index(from)]; }

void Link::connect(Side from, occam::ChannelBase& c) {
  connect_output(from, c);
  connect_input(from, c);
}

void Link::connect_output(Side from, occam::ChannelBase& c) { c.set_transport(&transport_from(from)); }

void Link::connect_input(Side from, occam::ChannelBase& c) {
  c.set_transport(&transport_from(from));
  receivers_[index(from)].channel = &c;
}

std::uint64_t Link::bytes(Side from) const { return wires_[index(from)].bytes; }
std::uint64_t Link::messages(Side from) const { return senders_[index(from)].message; }
sim::Duration Link::busy(Side from) const { return wires_[index(from)].busy_time; }

void Link::record(Side from, PacketEvent::Kind kind, std::uint32_t byte, std::uint64_t message) {
  if (tracing_) trace_.push_back(PacketEvent{kernel_.now(), from, kind, byte, message});
}

// --- the transport (runs in the processes) -----------------------------------------------------

Link::Direction::Direction(Link& link, Side from)
    : link_(link),
      from_(from),
      output_wait_(link.name_ + " " + to_string(from) + "->" + to_string(other(from)) + " output"),
      input_wait_(link.name_ + " " + to_string(from) + "->" + to_string(other(from)) + " input") {}

// out on a link channel: the CPU executes the instruction, then the link engine takes over and
// the process is descheduled until the last byte's ack (t800-timing.md §6, "Link engine").
sim::Task Link::Direction::output(occam::Process& p, occam::ChannelBase& c, const void* src, std::uint32_t bytes) {
  p.charge(occam::Operation::output, bytes);
  co_await p.spend();
  if (bytes == 0) co_return;
  link_.start_output(from_, p, c, src, bytes);
  co_await p.block(occam::WaitState::Kind::link, output_wait_);
}

sim::Task Link::Direction::input(occam::Process& p, occam::ChannelBase& c, void* dst, std::uint32_t bytes) {
  p.charge(occam::Operation::input, bytes);
  co_await p.spend();
  if (bytes == 0) co_return;
  if (link_.start_input(from_, p, c, dst, bytes)) co_return;  // a one-byte message was buffered
  co_await p.block(occam::WaitState::Kind::link, input_wait_);
}

void Link::start_output(Side from, occam::Process& p, occam::ChannelBase& c, const void* src, std::uint32_t bytes) {
  Sender& s = senders_[index(from)];
  if (s.process != nullptr) {
    throw std::logic_error("two processes output on link " + name_ + " from side " + to_string(from));
  }
  s.process = &p;
  s.channel = &c;
  s.src = static_cast<const unsigned char*>(src);
  s.length = bytes;
  s.next = 0;
  post_data(from);
}

// Returns true if the input is already complete (its one byte was in the buffer).
bool Link::start_input(Side from, occam::Process& p, occam::ChannelBase& c, void* dst, std::uint32_t bytes) {
  Receiver& r = receivers_[index(from)];
  if (r.process != nullptr) {
    throw std::logic_error("two processes input on link " + name_ + " from side " + to_string(from));
  }
  r.process = &p;
  r.current = &c;
  r.dst = static_cast<unsigned char*>(dst);
  r.want = bytes;
  r.got = 0;
  r.acked = 0;
  if (r.slot == Receiver::Slot::held) {
    // The input takes the buffered byte and acknowledges it now.
    r.acknowledged = true;
    r.acked = 1;
    post_ack(from);
    if (r.marked != nullptr) std::exchange(r.marked, nullptr)->set_external_ready(false);
    return deliver(from);
  }
  try_acknowledge(from);  // a byte already past its ack point is acknowledged now
  return false;
}

// --- the link engines (run from kernel events) -------------------------------------------------

// The next byte of from's message waits for from's wire, no earlier than the gap after the
// previous data packet.
void Link::post_data(Side from) {
  Wire& w = wires_[index(from)];
  w.data_waiting = true;
  w.data_ready = kernel_.now();
  if (w.sent_data) w.data_ready = std::max(w.data_ready, w.last_data_end + byte_gap_);
  kick(from);
}

void Link::post_ack(Side from) {
  const Receiver& r = receivers_[index(from)];
  Wire& w = wires_[index(other(from))];
  if (w.ack_waiting) throw std::logic_error("link " + name_ + ": two acks waiting on one wire");
  w.ack_waiting = true;
  w.ack_ready = kernel_.now();
  w.ack_byte = r.byte;
  w.ack_message = r.message;
  kick(other(from));
}

// Overlapped ack: once the data packet is identified, if an input is waiting for more bytes.
void Link::try_acknowledge(Side from) {
  Receiver& r = receivers_[index(from)];
  if (r.slot == Receiver::Slot::empty || !r.identified || r.acknowledged) return;
  if (r.process == nullptr || r.acked >= r.want) return;
  r.acknowledged = true;
  ++r.acked;
  post_ack(from);
}

// The slot's byte, fully arrived and acknowledged, goes to the input's destination. Returns
// true if that completes the input (the caller reschedules the process, if it is blocked).
bool Link::deliver(Side from) {
  Receiver& r = receivers_[index(from)];
  r.dst[r.got++] = r.value;
  r.slot = Receiver::Slot::empty;
  r.identified = false;
  r.acknowledged = false;
  if (r.got < r.want) return false;
  r.process = nullptr;
  ++r.current->messages;
  return true;
}

// The wire, if free, picks its next packet by an event at the earliest time one is ready, so
// that everything that becomes ready at that instant competes (acks first).
void Link::kick(Side wire) {
  Wire& w = wires_[index(wire)];
  if (w.busy || (!w.ack_waiting && !w.data_waiting)) return;
  sim::Time t = sim::Time::max();
  if (w.ack_waiting) t = std::min(t, w.ack_ready);
  if (w.data_waiting) t = std::min(t, w.data_ready);
  t = std::max(t, kernel_.now());
  if (w.arbitration_due && w.arbitration_at <= t) return;
  w.arbitration_due = true;
  w.arbitration_at = t;
  ++w.arbitration_epoch;
  kernel_.call_at(t, &on_arbitrate, this, index(wire), sim::Guard{&w.arbitration_epoch, w.arbitration_epoch});
}

void Link::on_arbitrate(void* self, std::uint64_t wire) {
  Link& l = *static_cast<Link*>(self);
  Wire& w = l.wires_[wire];
  const sim::Time now = l.kernel_.now();
  w.arbitration_due = false;
  if (w.ack_waiting && w.ack_ready <= now) {
    l.start_ack(side(wire));
  } else if (w.data_waiting && w.data_ready <= now) {
    l.start_data(side(wire));
  } else {
    l.kick(side(wire));
  }
}

void Link::start_data(Side from) {
  Wire& w = wires_[index(from)];
  Sender& s = senders_[index(from)];
  Receiver& r = receivers_[index(from)];
  w.data_waiting = false;
  w.busy = true;
  w.sent_data = true;
  w.last_data_end = kernel_.now() + data_time_;
  // The engine reads the byte from the sender's memory as it sends it; the sender is
  // descheduled until its last ack, so the message stays put.
  const std::uint32_t byte = s.next++;
  std::memcpy(&r.value, s.src + byte, 1);
  r.slot = Receiver::Slot::arriving;
  r.identified = false;
  r.acknowledged = false;
  r.byte = byte;
  r.message = s.message;
  record(from, PacketEvent::Kind::data_start, byte, s.message);
  const sim::Time now = kernel_.now();
  kernel_.call_at(now + ack_delay_, &on_data_identified, this, index(from));
  kernel_.call_at(now + data_time_, &on_data_end, this, index(from));
}

void Link::start_ack(Side wire) {
  Wire& w = wires_[index(wire)];
  w.ack_waiting = false;
  w.busy = true;
  record(other(wire), PacketEvent::Kind::ack_start, w.ack_byte, w.ack_message);
  kernel_.call_at(kernel_.now() + ack_time_, &on_ack_end, this, index(other(wire)));
}

void Link::on_data_identified(void* self, std::uint64_t from) {
  Link& l = *static_cast<Link*>(self);
  l.receivers_[from].identified = true;
  l.try_acknowledge(side(from));
}

void Link::on_data_end(void* self, std::uint64_t from) {
  Link& l = *static_cast<Link*>(self);
  Wire& w = l.wires_[from];
  Receiver& r = l.receivers_[from];
  w.busy = false;
  w.busy_time += l.data_time_;
  ++w.bytes;
  l.record(side(from), PacketEvent::Kind::data_end, r.byte, r.message);
  l.kick(side(from));
  if (r.acknowledged) {
    occam::Process* p = r.process;
    if (l.deliver(side(from))) p->where().make_ready(*p);
    return;
  }
  // No input wants it: the byte waits in the one-byte buffer, and an ALT may now select it.
  r.slot = Receiver::Slot::held;
  occam::ChannelBase* c = r.channel != nullptr ? r.channel : l.senders_[from].channel;
  r.marked = c;
  c->set_external_ready(true);
}

// The ack of from's byte has arrived back at from: free the wire it used (the other side's), then
// send the next byte or reschedule the sender.
void Link::on_ack_end(void* self, std::uint64_t from) {
  Link& l = *static_cast<Link*>(self);
  Wire& w = l.wires_[index(other(side(from)))];
  Sender& s = l.senders_[from];
  w.busy = false;
  w.busy_time += l.ack_time_;
  l.record(side(from), PacketEvent::Kind::ack_end, w.ack_byte, w.ack_message);
  l.kick(other(side(from)));
  if (s.next < s.length) {
    l.post_data(side(from));
    return;
  }
  occam::Process* p = std::exchange(s.process, nullptr);
  ++s.message;
  p->where().make_ready(*p);
}

}  // namespace t800emu::link
