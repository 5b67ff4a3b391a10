#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "emulator/net/network.hpp"
#include "emulator/program/operation_cycles.hpp"
#include "emulator/session/scenario.hpp"

namespace t800emu::session {

namespace {

using net::TopologyError;
using program::ParameterSpec;

constexpr double kMinBoundS = 1e-6, kMaxBoundS = 1e5;

// The program a topology names, or an error at its PROGRAM line.
const ProgramSpec& program_of(const Registry& registry, const net::Topology& t) {
  if (const ProgramSpec* p = registry.program(t.program)) return *p;
  std::string known;
  for (const auto& p : registry.programs()) known += (known.empty() ? "" : ", ") + p.name;
  throw TopologyError(t.program_where, fmt::format("unknown program '{}' (expected one of: {})", t.program, known));
}

// Everything a scenario sets, in order: the topology's PARAMs, then the scenario's own.
std::vector<program::ParameterSetting> all_settings(const Scenario& s) {
  auto out = program::settings_from(s.topology);
  out.insert(out.end(), s.settings.begin(), s.settings.end());
  return out;
}

struct Resolved {
  const ProgramSpec* program = nullptr;
  const program::Controller* controller = nullptr;
  program::ParameterValues values;
  std::uint64_t periods = 0;
  double period_s = 0;
  double bound_s = 0;  // the emulated time at which a run that has not ended is stopped
};

Resolved resolve(const Registry& registry, const Scenario& scenario) {
  Resolved r;
  r.program = &program_of(registry, scenario.topology);
  const auto settings = all_settings(scenario);
  std::vector<ParameterSpec> specs = session_parameters(r.program->periodic);
  specs.insert(specs.end(), r.program->parameters.begin(), r.program->parameters.end());
  if (r.program->uses_controller) {
    // PARAM controller picks whose parameters the others are checked against: resolve it first.
    std::vector<std::string> names;
    for (const auto& c : registry.controllers()) names.push_back(c->name());
    if (names.empty()) throw TopologyError(scenario.topology.program_where, fmt::format("program {} needs a controller, and none is registered", r.program->name));
    const ParameterSpec choice = ParameterSpec::choice("controller", names, names.front(), "the control kernel the program runs");
    std::vector<program::ParameterSetting> only;
    for (const auto& s : settings) {
      if (s.name == "controller") only.push_back(s);
    }
    const auto chosen = program::ParameterValues::resolve({choice}, only);
    r.controller = registry.controller(chosen.choice("controller"));
    specs.push_back(choice);
    const auto own = r.controller->parameters();
    specs.insert(specs.end(), own.begin(), own.end());
  }
  r.values = program::ParameterValues::resolve(specs, settings);
  if (r.controller != nullptr) r.controller->check(r.values, scenario.topology);
  if (r.program->periodic) {
    r.periods = r.values.count("periods");
    r.period_s = static_cast<double>(r.values.count("period.us")) * 1e-6;
    // Emulated time is int64 picoseconds (sim/time.hpp): periods x period must fit.
    const double limit_s = static_cast<double>(sim::Duration::max().ps()) / 1e12;
    if (static_cast<double>(r.periods) * r.period_s > limit_s) {
      const net::SourceLocation* at = r.values.set_at("periods");
      const bool command_line = at == nullptr || at->file == "command line";
      throw TopologyError(at ? *at : net::SourceLocation{"command line"},
                          fmt::format("{} {} of {:.0f} us is more emulated time than the limit of {:.0f} s",
                                      command_line ? "--periods" : "PARAM periods =", r.periods, r.period_s * 1e6, std::floor(limit_s)));
    }
  }
  // Twice the periods asked for, or the user's bound; a program without periods runs until it
  // ends or the bound stops it.
  if (r.values.set_at("max.time.s") != nullptr) r.bound_s = r.values.number("max.time.s");
  else if (r.program->periodic) r.bound_s = 2.0 * static_cast<double>(r.periods) * r.period_s + 1.0;
  else r.bound_s = r.values.number("max.time.s");
  return r;
}

std::string memory_text(const t800::MemoryConfig& m) {
  using t800::MemoryPlace;
  if (m.all_onchip()) return "on-chip RAM";
  const std::string waits = fmt::format("{} wait state{}", m.wait_states, m.wait_states == 1 ? "" : "s");
  if (m.workspace == MemoryPlace::external && m.code == MemoryPlace::external) return "external memory, " + waits;
  if (m.code == MemoryPlace::external) return "workspace on-chip, code in external memory, " + waits;
  return "workspace in external memory, " + waits + ", code on-chip";
}

// A processor whose on-chip part of the memory map exceeds the 4 KB: a warning at its NODE line.
std::string onchip_overflow(const net::NodeSpec& node, const t800::MemoryMap& m, const t800::MemoryConfig& c) {
  std::string parts = fmt::format("{} reserved", t800::facts::onchip_reserved_bytes);
  if (c.workspace == t800::MemoryPlace::onchip) parts += fmt::format(", workspace {}", m.workspace_bytes);
  if (c.code == t800::MemoryPlace::onchip) parts += fmt::format(", code {}", m.code_bytes);
  return fmt::format("{}:{}:{}: node {}: MEMORY onchip needs {} bytes of on-chip RAM ({}), more than its {}{}",
                     node.where.file, node.where.line, node.where.column, node.name, m.onchip_bytes, parts,
                     t800::facts::onchip_bytes,
                     c.code == t800::MemoryPlace::onchip ? " (CODE external puts the code in external memory)" : "");
}

std::string timer_name(std::uint32_t tick_ns) { return tick_ns == t800::facts::timer1_tick_ns ? "timer 1" : "timer 0"; }

report::RunSummary summarise(const net::Topology& topology, const Resolved& s, net::Network& network,
                             const program::ProgramRecord& record) {
  report::RunSummary r;
  r.version = T800EMU_VERSION;
  r.topology = topology.file;
  r.program = topology.program;
  if (s.controller != nullptr) {
    r.description = s.controller->description(s.values);
    r.settings = s.controller->settings(s.values);
  }
  r.warnings = record.warnings;
  r.console_screen = record.console_screen;
  r.console_error = record.console_error;
  r.periodic = s.program->periodic;
  r.period_us = record.period.ps() > 0 ? record.period.as_us() : s.period_s * 1e6;
  r.periods = record.periods;
  const double n = record.periods > 0 ? static_cast<double>(record.periods) : 1.0;
  std::string timer;
  for (const auto& l : record.levels) {
    const std::string t = timer_name(l.timer_tick_ns);
    timer = timer.empty() || timer == t ? t : "mixed";
  }
  r.level_timer = timer.empty() ? "timer 0" : timer;
  for (std::size_t i = 0; i < record.levels.size(); ++i) {
    const auto& l = record.levels[i];
    report::LevelSummary ls;
    ls.level = static_cast<int>(i + 1);
    ls.timer = timer_name(l.timer_tick_ns);
    ls.timer_us_mean = static_cast<double>(l.ticks_sum) * (l.timer_tick_ns / 1000.0) / n;
    ls.ticks_min = l.samples > 0 ? l.ticks_min : 0;
    ls.ticks_max = l.ticks_max;
    ls.exact_us_mean = l.exact_sum.as_us() / n;
    ls.reference_us = l.reference_us;
    r.total_timer_us += ls.timer_us_mean;
    r.total_exact_us += ls.exact_us_mean;
    r.levels.push_back(ls);
  }
  r.reference_total_us = record.reference_total_us;
  r.latency_worst_us = record.latency_worst.as_us();
  r.latency_mean_us = record.latency_sum.as_us() / n;
  r.latency_min_us = record.latencies.min().as_us();
  r.latency_p50_us = record.latencies.percentile(50).as_us();
  r.latency_p99_us = record.latencies.percentile(99).as_us();
  r.latency_jitter_us = record.latencies.jitter().as_us();
  r.latency_resolution_ps = record.latencies.resolution_ps();
  r.throughput_per_s = record.cycle_worst.ps() > 0 ? 1.0 / record.cycle_worst.as_s() : 0;
  r.deadline_misses = record.deadline_misses;
  const sim::Duration elapsed = network.kernel().now().since_start();
  r.emulated_s = elapsed.as_s();
  const double e = static_cast<double>(elapsed.ps() > 0 ? elapsed.ps() : 1);
  for (const auto& cpu : network.processors()) {
    report::ProcessorSummary p;
    p.name = cpu->name();
    p.type = topology.nodes[r.processors.size()].type + "-" + cpu->clock().grade();
    p.memory = memory_text(cpu->memory());
    const t800::MemoryMap map = t800::memory_map(cpu->memory_use(), cpu->memory());
    p.workspace_bytes = map.workspace_bytes;
    p.code_bytes = map.code_bytes;
    p.onchip_bytes = map.onchip_bytes;
    p.onchip_capacity = static_cast<std::uint64_t>(t800::facts::onchip_bytes);
    if (!map.fits_onchip()) r.warnings.push_back(onchip_overflow(topology.nodes[r.processors.size()], map, cpu->memory()));
    p.busy_share = static_cast<double>(cpu->busy().ps()) / e;
    p.busy_high_share = static_cast<double>(cpu->busy(occam::Priority::high).ps()) / e;
    p.preemptions = cpu->preemptions();
    p.timeslices = cpu->timeslices();
    r.processors.push_back(p);
  }
  double cpu_busy = 0, link_busy = 0;
  for (const auto& cpu : network.processors()) cpu_busy += static_cast<double>(cpu->busy().ps());
  for (const auto& conn : network.connections()) {
    for (const auto side : {link::Side::a, link::Side::b}) {
      report::LinkSummary l;
      l.name = side == link::Side::a ? fmt::format("{}.link{} -> {}.link{}", conn.a, conn.link_a, conn.b, conn.link_b)
                                     : fmt::format("{}.link{} -> {}.link{}", conn.b, conn.link_b, conn.a, conn.link_a);
      l.mbit_per_s = conn.link->mbit_per_s();
      l.bytes = conn.link->bytes(side);
      l.busy_share = static_cast<double>(conn.link->busy(side).ps()) / e;
      link_busy += static_cast<double>(conn.link->busy(side).ps());
      r.links.push_back(l);
    }
  }
  r.communication_share = link_busy + cpu_busy > 0 ? link_busy / (link_busy + cpu_busy) : 0;
  r.outputs_name = record.outputs_name;
  r.hash_name = record.output_name;
  r.output_names = record.output_names;
  r.output_unit = record.output_unit;
  r.last_outputs = record.last_outputs;
  r.output_hash = record.output_hash;
  for (const auto& m : record.metrics) r.metrics.push_back({m.key, m.label, m.value, m.unit, m.decimals});
  return r;
}

}  // namespace

std::vector<ParameterSpec> session_parameters(bool periodic) {
  std::vector<ParameterSpec> out;
  if (periodic) {
    out.push_back(ParameterSpec::count("periods", "", 1, kMaxPeriods, "1000", "control periods to emulate"));
    out.push_back(ParameterSpec::count("period.us", "us", 100, 1'000'000, "1000",
                                       "the sampling period Delta T; the program keeps it in whole ticks of the timer it waits on"));
  }
  ParameterSpec bound = ParameterSpec::number("max.time.s", "s", kMinBoundS, kMaxBoundS, "1000",
                                              "stop a run that has not ended by this emulated time (exit 1)");
  if (periodic) bound.default_shown = "2 x periods x period + 1 s";
  out.push_back(bound);
  return out;
}

struct Session::State {
  Resolved s;
  const Scenario scenario;  // a copy: a Session may outlive the Scenario it was made from
  // Declared before the network so that they outlive it: ~Network destroys the unfinished
  // coroutine frames first, and those may refer to the program's channels and the record.
  program::ProgramRecord record;
  std::unique_ptr<ProgramInstance> instance;
  net::Network network;
  sim::Time bound;
  State(const Registry& registry, const Scenario& sc) : s(resolve(registry, sc)), scenario(sc), network(scenario.topology) {
    if (scenario.probe != nullptr) network.set_probe(scenario.probe);  // before any process exists
    record.observer = scenario.period_observer;
    if (sc.queued_switches) {
      for (const auto& cpu : network.processors()) cpu->set_direct_switches(false);
    }
    const ProgramContext context{scenario.topology, network, s.values, record, s.controller, s.periods, s.period_s,
                                 scenario.plant_source ? &scenario.plant_source : nullptr};
    instance = s.program->build(context);
    if (sc.detailed_links) {
      for (const auto& conn : network.connections()) conn.link->set_detailed(true);
    }
    // Clamped to the largest time (the default bound of a run near the time limit is beyond it).
    const double bound_ps = std::min(s.bound_s * 1e12, static_cast<double>(sim::Duration::max().ps()) * 0.999);
    bound = sim::Time::at(sim::Duration::ps(static_cast<std::int64_t>(bound_ps)));
  }
};

Session::Session(const Registry& registry, const Scenario& scenario) : state_(std::make_unique<State>(registry, scenario)) {}
Session::~Session() = default;
const program::ProgramRecord& Session::record() const { return state_->record; }
net::Network& Session::network() { return state_->network; }
double Session::period_s() const { return state_->s.period_s; }
std::uint64_t Session::periods() const { return state_->s.periods; }
sim::Time Session::time_bound() const { return state_->bound; }

sim::Kernel::Outcome Session::advance(sim::Time limit) {
  net::Network& network = state_->network;
  try {
    return network.kernel().run(std::min(limit, state_->bound));
  } catch (const sim::ProcessError& e) {
    std::string what = fmt::format("emulation error at {}: {}", network.kernel().now(), e.what());
    // A broken invariant is the emulator's bug, not the program's: it leaves as a logic_error,
    // which the command line reports as an internal error (exit 3), not exit 1.
    if (e.internal()) throw std::logic_error(what);
    throw EmulationError(what);
  }
}

report::RunSummary Session::finish() {
  net::Network& network = state_->network;
  const sim::Kernel::Outcome outcome = advance(state_->bound);
  if (outcome == sim::Kernel::Outcome::idle) {
    throw EmulationError(fmt::format("deadlock at {}: every process is blocked and nothing is pending\n{}",
                                     network.kernel().now(), network.blocked_processes()));
  }
  if (outcome == sim::Kernel::Outcome::time_limit) {
    throw EmulationError(fmt::format("stopped at the time bound of {:.6f} s emulated (--max-time) before the run ended\n{}",
                                     state_->s.bound_s, network.blocked_processes()));
  }
  if (state_->scenario.counters != nullptr) {
    HostCounters& c = *state_->scenario.counters;
    c = {};
    c.kernel_events = network.kernel().events_processed();
    for (const auto& conn : network.connections()) {
      c.link_kernel_events += conn.link->kernel_events();
      c.link_messages += conn.link->messages(link::Side::a) + conn.link->messages(link::Side::b);
    }
  }
  return summarise(state_->scenario.topology, state_->s, network, state_->record);
}

report::RunSummary Session::summary_so_far() const { return summarise(state_->scenario.topology, state_->s, state_->network, state_->record); }

report::RunSummary run(const Registry& registry, const Scenario& scenario) { return Session(registry, scenario).finish(); }

ControllerSetup controller_setup(const Registry& registry, const Scenario& scenario) {
  Resolved s = resolve(registry, scenario);
  if (s.controller == nullptr) {
    throw TopologyError(scenario.topology.program_where, fmt::format("program {} runs no registered controller: it has no plant", s.program->name));
  }
  ControllerSetup out{s.controller, std::move(s.values), {}, s.period_s, s.periods};
  out.shape = s.controller->shape(out.values);
  return out;
}

GraphResult graph(const Registry& registry, const Scenario& scenario) {
  const Resolved s = resolve(registry, scenario);
  if (s.controller == nullptr) {
    throw TopologyError(scenario.topology.program_where,
                        fmt::format("program {} runs no registered controller: it has no precedence graph", s.program->name));
  }
  GraphResult out;
  out.shape = s.controller->shape(s.values);
  // Each operation costed once, in program order, with the first processor's memory (its clock
  // only turns the cycles into time).
  net::Network network(scenario.topology);
  const t800::Processor& cpu = *network.processors().front();
  out.grade = cpu.clock().grade();
  const auto cycles = program::operation_cycles(*s.controller, s.values, s.period_s, cpu.memory());
  out.graph = program::precedence_graph(out.shape, cycles);
  return out;
}

}  // namespace t800emu::session
