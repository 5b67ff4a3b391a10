#pragma once
// Runs a topology and summarises it: what `t800emu run` does, callable from tests.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "emulator/net/topology.hpp"
#include "emulator/report/run_summary.hpp"
#include "occam_kernels/programs.hpp"

namespace t800emu::app {

// What the host did for a run, for the benchmark (not part of the report: it depends on the
// emulator's implementation, not on the emulated network).
struct HostCounters {
  std::uint64_t kernel_events = 0;       // events the kernel ran
  std::uint64_t link_kernel_events = 0;  // of which the links scheduled
  std::uint64_t link_messages = 0;       // messages completed over all links, both directions
};

// Command-line settings; each overrides the topology's PARAM of the same name.
struct RunOptions {
  std::optional<std::uint64_t> periods;
  std::optional<std::string> precision;   // REAL32 | REAL64
  std::optional<std::string> trig;        // once | where-written
  std::optional<std::string> parameters;  // VAL | variables
  std::optional<double> max_time_s;       // stop a runaway emulation
  kernels::ProgramTable programs;          // programs besides the shipped ones (tests)
  HostCounters* counters = nullptr;        // filled in at the end of a run, if given
  // Every link in its packet-by-packet reference mode (Link::set_detailed): the same report,
  // slower; for checking the fast path on whole networks.
  bool detailed_links = false;
};

// The emulated program failed: deadlock, a process threw, the time bound was reached.
class EmulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint64_t kMaxPeriods = 100'000'000;  // 100 000 s of emulated time at 1 ms

// Throws net::TopologyError for input errors and EmulationError for emulation failures.
report::RunSummary run_topology(const net::Topology& topology, const RunOptions& options);

// The embedded default: topologies/single.top, compiled in.
const char* default_topology_text();
inline constexpr const char* kDefaultTopologyName = "single.top (embedded default)";

}  // namespace t800emu::app
