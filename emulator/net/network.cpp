#include "emulator/net/network.hpp"

#include <fmt/format.h>

namespace t800emu::net {

Network::Network(const Topology& topology) : environment_(kernel_) {
  for (const auto& node : topology.nodes) {
    auto clock = t800::Clock::from_speed_grade(node.speed_mhz);
    if (!clock) throw TopologyError(node.where, "unknown speed grade " + node.speed_mhz);
    const auto place = [](MemoryKind k) { return k == MemoryKind::external ? t800::MemoryPlace::external : t800::MemoryPlace::onchip; };
    const t800::MemoryConfig memory{place(node.memory), place(node.code), node.wait_states, nullptr};
    processors_.push_back(std::make_unique<t800::Processor>(kernel_, node.name, *clock, memory));
  }
  for (const auto& c : topology.connects) {
    Connection conn;
    conn.a = c.from.node;
    conn.b = c.to.node;
    conn.link_a = c.from.link;
    conn.link_b = c.to.link;
    conn.link = std::make_unique<link::Link>(
        kernel_, fmt::format("{}.link{} <-> {}.link{}", conn.a, conn.link_a, conn.b, conn.link_b), c.mbit_per_s);
    connections_.push_back(std::move(conn));
  }
}

Network::~Network() { kernel_.destroy_unfinished(); }

bool Network::join(occam::ChannelBase& c, const std::string& from, const std::string& to) {
  if (from == to) return true;  // a soft channel
  for (auto& conn : connections_) {
    if (conn.a == from && conn.b == to && !conn.used[0]) {
      conn.used[0] = true;
      conn.link->connect(link::Side::a, c);
      return true;
    }
    if (conn.b == from && conn.a == to && !conn.used[1]) {
      conn.used[1] = true;
      conn.link->connect(link::Side::b, c);
      return true;
    }
  }
  return false;
}

void Network::set_probe(occam::Probe* probe) {
  environment_.set_probe(probe);
  for (auto& cpu : processors_) cpu->set_probe(probe);
  for (auto& conn : connections_) conn.link->set_probe(probe);
}

t800::Processor* Network::processor(std::string_view name) {
  for (auto& p : processors_) {
    if (p->name() == name) return p.get();
  }
  return nullptr;
}

std::string Network::blocked_processes() const {
  std::string out;
  auto describe = [&](const std::string& where, const occam::Process& p) {
    const auto& w = p.wait_state();
    if (w.kind == occam::WaitState::Kind::running || w.kind == occam::WaitState::Kind::ready) return;
    const std::string place = source_place_ ? source_place_(p) : std::string();
    out += fmt::format("  {} on {} ({} priority){}: waiting for {} {}\n", p.name(), where, occam::to_string(p.priority()),
                       place.empty() ? "" : ", " + place, occam::to_string(w.kind), w.describe());
  };
  for (const auto& cpu : processors_) {
    for (const auto* p : cpu->processes()) describe(cpu->name(), *p);
  }
  for (const auto* p : environment_.processes()) describe("environment", *p);
  return out;
}

}  // namespace t800emu::net
