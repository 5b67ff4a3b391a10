#include "occam_kernels/programs/periodic.hpp"

#include <cmath>

#include <fmt/format.h>

#include "emulator/program/precedence_graph.hpp"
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

template <class F>
sim::Task plant_process(occam::Process& p, std::unique_ptr<program::Plant>* plant, std::size_t sample_values,
                        std::size_t output_values, std::uint64_t periods, double period_s, ValueChannel<F>& sensors,
                        ValueChannel<F>& actuators, program::ProgramRecord& record) {
  std::vector<double> sample(sample_values), outputs(output_values);
  Values<F> message{};
  for (std::uint64_t k = 0; k < periods; ++k) {
    (*plant)->sample(k, static_cast<double>(k) * period_s, sample);
    for (std::size_t i = 0; i < sample_values; ++i) message[i] = static_cast<F>(sample[i]);
    co_await sensors.out(p, message);
    co_await actuators.in(p, message);
    for (std::size_t i = 0; i < output_values; ++i) outputs[i] = static_cast<double>(message[i]);
    (*plant)->apply(outputs, period_s);
    (*plant)->observe(record);
  }
}

template <class F>
PlantSide<F>::PlantSide(const session::ProgramContext& ctx, const program::ControllerShape& shape)
    : plant(ctx.controller->plant(ctx.parameters, ctx.period_s)),
      sensors("sensors", message_bytes(shape.sample.size(), sizeof(F), ctx.topology.program_where)),
      actuators("actuators", message_bytes(shape.outputs.size(), sizeof(F), ctx.topology.program_where)) {}

template <class F>
void PlantSide<F>::start(const session::ProgramContext& ctx, const program::ControllerShape& shape) {
  occam::Process& robot = ctx.network.environment().create("robot", occam::Priority::high);
  ctx.network.environment().start(robot, plant_process<F>(robot, &plant, shape.sample.size(), shape.outputs.size(), ctx.periods,
                                                          ctx.period_s, sensors, actuators, ctx.record));
}

template struct PlantSide<float>;
template struct PlantSide<double>;

}  // namespace t800emu::kernels
