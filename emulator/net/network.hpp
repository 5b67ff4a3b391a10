#pragma once
// A network built from a topology: the kernel, one Processor per NODE, and the environment
// (sensors, actuators, host). Links join processors in issue 3's model (emulator/link).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/net/topology.hpp"
#include "emulator/occam/environment.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::net {

class Network {
 public:
  explicit Network(const Topology& topology);
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  sim::Kernel& kernel() { return kernel_; }
  occam::Environment& environment() { return environment_; }
  t800::Processor* processor(std::string_view name);
  const std::vector<std::unique_ptr<t800::Processor>>& processors() const { return processors_; }

  // Every live process that is not running or ready, with what it waits for.
  std::string blocked_processes() const;

 private:
  sim::Kernel kernel_;
  occam::Environment environment_;
  std::vector<std::unique_ptr<t800::Processor>> processors_;
};

}  // namespace t800emu::net
