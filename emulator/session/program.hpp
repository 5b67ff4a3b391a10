#pragma once
// A program a topology can run (its PROGRAM line), as the registry holds it: its name, its own
// parameters and a builder that places its processes on the network's processors, as the
// topology's PLACE lines say, and joins them with channels. The shipped programs (single,
// pipeline, farm) and a user's (an out-of-tree COMMSTIME, a test's deadlock) are alike.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/program/controller.hpp"
#include "emulator/program/parameter.hpp"
#include "emulator/program/program_record.hpp"

namespace t800emu::session {

// Owns what a program's processes use for the run (channels, shared state). Destroyed after
// the network's unfinished coroutine frames, before the record.
class ProgramInstance {
 public:
  virtual ~ProgramInstance() = default;
};

// Where a controller mapping's plant comes from when it is not the controller's own: the robot
// behind the host link (`t800emu serve`). Given the controller, its values, its shape and the
// period asked; throws what the plant's connection throws.
using PlantSource = std::function<std::unique_ptr<program::Plant>(const program::Controller&, const program::ParameterValues&,
                                                                  const program::ControllerShape&, double period_s)>;

struct ProgramContext {
  const net::Topology& topology;
  net::Network& network;
  const program::ParameterValues& parameters;  // the session's, the program's and its controller's
  program::ProgramRecord& record;
  const program::Controller* controller;       // the one PARAM controller names, if the program uses one
  std::uint64_t periods;                       // PARAM periods
  double period_s;                             // PARAM period.us, as asked (the program reports what it keeps)
  const PlantSource* plant_source = nullptr;   // the scenario's, if it has one
};

struct ProgramSpec {
  using Builder = std::function<std::unique_ptr<ProgramInstance>(const ProgramContext&)>;
  std::string name;
  std::string doc;
  bool uses_controller = false;  // runs a registered controller (PARAM controller)
  bool periodic = true;          // has periods (PARAM periods, period.us) and deadlines
  std::vector<program::ParameterSpec> parameters;  // its own, besides the session's
  // Throws net::TopologyError (with the PROGRAM or PLACE line's location) when the topology
  // does not fit: a process the program does not have, a missing one, channels that cannot join.
  Builder build;
};

}  // namespace t800emu::session
