#include "emulator/plan/case_run.hpp"

#include <exception>

#include <fmt/format.h>

namespace t800emu::plan {

session::Scenario scenario_of(const std::vector<net::Topology>& topologies, const Case& c) {
  session::Scenario s{topologies.at(c.topology), c.settings};
  if (c.cpu_speed != nullptr) {
    for (auto& n : s.topology.nodes) n.speed_mhz = c.cpu_speed->value;
  }
  if (c.link_speed != nullptr) {
    for (auto& l : s.topology.connects) l.mbit_per_s = std::stoi(c.link_speed->value);
  }
  return s;
}

void check(const session::Registry& registry, const std::vector<net::Topology>& topologies, const Case& c) {
  session::Session session(registry, scenario_of(topologies, c));
}

std::optional<CaseResult> run_case(const session::Registry& registry, const std::vector<net::Topology>& topologies,
                                   const Case& c, const std::atomic<bool>* stop) {
  try {
    session::Session session(registry, scenario_of(topologies, c));
    if (stop != nullptr && session.period_s() > 0) {
      // Stepped a hundred periods at a time to notice an interrupt: the same events, so the same
      // report as one finish().
      const auto step = sim::Duration::ps(static_cast<std::int64_t>(session.period_s() * 1e12) * 100);
      sim::Time at = session.network().kernel().now();
      for (;;) {
        if (stop->load()) return std::nullopt;
        at = at + step;
        if (session.advance(at) != sim::Kernel::Outcome::time_limit || at >= session.time_bound()) break;
      }
    }
    return result_of(session.finish());
  } catch (const session::EmulationError& e) {
    return failed(e.what());
  } catch (const net::TopologyError& e) {
    return failed(e.what());  // check() finds these before a sweep runs
  } catch (const std::bad_alloc&) {
    return failed("out of memory");
  }
}

std::vector<net::Topology> load_topologies(const Sweep& sweep) {
  std::vector<net::Topology> out;
  for (const auto& t : sweep.topologies) {
    try {
      out.push_back(net::load_topology(t.file));
    } catch (const net::TopologyError& e) {
      if (e.where().line != 0) throw;  // an error inside the topology: its own line and column
      throw net::TopologyError(t.where, fmt::format("topology {}: {}", t.file, e.message()));  // cannot be read: said at the sweep's entry
    }
  }
  return out;
}

}  // namespace t800emu::plan
