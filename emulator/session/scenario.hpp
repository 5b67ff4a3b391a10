#pragma once
// The session API: a typed Scenario (a topology, the program it names from a registry, and
// settings) runs to a report. `t800emu run`, `compare`, `graph`, the benchmark and tests all go
// through it.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/occam/probe.hpp"
#include "emulator/program/parameter.hpp"
#include "emulator/program/precedence_graph.hpp"
#include "emulator/program/program_record.hpp"
#include "emulator/report/run_summary.hpp"
#include "emulator/session/registry.hpp"

namespace t800emu::session {

// What the host did for a run, for the benchmark (not part of the report: it depends on the
// emulator's implementation, not on the emulated network).
struct HostCounters {
  std::uint64_t kernel_events = 0;       // events the kernel ran
  std::uint64_t link_kernel_events = 0;  // of which the links scheduled
  std::uint64_t link_messages = 0;       // messages completed over all links, both directions
};

struct Scenario {
  net::Topology topology;
  // Settings after the topology's PARAMs (later wins): the command line's, a sweep's.
  std::vector<program::ParameterSetting> settings;
  // Every link in its packet-by-packet reference mode (Link::set_detailed): the same report,
  // slower; for checking the fast path on whole networks.
  bool detailed_links = false;
  HostCounters* counters = nullptr;  // filled in at the end of a run, if given
  // An observer of the run (processors, links, the program's marks); off when null. It only
  // watches: the report is the same with or without.
  occam::Probe* probe = nullptr;
  // Every processor without direct switches (Processor::set_direct_switches): each dispatch
  // waits for an event, as the reference the differential tests compare against. The same
  // report, slower.
  bool queued_switches = false;
  // Given each period's row as it ends (`t800emu run --csv`); off when null. It only watches.
  program::PeriodObserver* period_observer = nullptr;
  // The plant behind the controller, instead of the controller's own (`t800emu serve`: the
  // robot at the far end of the host link); empty for the controller's own.
  PlantSource plant_source = {};
};

// The emulated program failed: deadlock, a process threw, the time bound was reached.
class EmulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint64_t kMaxPeriods = 100'000'000;  // 100 000 s of emulated time at 1 ms

// The parameters every periodic program has (periods, period.us, max.time.s) and those of any
// program (max.time.s), for listings.
std::vector<program::ParameterSpec> session_parameters(bool periodic);

// One scenario, built and ready to run: the network, the program's processes, the record.
// Throws net::TopologyError when the scenario does not fit (unknown program, bad PARAM, PLACE).
class Session {
 public:
  Session(const Registry& registry, const Scenario& scenario);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();

  // Runs every event up to `limit` (and never past the run's time bound); for stepping a run,
  // as the soak benchmark does. Throws EmulationError if a process fails.
  sim::Kernel::Outcome advance(sim::Time limit);
  // Runs to the end and reports; throws EmulationError for a deadlock, a failing process or the
  // time bound.
  report::RunSummary finish();
  // The report of the periods completed so far, for a run stopped before its end (`serve` on
  // Ctrl-C); the plant's own metrics, which it gives at the end, are not in it.
  report::RunSummary summary_so_far() const;

  const program::ProgramRecord& record() const;
  net::Network& network();
  double period_s() const;
  std::uint64_t periods() const;  // the periods the run is to emulate
  sim::Time time_bound() const;    // advance() never goes past it (max.time.s)

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Session(registry, scenario).finish().
report::RunSummary run(const Registry& registry, const Scenario& scenario);

// The controller a scenario's program runs, resolved as a run resolves it: what the far end of
// the host link needs to build the same plant (`t800emu plant --connect`). Throws
// net::TopologyError as a run would, and for a program that runs no controller.
struct ControllerSetup {
  const program::Controller* controller = nullptr;
  program::ParameterValues values;
  program::ControllerShape shape;
  double period_s = 0;
  std::uint64_t periods = 0;
};
ControllerSetup controller_setup(const Registry& registry, const Scenario& scenario);

// The precedence graph of the controller a scenario's program runs, with each operation's
// cycles on the first processor the topology declares (its speed grade and memory).
struct GraphResult {
  program::ControllerShape shape;
  program::PrecedenceGraph graph;
  std::string grade;  // "20"
};
GraphResult graph(const Registry& registry, const Scenario& scenario);

}  // namespace t800emu::session
