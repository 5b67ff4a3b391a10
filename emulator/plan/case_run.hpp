#pragma once
// One case through the session API: its topology (with the sweep's speeds), its settings after
// the topology's PARAMs, run to a report and reduced to a CaseResult. An emulation that fails
// (deadlock, a process throws, the time bound) is a failed result, not an error.
#include <atomic>
#include <vector>

#include "emulator/net/topology.hpp"
#include "emulator/plan/case_result.hpp"
#include "emulator/plan/case_set.hpp"
#include "emulator/session/scenario.hpp"

namespace t800emu::plan {

// The scenario of a case; `topologies` are the sweep's, loaded in its order.
session::Scenario scenario_of(const std::vector<net::Topology>& topologies, const Case& c);

// Builds the case's session without running it: throws net::TopologyError for what does not fit
// (an unknown PARAM, a bad value: at the sweep file's line and column).
void check(const session::Registry& registry, const std::vector<net::Topology>& topologies, const Case& c);

// Runs a case. When `stop` becomes true the run is dropped (std::nullopt): an interrupted sweep
// keeps only whole cases.
std::optional<CaseResult> run_case(const session::Registry& registry, const std::vector<net::Topology>& topologies,
                                   const Case& c, const std::atomic<bool>* stop = nullptr);

// The sweep's topology files, read in order; throws net::TopologyError.
std::vector<net::Topology> load_topologies(const Sweep& sweep);

}  // namespace t800emu::plan
