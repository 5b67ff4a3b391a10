#pragma once
// Programs a topology can run (its PROGRAM line): each places its processes on the network's
// processors as the topology's PLACE lines say and joins them with channels.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "occam_kernels/control_loop.hpp"
#include "occam_kernels/control_record.hpp"

namespace t800emu::kernels {

// Keeps a program's channels alive for the run.
class ProgramInstance {
 public:
  virtual ~ProgramInstance() = default;
};

std::vector<std::string> program_names();

// A program a caller brings (tests, extensions): built like the shipped ones, looked up by its
// PROGRAM name before them.
using ProgramBuilder = std::function<std::unique_ptr<ProgramInstance>(const net::Topology&, net::Network&,
                                                                      const ControlLoopConfig&, ControlRecord&)>;
using ProgramTable = std::map<std::string, ProgramBuilder, std::less<>>;

// Throws net::TopologyError (with the PROGRAM or PLACE line's location) when the topology does
// not fit the program: unknown program, a process the program does not have, a missing one.
std::unique_ptr<ProgramInstance> build_program(const net::Topology& topology, net::Network& network,
                                               const ControlLoopConfig& config, ControlRecord& record,
                                               const ProgramTable& extra = {});

}  // namespace t800emu::kernels
