#pragma once
// A network built from a topology: the kernel, one Processor per NODE, and the environment
// (sensors, actuators, host). Links join processors in issue 3's model (emulator/link).
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/link/link.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/occam/environment.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::net {

class Network {
 public:
  explicit Network(const Topology& topology);
  // Destroys the frames of the processes that never ended first, while the links, processors,
  // processes and the environment they point to are still there (task.hpp, "Coroutine rules").
  ~Network();
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  sim::Kernel& kernel() { return kernel_; }
  occam::Environment& environment() { return environment_; }
  t800::Processor* processor(std::string_view name);
  const std::vector<std::unique_ptr<t800::Processor>>& processors() const { return processors_; }

  // Joins a channel from the process on node `from` to the one on node `to`: a soft channel on
  // one processor, else the first link that connects the two nodes and whose direction is free
  // (one channel per direction of a link, as on the T800). False if the links given cannot.
  bool join(occam::ChannelBase& c, const std::string& from, const std::string& to);

  struct Connection {
    std::string a, b;  // node names
    int link_a = 0, link_b = 0;
    std::unique_ptr<link::Link> link;
    bool used[2] = {false, false};  // a->b, b->a
  };
  const std::vector<Connection>& connections() const { return connections_; }

  // Every live process that is not running or ready, with what it waits for, and where it is
  // in its program's source when the program says (an occam program: its PROC and statement).
  std::string blocked_processes() const;
  using SourcePlace = std::function<std::string(const occam::Process&)>;  // "" if unknown
  void describe_source_places_with(SourcePlace f) { source_place_ = std::move(f); }

  // Hands `probe` (occam/probe.hpp) to every processor, link and the environment; nullptr,
  // the default, turns it off. It only watches: the run's times and reports do not change.
  // The probe must outlive the run (or be turned off first).
  void set_probe(occam::Probe* probe);

 private:
  sim::Kernel kernel_;
  occam::Environment environment_;
  std::vector<std::unique_ptr<t800::Processor>> processors_;
  std::vector<Connection> connections_;
  SourcePlace source_place_;
};

}  // namespace t800emu::net
