#include "occam_kernels/programs/periodic.hpp"

#include <cmath>

#include <algorithm>

#include <fmt/format.h>

#include "emulator/program/precedence_graph.hpp"
#include "emulator/occam/environment.hpp"
#include "emulator/t800/cost_table.hpp"

namespace t800emu::kernels {


std::uint32_t message_bytes(std::size_t n, std::size_t value_bytes, const net::SourceLocation& where) {
  if (n > kMaxMessageValues) {
    throw net::TopologyError(where, fmt::format("a message of {} values is more than the {} one channel carries", n, kMaxMessageValues));
  }
  return static_cast<std::uint32_t>(n * value_bytes);
}

PeriodTimer PeriodTimer::for_process(const occam::Process& p, double period_s, program::ProgramRecord& record) {
  const bool high = p.priority() == occam::Priority::high;
  PeriodTimer t;
  t.tick_ns = high ? t800::facts::timer0_tick_ns : t800::facts::timer1_tick_ns;
  const double tick_s = 1e-9 * t.tick_ns;
  t.ticks = static_cast<std::uint32_t>(std::max<long long>(1, std::llround(period_s / tick_s)));
  const sim::Duration kept = sim::Duration::ns(static_cast<std::int64_t>(t.ticks) * t.tick_ns);
  if (record.period.ps() == 0) {
    record.period = kept;
    const auto asked = static_cast<std::int64_t>(std::llround(period_s * 1e9));
    if (kept.ps() != asked * 1000) {
      record.warnings.push_back(fmt::format(
          "period.us = {} is not a whole number of ticks of timer {} ({} us, the clock a {}-priority process reads): "
          "the program waits {} ticks, a period of {:.0f} us, and deadlines are judged against it",
          static_cast<double>(asked) / 1000.0, high ? 0 : 1, t.tick_ns / 1000, high ? "high" : "low", t.ticks, kept.as_us()));
    }
  }
  return t;
}

std::vector<std::string> mark_labels(std::size_t levels) {
  std::vector<std::string> out{"sample"};
  for (std::size_t l = 1; l <= levels; ++l) out.push_back(fmt::format("level {}", l));
  out.push_back("levels end");
  return out;
}

std::vector<std::vector<std::size_t>> operations_by_level(const program::ControllerShape& shape) {
  const auto graph = program::precedence_graph(shape);
  std::vector<std::vector<std::size_t>> out;
  for (const auto& level : graph.levels) out.push_back(level.operations);
  return out;
}

PeriodLoop::PeriodLoop(t800::Workspace& ws, std::uint64_t periods, std::uint32_t period_ticks, Kind kind)
    : next_(ws),
      k_(ws),
      n_(ws, static_cast<std::int32_t>(periods)),
      period_ticks_(static_cast<std::int32_t>(period_ticks)),
      kind_(kind),
      loop_(ws) {
  (void)loop_.test(test());  // the entry test, before the first period (no time is read yet)
}

t800::Cond PeriodLoop::test() { return kind_ == Kind::forever ? t800::Cond::constant(true) : k_ < n_; }

void PeriodLoop::charge_next() { next_ = t800::plus(next_, period_ticks_); }

bool PeriodLoop::end_iteration() {
  if (kind_ == Kind::forever) return loop_.test(test());
  k_ = k_ + 1;
  return loop_.test(test());
}

occam::Priority priority_of(net::Priority p) { return p == net::Priority::high ? occam::Priority::high : occam::Priority::low; }

void describe_record(const program::ControllerShape& shape, std::size_t levels, program::ProgramRecord& record,
                     bool measured_as_reference) {
  record.resize_levels(levels);
  if (measured_as_reference) {
    for (std::size_t i = 0; i < levels && i < shape.reference_level_us.size(); ++i) record.levels[i].reference_us = shape.reference_level_us[i];
    record.reference_total_us = shape.reference_total_us;
  }
  record.outputs_name = shape.outputs_name;
  record.output_name = shape.output_name;
  record.output_unit = shape.output_unit;
  record.output_names.clear();
  for (std::size_t v : shape.outputs) record.output_names.push_back(shape.variables[v]);
}

namespace {

const std::string kSamplingInstant = "the next sampling instant";

// Waits until the emulated instant t (an environment process: it costs nothing).
occam::Process::BlockAwaiter wait_until(occam::Process& p, sim::Time t) {
  p.where().wake_at(t, p);
  return p.block_until(occam::WaitState::Kind::timer, kSamplingInstant, 0);
}

template <class F>
void to_message(const std::vector<double>& values, Values<F>& message) {
  for (std::size_t i = 0; i < values.size(); ++i) message[i] = static_cast<F>(values[i]);
}

template <class F>
void take_outputs(PlantSide<F>& side, const Values<F>& message, std::vector<double>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) outputs[i] = static_cast<double>(message[i]);
  side.plant->hold(outputs);
}

// The plant's metrics, and the environment's own: the sample-to-torque latency seen at the robot.
template <class F>
void finish(PlantSide<F>& side, program::ProgramRecord& record) {
  side.plant->observe(record);
  if (side.plant->ideal_timing()) return;
  const auto put = [&](const std::string& key, const std::string& label, double value, const std::string& unit, int decimals) {
    record.put_metric(key, label, value, unit, decimals);
  };
  const auto& d = side.sample_to_torque;
  put("robot_latency_p50_us", "at the robot: sampling instant to torque, p50", d.percentile(50).as_us(), "us", 3);
  put("robot_latency_p99_us", "at the robot: sampling instant to torque, p99", d.percentile(99).as_us(), "us", 3);
  put("robot_latency_max_us", "at the robot: sampling instant to torque, max", d.max().as_us(), "us", 3);
  put("samples_skipped", "samples replaced before the controller took them", static_cast<double>(side.skipped), "", 0);
}

// Ideal timing: sample k at plant time k T, its outputs held over the period.
template <class F>
sim::Task ideal_process(occam::Process& p, PlantSide<F>* side, program::ProgramRecord& record) {
  std::vector<double> sample(side->sample_values), outputs(side->output_values);
  Values<F> message{};
  for (std::uint64_t k = 0; k < side->periods; ++k) {
    side->plant->advance_to(sim::Time::at(side->period * static_cast<std::int64_t>(k)));
    side->plant->sample(sample);
    to_message(sample, message);
    co_await side->sensors.out(p, message);
    co_await side->actuators.in(p, message);
    take_outputs(*side, message, outputs);
  }
  side->plant->advance_to(sim::Time::at(side->period * static_cast<std::int64_t>(side->periods)));
  finish(*side, record);
}

// Emulated timing: the sensor register refreshed at every sampling instant k T.
template <class F>
sim::Task sampler_process(occam::Process& p, PlantSide<F>* side) {
  std::vector<double> sample(side->sample_values);
  for (std::uint64_t k = 0;; ++k) {
    const sim::Time at = sim::Time::at(side->period * static_cast<std::int64_t>(k));
    if (at > p.now()) co_await wait_until(p, at);
    if (side->delivered >= side->periods) co_return;  // the controller has taken its last sample
    side->plant->advance_to(at);
    side->plant->sample(sample);
    to_message(sample, side->reg.sample);
    side->reg.index = k;
    side->reg.at = at;
    side->reg.fresh = true;
    if (side->server_waiting) {
      side->server_waiting = false;
      co_await side->fresh_signal.out(p, 0);
    }
  }
}

// Emulated timing: the register to the controller, whenever it holds a sample not yet taken.
template <class F>
sim::Task sensor_process(occam::Process& p, PlantSide<F>* side) {
  std::int32_t signal = 0;
  for (std::uint64_t n = 0; n < side->periods; ++n) {
    if (!side->reg.fresh) {
      side->server_waiting = true;
      co_await side->fresh_signal.in(p, signal);
    }
    co_await side->sensors.out_from(p, side->reg.sample);  // the register as it is when read
    side->reg.fresh = false;
    if (n > 0) side->skipped += side->reg.index - side->last_index - 1;
    side->last_index = side->reg.index;
    side->in_flight.push_back(side->reg.at);
    ++side->delivered;
  }
}

// Emulated timing: each output message applied from the instant it arrives.
template <class F>
sim::Task actuator_process(occam::Process& p, PlantSide<F>* side, program::ProgramRecord& record) {
  std::vector<double> outputs(side->output_values);
  Values<F> message{};
  for (std::uint64_t n = 0; n < side->periods; ++n) {
    co_await side->actuators.in(p, message);
    side->plant->advance_to(p.now());
    take_outputs(*side, message, outputs);
    side->sample_to_torque.add(p.now() - side->in_flight.front());
    side->in_flight.pop_front();
  }
  finish(*side, record);
}

}  // namespace

template <class F>
PlantSide<F>::PlantSide(const session::ProgramContext& ctx, const program::ControllerShape& shape)
    : plant(ctx.plant_source != nullptr ? (*ctx.plant_source)(*ctx.controller, ctx.parameters, shape, ctx.period_s)
                                        : ctx.controller->plant(ctx.parameters, ctx.period_s)),
      sensors("sensors", message_bytes(shape.sample.size(), sizeof(F), ctx.topology.program_where)),
      actuators("actuators", message_bytes(shape.outputs.size(), sizeof(F), ctx.topology.program_where)) {}

template <class F>
void PlantSide<F>::start(const session::ProgramContext& ctx, const program::ControllerShape& shape, occam::Priority reader) {
  sample_values = shape.sample.size();
  output_values = shape.outputs.size();
  periods = ctx.periods;
  // The period the reading process keeps: whole ticks of the timer its priority reads.
  const std::int64_t tick_ns = reader == occam::Priority::high ? t800::facts::timer0_tick_ns : t800::facts::timer1_tick_ns;
  const std::int64_t ticks = std::max<long long>(1, std::llround(ctx.period_s / (1e-9 * static_cast<double>(tick_ns))));
  period = sim::Duration::ns(ticks * tick_ns);
  occam::Environment& env = ctx.network.environment();
  if (plant->ideal_timing()) {
    occam::Process& robot = env.create("robot", occam::Priority::high);
    env.start(robot, ideal_process<F>(robot, this, ctx.record));
    return;
  }
  occam::Process& sampler = env.create("sampler", occam::Priority::high);
  env.start(sampler, sampler_process<F>(sampler, this));
  occam::Process& server = env.create("sensors", occam::Priority::high);
  env.start(server, sensor_process<F>(server, this));
  occam::Process& receiver = env.create("actuators", occam::Priority::high);
  env.start(receiver, actuator_process<F>(receiver, this, ctx.record));
}

// With a link to the host's adapter (CONNECT p[link][n] TO HOST), the samples come in over the
// reading node's and the torques go out over the writing node's: costed link bytes, so the I/O
// shows in the latency. Without one, the zero-cost channels of the environment.
template <class F>
void PlantSide<F>::join_host(const session::ProgramContext& ctx, const std::string& reader_node, const std::string& writer_node) {
  const auto& t = ctx.topology;
  const bool any = std::any_of(t.connects.begin(), t.connects.end(), [](const net::ConnectSpec& c) { return c.to.node == net::kHostNode; });
  if (!any) return;
  const auto need = [&](const std::string& node, const char* what) {
    if (t.host_link(node) == nullptr) {
      throw net::TopologyError(t.find_node(node)->where, fmt::format("the {} travel over the host link, and node {} has none (CONNECT {}[link][n] TO HOST)", what, node, node));
    }
  };
  need(reader_node, "samples");
  need(writer_node, "torques");
  if (!ctx.network.join(sensors, std::string(net::kHostNode), reader_node)) {
    throw net::TopologyError(t.host_link(reader_node)->where, fmt::format("the samples cannot take the host link of {}: its direction to {} is in use", reader_node, reader_node));
  }
  if (!ctx.network.join(actuators, writer_node, std::string(net::kHostNode))) {
    throw net::TopologyError(t.host_link(writer_node)->where, fmt::format("the torques cannot take the host link of {}: its direction to the host is in use", writer_node));
  }
}

template struct PlantSide<float>;
template struct PlantSide<double>;

}  // namespace t800emu::kernels
