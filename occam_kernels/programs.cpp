#include "occam_kernels/programs.hpp"

#include <fmt/format.h>

namespace t800emu::kernels {

namespace {

occam::Priority priority_of(net::Priority p) {
  return p == net::Priority::high ? occam::Priority::high : occam::Priority::low;
}

// PROGRAM single: the whole controller in one process, "controller", as in §4.3; the robot and
// trajectory in the environment, joined to it by the sensor and actuator channels.
template <class F>
class SingleProgram final : public ProgramInstance {
 public:
  SingleProgram(const net::Topology& topology, net::Network& network, const ControlLoopConfig& cfg,
                ControlRecord& record) {
    const net::PlaceSpec* place = nullptr;
    for (const auto& p : topology.places) {
      if (p.process != "controller") {
        throw net::TopologyError(p.where,
                                 fmt::format("program single has no process '{}' (it has: controller)", p.process));
      }
      place = &p;
    }
    if (place == nullptr) {
      throw net::TopologyError(topology.program_where, "program single needs: PLACE controller ON <node>");
    }
    t800::Processor& cpu = *network.processor(place->node);
    ControlLoopConfig c = cfg;
    c.memory = cpu.memory();
    occam::Process& controller = cpu.create("controller", priority_of(place->priority));
    cpu.start(controller, control_loop<F>(controller, c, sensors_, actuators_, record));
    occam::Process& robot = network.environment().create("robot", occam::Priority::high);
    network.environment().start(robot, robot_environment<F>(robot, c, sensors_, actuators_, record));
  }

 private:
  occam::Channel<Sample<F>> sensors_{"sensors"};
  occam::Channel<Torques<F>> actuators_{"actuators"};
};

}  // namespace

std::vector<std::string> program_names() { return {"single"}; }

std::unique_ptr<ProgramInstance> build_program(const net::Topology& topology, net::Network& network,
                                               const ControlLoopConfig& config, ControlRecord& record) {
  const bool real64 = config.options.precision == Precision::real64;
  if (topology.program == "single") {
    if (real64) return std::make_unique<SingleProgram<double>>(topology, network, config, record);
    return std::make_unique<SingleProgram<float>>(topology, network, config, record);
  }
  std::string known;
  for (const auto& n : program_names()) known += (known.empty() ? "" : ", ") + n;
  throw net::TopologyError(topology.program_where,
                           fmt::format("unknown program '{}' (expected one of: {})", topology.program, known));
}

}  // namespace t800emu::kernels
