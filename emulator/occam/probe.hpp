#pragma once
// An observer of a run, for traces and timelines (architecture.md, "Probes"): what each
// processor does with its CPU, the packets on each link, and marks a program sets. It only
// watches: a run with a probe gives the same times and reports as one without. Off by default:
// net::Network::set_probe hands one pointer to every processor, link and the environment, and
// each place that reports tests it once (nullptr: off). Every method does nothing unless
// overridden, so a probe implements what it needs.
//
// It lives in the occam layer because it names processes; links are above, so a packet's side
// is a plain number here.
#include <cstdint>
#include <string>
#include <string_view>

#include "emulator/occam/process.hpp"
#include "emulator/sim/time.hpp"

namespace t800emu::occam {

// One packet on a link's wire, reported when the link has it in full (both edges), in time
// order of its end for each link. A packet at the same instant as another may come before or
// after it (the fast path computes a run's packets in closed form, in its own order).
struct LinkPacket {
  enum class Kind : std::uint8_t { data, ack };
  Kind kind;
  std::uint8_t from;      // the side that sent the message: 0 for side a, 1 for b (link::Side)
  std::uint32_t byte;     // the byte's index in its message
  std::uint64_t message;  // 0 for the first message sent from `from`, 1 for the next, ...
  sim::Time start, end;
  std::uint8_t value = 0;  // a data packet's byte as sent (for bit-level traces); 0 for an ack
  bool operator==(const LinkPacket&) const = default;
};

class Probe {
 public:
  virtual ~Probe() = default;

  // A processor gives its CPU to p (from a run queue, or back after a preemption).
  virtual void dispatch(const std::string& /*processor*/, const Process& /*p*/, Priority /*pri*/, sim::Time /*at*/) {}
  // p deschedules to wait (a channel, a timer, an ALT, the end of a PAR).
  virtual void block(const std::string& /*processor*/, const Process& /*p*/, Priority /*pri*/, sim::Time /*at*/) {}
  // p had the CPU for [start, end) and spent its cycles there (bursts of no time are left
  // out). The bursts of a processor add up to its busy time.
  virtual void burst(const std::string& /*processor*/, const Process& /*p*/, sim::Time /*start*/, sim::Time /*end*/) {}
  // The processor has nothing to run.
  virtual void idle(const std::string& /*processor*/, sim::Time /*at*/) {}
  // A packet on the link named `link`.
  virtual void packet(const std::string& /*link*/, const LinkPacket& /*packet*/) {}
  // The program marked a point of its own (a level's start, say): mark() below.
  virtual void mark(const Process& /*p*/, std::string_view /*label*/, sim::Time /*at*/) {}
};

// Lets the probe of p's scheduler, if any, see `label` at this instant.
inline void mark(const Process& p, std::string_view label) {
  if (Probe* probe = p.where().probe(); probe != nullptr) [[unlikely]] {
    probe->mark(p, label, p.now());
  }
}

}  // namespace t800emu::occam
