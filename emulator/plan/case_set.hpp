#pragma once
// A sweep expanded into its cases, in a fixed order (docs/planning.md, "Cases"): family by
// family; within one, topology, processor speed, link speed, then the list axes (the first
// slowest), then the samples. A random axis's value is drawn from the sweep's seed and the case's
// index alone, so a case is the same whichever thread or rank runs it.
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/plan/sweep.hpp"
#include "emulator/program/parameter.hpp"

namespace t800emu::plan {

struct Case {
  std::uint64_t index = 0;
  std::size_t family = 0;
  std::size_t topology = 0;     // into Sweep::topologies
  const Choice* cpu_speed = nullptr;   // null: as the topology says
  const Choice* link_speed = nullptr;
  std::vector<program::ParameterSetting> settings;  // one per axis, the axis's order
};

// The number of cases; throws net::TopologyError (at the family) past sweep_limits::max_cases.
std::uint64_t case_count(const Sweep& sweep);

// Every case (case_count of them).
std::vector<Case> expand(const Sweep& sweep);

// The value a random axis takes in a case: uniform or log-uniform in [low, high], from
// (seed, case index, axis position) by SplitMix64, so that it does not depend on the order cases
// are made or run in.
double draw(const Axis& axis, std::uint64_t seed, std::uint64_t case_index, std::size_t axis_position);

// A number as a PARAM value: the shortest text that reads back as the same double.
std::string number_text(double value);

}  // namespace t800emu::plan
