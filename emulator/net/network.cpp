#include "emulator/net/network.hpp"

#include <fmt/format.h>

namespace t800emu::net {

Network::Network(const Topology& topology) : environment_(kernel_) {
  for (const auto& node : topology.nodes) {
    auto clock = t800::Clock::from_speed_grade(node.speed_mhz);
    if (!clock) throw TopologyError(node.where, "unknown speed grade " + node.speed_mhz);
    t800::MemoryConfig memory{node.memory == MemoryKind::external, node.wait_states};
    processors_.push_back(std::make_unique<t800::Processor>(kernel_, node.name, *clock, memory));
  }
}

t800::Processor* Network::processor(std::string_view name) {
  for (auto& p : processors_) {
    if (p->name() == name) return p.get();
  }
  return nullptr;
}

std::string Network::blocked_processes() const {
  std::string out;
  auto describe = [&out](const std::string& where, const occam::Process& p) {
    const auto& w = p.wait_state();
    if (w.kind == occam::WaitState::Kind::running || w.kind == occam::WaitState::Kind::ready) return;
    out += fmt::format("  {} on {} ({} priority): waiting for {} {}\n", p.name(), where,
                       occam::to_string(p.priority()), occam::to_string(w.kind), w.object);
  };
  for (const auto& cpu : processors_) {
    for (const auto* p : cpu->processes()) describe(cpu->name(), *p);
  }
  for (const auto* p : environment_.processes()) describe("environment", *p);
  return out;
}

}  // namespace t800emu::net
