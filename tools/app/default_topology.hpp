#pragma once
// The embedded default: topologies/single.top, compiled in (the paper's case study).
namespace t800emu::app {
const char* default_topology_text();
inline constexpr const char* kDefaultTopologyName = "single.top (embedded default)";
}  // namespace t800emu::app
