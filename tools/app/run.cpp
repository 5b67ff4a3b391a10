#include "tools/app/run.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "emulator/net/network.hpp"
#include "occam_kernels/control_loop.hpp"
#include "occam_kernels/paper_reference.hpp"
#include "occam_kernels/programs.hpp"

namespace t800emu::app {

namespace {

using net::ParamSpec;
using net::TopologyError;

double parse_number(const ParamSpec& p, double lo, double hi) {
  double v = 0;
  const char* end = p.value.data() + p.value.size();
  auto [ptr, ec] = std::from_chars(p.value.data(), end, v);
  if (ec != std::errc{} || ptr != end || !std::isfinite(v)) {
    throw TopologyError(p.where, fmt::format("PARAM {}: '{}' is not a number", p.name, p.value));
  }
  if (v < lo || v > hi) {
    throw TopologyError(p.where, fmt::format("PARAM {} = {} is out of range (expected {} .. {})", p.name, p.value, lo, hi));
  }
  return v;
}

std::uint64_t parse_count(const ParamSpec& p, std::uint64_t lo, std::uint64_t hi) {
  // Read as signed, so that a negative count is reported as out of range, not as not a number.
  std::int64_t v = 0;
  const char* end = p.value.data() + p.value.size();
  auto [ptr, ec] = std::from_chars(p.value.data(), end, v);
  if (ec != std::errc{} || ptr != end) {
    throw TopologyError(p.where, fmt::format("PARAM {}: '{}' is not a whole number", p.name, p.value));
  }
  if (v < 0 || static_cast<std::uint64_t>(v) < lo || static_cast<std::uint64_t>(v) > hi) {
    throw TopologyError(p.where, fmt::format("PARAM {} = {} is out of range (expected {} .. {})", p.name, p.value, lo, hi));
  }
  return v;
}

template <class E>
E parse_choice(const std::string& name, const std::string& value, const net::SourceLocation& where,
               std::initializer_list<std::pair<const char*, E>> choices) {
  std::string expected;
  for (const auto& [word, e] : choices) {
    if (value == word) return e;
    expected += (expected.empty() ? "" : " or ") + std::string(word);
  }
  throw TopologyError(where, fmt::format("{} '{}' is not known (expected {})", name, value, expected));
}

struct Settings {
  kernels::ControlLoopConfig loop;
  double max_time_s = 0;
};

Settings settings_from(const net::Topology& t, const RunOptions& o) {
  Settings s;
  auto& opt = s.loop.options;
  std::string precision = "REAL32", trig = "once", parameters = "VAL";
  net::SourceLocation precision_at{"command line"}, trig_at{"command line"}, parameters_at{"command line"};
  for (const auto& p : t.params) {
    if (p.name == "periods") s.loop.periods = parse_count(p, 1, kMaxPeriods);
    else if (p.name == "period.us") opt.period_s = parse_count(p, 100, 1'000'000) * 1e-6;
    else if (p.name == "precision") { precision = p.value; precision_at = p.where; }
    else if (p.name == "trig") { trig = p.value; trig_at = p.where; }
    else if (p.name == "parameters") { parameters = p.value; parameters_at = p.where; }
    else if (p.name == "error.checks") {
      opt.compile.error_checks = parse_choice<bool>("error.checks", p.value, p.where, {{"on", true}, {"off", false}});
    } else if (p.name == "max.time.s") s.max_time_s = parse_number(p, 1e-6, 1e5);
    else if (!kernels::is_robot_parameter(p.name)) {
      throw TopologyError(p.name_where, fmt::format("unknown PARAM '{}'", p.name));
    } else {
      kernels::set_robot_parameter(s.loop.robot, p.name, parse_number(p, kernels::robot_parameter_minimum(p.name), 1e6));
    }
  }
  if (!(s.loop.robot.m2() > 0)) {
    // d2 = (mL2 dL2 + M l2) / m2: link 2 with its load must have a mass.
    const ParamSpec* at = t.find_param("M") ? t.find_param("M") : t.find_param("mL2");
    throw TopologyError(at ? at->where : t.program_where, "PARAM mL2 + M must be > 0 (link 2 with its load needs a mass)");
  }
  if (o.periods) {
    if (*o.periods < 1 || *o.periods > kMaxPeriods) {
      throw TopologyError({"command line"}, fmt::format("--periods {} is out of range (expected 1 .. {})", *o.periods, kMaxPeriods));
    }
    s.loop.periods = *o.periods;
  }
  // Emulated time is int64 picoseconds (sim/time.hpp): periods x period must fit.
  const double limit_s = static_cast<double>(sim::Duration::max().ps()) / 1e12;
  if (static_cast<double>(s.loop.periods) * opt.period_s > limit_s) {
    const ParamSpec* at = t.find_param("periods");
    throw TopologyError(o.periods || at == nullptr ? net::SourceLocation{"command line"} : at->where,
                        fmt::format("{} = {} of {:.0f} us is more emulated time than the limit of {:.0f} s",
                                    o.periods ? "--periods" : "PARAM periods", s.loop.periods, opt.period_s * 1e6,
                                    std::floor(limit_s)));
  }
  if (o.precision) { precision = *o.precision; precision_at = {"command line"}; }
  if (o.trig) { trig = *o.trig; trig_at = {"command line"}; }
  if (o.parameters) { parameters = *o.parameters; parameters_at = {"command line"}; }
  if (o.max_time_s) s.max_time_s = *o.max_time_s;
  opt.precision = parse_choice<kernels::Precision>("precision", precision, precision_at,
                                                   {{"REAL32", kernels::Precision::real32}, {"REAL64", kernels::Precision::real64}});
  opt.trig = parse_choice<kernels::TrigPlacement>("trig", trig, trig_at,
                                                  {{"once", kernels::TrigPlacement::once}, {"where-written", kernels::TrigPlacement::where_written}});
  opt.parameters_as_variables = parse_choice<bool>("parameters", parameters, parameters_at, {{"VAL", false}, {"variables", true}});
  return s;
}

std::string memory_text(const t800::MemoryConfig& m) {
  if (!m.external) return "on-chip RAM";
  return fmt::format("external memory, {} wait state{}", m.wait_states, m.wait_states == 1 ? "" : "s");
}

}  // namespace

report::RunSummary run_topology(const net::Topology& topology, const RunOptions& options) {
  const Settings s = settings_from(topology, options);
  net::Network network(topology);
  kernels::ControlRecord record;
  auto program = kernels::build_program(topology, network, s.loop, record, options.programs);
  if (options.detailed_links) {
    for (const auto& conn : network.connections()) conn.link->set_detailed(true);
  }

  // A run that has not finished by this emulated time is stopped: twice the periods asked for,
  // or the user's bound.
  const double bound_s = s.max_time_s > 0 ? s.max_time_s : 2.0 * static_cast<double>(s.loop.periods) * s.loop.options.period_s + 1.0;
  // Clamped to the largest time (the default bound of a run near the time limit is beyond it).
  const double bound_ps = std::min(bound_s * 1e12, static_cast<double>(sim::Duration::max().ps()) * 0.999);
  const auto limit = sim::Time::at(sim::Duration::ps(static_cast<std::int64_t>(bound_ps)));
  sim::Kernel::Outcome outcome;
  try {
    outcome = network.kernel().run(limit);
  } catch (const sim::ProcessError& e) {
    std::string what = fmt::format("emulation error at {}: {}", network.kernel().now(), e.what());
    // A broken invariant is the emulator's bug, not the program's: it leaves as a logic_error,
    // which the command line reports as an internal error (exit 3), not exit 1.
    if (e.internal()) throw std::logic_error(what);
    throw EmulationError(what);
  }
  if (outcome == sim::Kernel::Outcome::idle) {
    throw EmulationError(fmt::format("deadlock at {}: every process is blocked and nothing is pending\n{}",
                                     network.kernel().now(), network.blocked_processes()));
  }
  if (outcome == sim::Kernel::Outcome::time_limit) {
    throw EmulationError(fmt::format("stopped at the time bound of {:.6f} s emulated (--max-time) before the run ended\n{}",
                                     bound_s, network.blocked_processes()));
  }

  if (options.counters != nullptr) {
    HostCounters& c = *options.counters;
    c = {};
    c.kernel_events = network.kernel().events_processed();
    for (const auto& conn : network.connections()) {
      c.link_kernel_events += conn.link->kernel_events();
      c.link_messages += conn.link->messages(link::Side::a) + conn.link->messages(link::Side::b);
    }
  }

  report::RunSummary r;
  r.version = T800EMU_VERSION;
  r.topology = topology.file;
  r.program = topology.program;
  r.precision = kernels::to_string(s.loop.options.precision);
  r.trig = kernels::to_string(s.loop.options.trig);
  r.parameters = s.loop.options.parameters_as_variables ? "variables" : "VAL";
  r.period_us = s.loop.options.period_s * 1e6;
  r.periods = record.periods;
  const double n = record.periods > 0 ? static_cast<double>(record.periods) : 1.0;
  const double tick_us = record.timer_tick_ns / 1000.0;
  r.level_timer = record.timer_tick_ns == t800::facts::timer0_tick_ns ? "timer 0" : "timer 1";
  for (int i = 0; i < 4; ++i) {
    const auto& l = record.levels[static_cast<std::size_t>(i)];
    report::LevelSummary ls;
    ls.level = i + 1;
    ls.timer_us_mean = static_cast<double>(l.ticks_sum) * tick_us / n;
    ls.ticks_min = record.periods ? l.ticks_min : 0;
    ls.ticks_max = l.ticks_max;
    ls.exact_us_mean = l.exact_sum.as_us() / n;
    ls.paper_us = kernels::paper::level_us[static_cast<std::size_t>(i)];
    r.total_timer_us += ls.timer_us_mean;
    r.total_exact_us += ls.exact_us_mean;
    r.levels.push_back(ls);
  }
  r.paper_total_us = kernels::paper::total_us;
  r.latency_worst_us = record.latency_worst.as_us();
  r.latency_mean_us = record.latency_sum.as_us() / n;
  r.throughput_per_s = record.cycle_worst.ps() > 0 ? 1.0 / record.cycle_worst.as_s() : 0;
  r.deadline_misses = record.deadline_misses;
  r.emulated_s = network.kernel().now().since_start().as_s();
  const sim::Duration elapsed = network.kernel().now().since_start();
  for (const auto& cpu : network.processors()) {
    report::ProcessorSummary p;
    p.name = cpu->name();
    p.type = topology.nodes[r.processors.size()].type + "-" + cpu->clock().grade();
    p.memory = memory_text(cpu->memory());
    const double e = static_cast<double>(elapsed.ps() > 0 ? elapsed.ps() : 1);
    p.busy_share = static_cast<double>(cpu->busy().ps()) / e;
    p.busy_high_share = static_cast<double>(cpu->busy(occam::Priority::high).ps()) / e;
    p.preemptions = cpu->preemptions();
    p.timeslices = cpu->timeslices();
    r.processors.push_back(p);
  }
  for (const auto& conn : network.connections()) {
    for (const auto side : {link::Side::a, link::Side::b}) {
      report::LinkSummary l;
      l.name = side == link::Side::a ? fmt::format("{}.link{} -> {}.link{}", conn.a, conn.link_a, conn.b, conn.link_b)
                                     : fmt::format("{}.link{} -> {}.link{}", conn.b, conn.link_b, conn.a, conn.link_a);
      l.mbit_per_s = conn.link->mbit_per_s();
      l.bytes = conn.link->bytes(side);
      l.busy_share = static_cast<double>(conn.link->busy(side).ps()) / static_cast<double>(elapsed.ps() > 0 ? elapsed.ps() : 1);
      r.links.push_back(l);
    }
  }
  double cpu_busy = 0, link_busy = 0;
  for (const auto& cpu : network.processors()) cpu_busy += static_cast<double>(cpu->busy().ps());
  for (const auto& conn : network.connections()) {
    for (const auto side : {link::Side::a, link::Side::b}) link_busy += static_cast<double>(conn.link->busy(side).ps());
  }
  r.communication_share = link_busy + cpu_busy > 0 ? link_busy / (link_busy + cpu_busy) : 0;
  r.last_torques = record.last_torques;
  r.torque_hash = record.torque_hash;
  r.worst_tracking_error_rad = record.worst_tracking_error;
  return r;
}

}  // namespace t800emu::app
