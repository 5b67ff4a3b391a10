#pragma once
// An InMos serial link between two transputers (t800-timing.md §6, architecture.md §4).
//
// A Link joins one link of the processor on side a to one link of the processor on side b. It
// has two wires, one driven by each side. The wire driven by side s carries, in time order and
// one packet at a time, the data packets of s's messages and the acknowledge packets for the
// other side's data. Per byte (t800::facts):
//  - the sender's link engine sends a data packet (link_data_bits long);
//  - the receiver starts an acknowledge (link_ack_bits long) on the opposite wire
//    link_ack_delay_half_bits after the data packet's start (overlapped ack), if a process is
//    inputting on the channel; otherwise the byte stays in the receiver's one-byte buffer and
//    is acknowledged when the input instruction executes;
//  - the sender sends the next byte once it has the ack of the previous one, its wire is free,
//    and link_ack_to_data_half_bits have passed since the start of the last ack it received
//    (the engine's turnaround, [UZ-661]). One way this is 11.5 bit times a byte; both ways an
//    ack waits for the opposite data packet to end, so 11 + 6 = 17 bit times a byte.
// The sending process is rescheduled when the ack of its last byte has arrived, the receiving
// process when its last byte has fully arrived. The engines are DMA: the CPU pays only for the
// in/out instruction.
//
// Modelling choices not fixed by the sources:
//  - when an ack and a data packet are both waiting for a wire that becomes free, the ack goes
//    first (it is what lets the other side continue); packets that become ready at the same
//    instant compete, whatever the order of their events: a wire picks its packet in a late
//    kernel event (Kernel::call_late_at), after everything else at that instant;
//  - the turnaround applies to every data packet, counted from the last ack the sending engine
//    received (for a message's first byte it never binds: the out instruction takes longer);
//  - a byte that arrives with no input waiting marks the channel ready for ALT when it has fully
//    arrived (it is then in the one-byte buffer);
//  - the link is a byte stream: an input takes as many bytes as it asks for, whatever the sizes
//    of the messages output; bytes are copied with memcpy (payloads are trivially copyable).
//
// Two modes, same results. Detailed: one kernel event per packet end, ack point and data
// packet start (an ack that finds its wire free starts at its ack point). Fast (the default):
// when a byte starts, the receiver is inputting for at least one more byte and the opposite
// direction is idle, or frozen (its sender waiting for the ack of a byte held in the one-byte
// buffer), nothing but the other side starting an output or an input can change the next
// bytes' times, so the link keeps the packet events of those bytes in its own queue and
// schedules one kernel event, at the end of the run's last ack. There, or when the other
// side starts an output or an input, or when the mode changes, it sets its state in closed form
// to the detailed model's at the start of the latest byte, replays that byte's events up to that
// instant with the same handlers and hands what is left to the kernel, so the detailed model
// continues from the same state. trace(), bytes() and busy() compute a run's packet edges up to
// the kernel's now on demand: they agree with the detailed model after Kernel::run(limit) and in
// any event not at a packet edge's instant (at one, the two may differ by that instant's edges).
// The Link must outlive the kernel run: pending events point to it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/occam/channel.hpp"
#include "emulator/occam/probe.hpp"
#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/sim/task.hpp"
#include "emulator/sim/time.hpp"

namespace t800emu::link {

enum class Side : std::uint8_t { a, b };
constexpr Side other(Side s) { return s == Side::a ? Side::b : Side::a; }
const char* to_string(Side s);

// One packet edge on a wire, for tests and traces.
struct PacketEvent {
  enum class Kind : std::uint8_t { data_start, data_end, ack_start, ack_end };
  sim::Time at;
  Side from;              // the side that sent the message this packet carries or acknowledges
  Kind kind;
  std::uint32_t byte;     // the byte's index in its message
  std::uint64_t message;  // 0 for the first message sent from `from`, 1 for the next, ...

  bool is_data() const { return kind == Kind::data_start || kind == Kind::data_end; }
  // The side driving the wire the packet is on: data go from the sender, acks come back.
  Side wire() const { return is_data() ? from : other(from); }
  bool operator==(const PacketEvent&) const = default;
};
const char* to_string(PacketEvent::Kind k);

class Link {
 public:
  // mbit_per_s is 5, 10 or 20 (std::invalid_argument otherwise). detailed: see set_detailed.
  Link(sim::Kernel& kernel, std::string name, int mbit_per_s, bool detailed = false);
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  ~Link();

  const std::string& name() const { return name_; }
  int mbit_per_s() const { return mbit_per_s_; }
  sim::Duration bit_time() const { return sim::Duration::ps(bit_ps_); }

  // The transport of the direction whose messages side `from` sends. A channel from the
  // processor on side a to the one on side b uses transport_from(Side::a): its output end runs
  // on a, its input end on b (one channel per direction, as on the T800).
  occam::Transport& transport_from(Side from);

  // connect: one ChannelBase object serves both ends (output on side `from`, input on the
  // other side); it gets this direction's transport. connect_output / connect_input attach two
  // separate objects instead; the input end is the one marked ready for ALT.
  void connect(Side from, occam::ChannelBase& c);
  void connect_output(Side from, occam::ChannelBase& c);
  void connect_input(Side from, occam::ChannelBase& c);

  // Observations, per direction (the wire driven by `from`).
  std::uint64_t bytes(Side from) const;     // data bytes that have fully arrived
  std::uint64_t messages(Side from) const;  // outputs completed (last ack received)
  sim::Duration busy(Side from) const;      // time the wire was occupied: its data + acks back

  // Packet edges in time order (one instant's edges ends first, then side a before b), recorded
  // while enabled (off by default). The reference is
  // valid until the next call of a non-const member or of trace().
  void enable_trace(bool on = true);
  const std::vector<PacketEvent>& trace() const;
  void clear_trace();

  // true: one kernel event per packet edge (the reference model); false: runs of bytes that
  // nothing can disturb take one kernel event (same times, same packet events). Switching
  // mid-run is allowed.
  void set_detailed(bool on);
  bool detailed() const { return detailed_; }
  // Kernel events this link has scheduled so far (for measuring the fast path).
  std::uint64_t kernel_events() const { return kernel_events_; }

  // Reports every packet to `probe` (occam/probe.hpp; nullptr, the default: off) as the link
  // commits it: at its end in the detailed model; a run's packets in closed form when the run
  // is brought up to date (its end, or the other side starting an output or input), so those
  // come later than they happened but, for each link, in time order. trace() alone does not
  // commit: a run cut short by run(limit) reports its packets at the next commit
  // (set_detailed(detailed()) is one).
  void set_probe(occam::Probe* probe) { probe_ = probe; }

 private:
  // The occam::Transport of one direction.
  class Direction final : public occam::Transport {
   public:
    Direction(Link& link, Side from);
    sim::Task output(occam::Process& p, occam::ChannelBase& c, const void* src, std::uint32_t bytes) override;
    sim::Task input(occam::Process& p, occam::ChannelBase& c, void* dst, std::uint32_t bytes) override;

   private:
    // What a process blocked on channel c waits for, in deadlock reports: the channel, then the
    // link direction. Rebuilt only when the channel changes (a direction usually carries one).
    const std::string& wait_name(const occam::ChannelBase& c);
    Link& link_;
    Side from_;
    std::string route_;  // " over link <name> (a->b)"
    std::string wait_name_;  // the last channel's name + route_
  };

  // The wire driven by one side: at most one data packet (its own) and one ack (for the other
  // direction) can be waiting for it, since a sender waits for each byte's ack.
  struct Wire {
    bool busy = false;
    bool data_waiting = false;
    sim::Time data_ready;
    bool ack_waiting = false;
    sim::Time ack_ready;
    std::uint32_t ack_byte = 0;  // the byte the waiting or current ack acknowledges
    std::uint64_t ack_message = 0;
    bool arbitration_due = false;  // an event will pick the next packet
    sim::Time arbitration_at;
    std::uint64_t arbitration_epoch = 0;
    sim::Duration busy_time;
    std::uint64_t bytes = 0;
  };

  // The sending link engine of one direction.
  struct Sender {
    occam::Process* process = nullptr;  // outputting, until its last ack
    occam::ChannelBase* channel = nullptr;
    const unsigned char* src = nullptr;
    std::uint32_t length = 0;
    std::uint32_t next = 0;             // the next byte to send
    std::uint64_t message = 0;          // messages completed
    bool had_ack = false;               // an ack of this direction has started
    sim::Time last_ack_start;           // the start of the last one
  };

  // The receiving link engine of one direction and its one-byte buffer.
  struct Receiver {
    occam::Process* process = nullptr;  // inputting, until its last byte has arrived
    occam::ChannelBase* channel = nullptr;  // the input end, if attached
    occam::ChannelBase* current = nullptr;  // the channel of the input in progress
    occam::ChannelBase* marked = nullptr;   // the channel set ready for ALT
    unsigned char* dst = nullptr;
    std::uint32_t want = 0, got = 0, acked = 0;
    enum class Slot : std::uint8_t { empty, arriving, held } slot = Slot::empty;
    bool identified = false;    // the data packet's ack point has passed
    sim::Time identify_at;      // the arriving byte's ack point
    bool acknowledged = false;  // its ack has been sent (or is waiting for the wire)
    unsigned char value = 0;
    std::uint32_t byte = 0;
    std::uint64_t message = 0;
  };

  // A link event kept by the link while a run is in progress, ordered as the kernel would
  // order it: (time, order of scheduling).
  struct Pending {
    sim::Time at;
    std::uint64_t seq;
    sim::Kernel::Callback fn;
    std::uint64_t arg;
    sim::Guard guard;
    bool late;  // a wire's arbitration: after the instant's ordinary events (Kernel::call_late_at)
  };

  // A run: bytes first .. first + length - 1 of from's message, byte k starting at
  // start + k * step, their events held in pending_ (in closed form but for the latest byte's)
  // until the run's kernel event at the end of the last byte's ack.
  struct Run {
    bool active = false;
    Side from = Side::a;
    std::uint32_t first = 0, length = 0;
    sim::Time start;
    sim::Duration step;
    std::uint64_t epoch = 0;  // guards the run's kernel event
  };

  static constexpr std::size_t index(Side s) { return s == Side::a ? 0 : 1; }
  static constexpr Side side(std::uint64_t i) { return i == 0 ? Side::a : Side::b; }

  void start_output(Side from, occam::Process& p, occam::ChannelBase& c, const void* src, std::uint32_t bytes);
  bool start_input(Side from, occam::Process& p, occam::ChannelBase& c, void* dst, std::uint32_t bytes);

  void post_data(Side from);
  void post_ack(Side from);  // acknowledge the byte in from's receiver slot
  void try_acknowledge(Side from);
  bool deliver(Side from);
  void kick(Side wire);
  void wake(occam::Process& p);
  bool ack_may_start_now(Side wire) const;
  void start_data(Side from);
  void start_ack(Side wire);
  void record(Side from, PacketEvent::Kind kind, std::uint32_t byte, std::uint64_t message);
  // The probe's reports: out of line and cold, so that with the probe off each place that
  // reports costs a test of probe_ and nothing else.
  [[gnu::cold, gnu::noinline]] void report(Side from, occam::LinkPacket::Kind kind, std::uint32_t byte,
                                           std::uint64_t message, sim::Time end) const;
  [[gnu::cold, gnu::noinline]] void report_run(std::uint32_t k) const;  // the run's bytes before first + k

  sim::Time now() const { return replaying_ ? replay_now_ : kernel_.now(); }
  void schedule(sim::Time t, sim::Kernel::Callback fn, std::uint64_t arg, sim::Guard g = {}, bool late = false);
  bool try_start_run(Side from);  // after start_data: hold the next bytes' events, if safe
  void materialize();             // end the run at now, replaying its events up to now
  sim::Time run_last_start() const { return run_.start + run_.step * (run_.length - 1); }
  void skip_to(std::uint32_t k);  // closed form: the state as byte first + k starts
  // The run's packet edges up to t that are not yet in trace_ (a byte starting at t only if
  // start_at_t: it starts in a late arbitration), and its packets ended by now.
  void run_edges(std::vector<PacketEvent>& out, sim::Time t, bool start_at_t = true) const;
  std::uint64_t run_data_ended() const;
  std::uint64_t run_acks_ended() const;

  static void on_arbitrate(void* self, std::uint64_t wire);
  static void on_data_identified(void* self, std::uint64_t from);
  static void on_data_end(void* self, std::uint64_t from);
  static void on_ack_end(void* self, std::uint64_t from);
  static void on_run_end(void* self, std::uint64_t);

  sim::Kernel& kernel_;
  std::string name_;
  int mbit_per_s_;
  std::int64_t bit_ps_;
  sim::Duration data_time_, ack_time_, ack_delay_, turnaround_;
  bool detailed_;

  std::array<Direction, 2> directions_;
  std::array<Wire, 2> wires_;  // [index(s)]: driven by s
  std::array<Sender, 2> senders_;
  std::array<Receiver, 2> receivers_;  // [index(from)]: the receiver of from's messages

  Run run_;
  std::vector<Pending> pending_;  // the run's events, while it is active
  std::uint64_t pending_seq_ = 0;
  bool replaying_ = false;
  sim::Time replay_now_;
  std::uint64_t kernel_events_ = 0;

  occam::Probe* probe_ = nullptr;
  bool tracing_ = false;
  std::vector<PacketEvent> trace_;
  mutable std::vector<PacketEvent> trace_view_;  // trace_ plus a run's edges, for trace()
};

}  // namespace t800emu::link
