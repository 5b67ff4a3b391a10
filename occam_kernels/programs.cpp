#include "occam_kernels/programs.hpp"

#include <fmt/format.h>

#include "occam_kernels/pipeline.hpp"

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

// PROGRAM pipeline: stage[1] .. stage[4], one per level (§4.4's first option); stage k's
// results go to stage k+1 over a channel (a link when they are on different nodes).
template <class F>
class PipelineProgram final : public ProgramInstance {
 public:
  PipelineProgram(const net::Topology& topology, net::Network& network, const ControlLoopConfig& cfg,
                  ControlRecord& record) {
    std::array<const net::PlaceSpec*, 4> places{};
    for (const auto& p : topology.places) {
      int level = 0;
      for (int k = 1; k <= 4; ++k) {
        if (p.process == fmt::format("stage[{}]", k)) level = k;
      }
      if (level == 0) {
        throw net::TopologyError(p.where, fmt::format("program pipeline has no process '{}' (it has: stage[1] .. stage[4])", p.process));
      }
      places[static_cast<std::size_t>(level - 1)] = &p;
    }
    for (int k = 0; k < 4; ++k) {
      if (places[static_cast<std::size_t>(k)] == nullptr) {
        throw net::TopologyError(topology.program_where, fmt::format("program pipeline needs: PLACE stage[{}] ON <node>", k + 1));
      }
    }
    for (std::size_t h = 0; h < 3; ++h) {
      hops_[h] = std::make_unique<occam::Channel<HopMessage<F>>>(
          fmt::format("hop[{}]", h + 1), static_cast<std::uint32_t>(kPipelineHopValues[h] * sizeof(F)));
      if (!network.join(*hops_[h], places[h]->node, places[h + 1]->node)) {
        throw net::TopologyError(places[h + 1]->where,
                                 fmt::format("channel hop[{}] from {} to {} cannot be joined: no free link connects them",
                                             h + 1, places[h]->node, places[h + 1]->node));
      }
    }
    for (int k = 1; k <= 4; ++k) {
      const net::PlaceSpec& place = *places[static_cast<std::size_t>(k - 1)];
      t800::Processor& cpu = *network.processor(place.node);
      ControlLoopConfig c = cfg;
      c.memory = cpu.memory();
      occam::Process& proc = cpu.create(place.process, priority_of(place.priority));
      cpu.start(proc, pipeline_stage<F>(proc, c, k, k == 1 ? &sensors_ : nullptr,
                                        k > 1 ? hops_[static_cast<std::size_t>(k - 2)].get() : nullptr,
                                        k < 4 ? hops_[static_cast<std::size_t>(k - 1)].get() : nullptr,
                                        k == 4 ? &actuators_ : nullptr, record, clock_));
    }
    occam::Process& robot = network.environment().create("robot", occam::Priority::high);
    network.environment().start(robot, robot_environment<F>(robot, cfg, sensors_, actuators_, record));
  }

 private:
  occam::Channel<Sample<F>> sensors_{"sensors"};
  occam::Channel<Torques<F>> actuators_{"actuators"};
  std::array<std::unique_ptr<occam::Channel<HopMessage<F>>>, 3> hops_;
  PipelineClock clock_;
};

}  // namespace

std::vector<std::string> program_names() { return {"single", "pipeline"}; }

std::unique_ptr<ProgramInstance> build_program(const net::Topology& topology, net::Network& network,
                                               const ControlLoopConfig& config, ControlRecord& record) {
  const bool real64 = config.options.precision == Precision::real64;
  if (topology.program == "single") {
    if (real64) return std::make_unique<SingleProgram<double>>(topology, network, config, record);
    return std::make_unique<SingleProgram<float>>(topology, network, config, record);
  }
  if (topology.program == "pipeline") {
    if (real64) return std::make_unique<PipelineProgram<double>>(topology, network, config, record);
    return std::make_unique<PipelineProgram<float>>(topology, network, config, record);
  }
  std::string known;
  for (const auto& n : program_names()) known += (known.empty() ? "" : ", ") + n;
  throw net::TopologyError(topology.program_where,
                           fmt::format("unknown program '{}' (expected one of: {})", topology.program, known));
}

}  // namespace t800emu::kernels
