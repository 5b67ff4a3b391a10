// PROGRAM single: the whole controller in one process, "controller", as in §4.3: every period,
// input the sample, evaluate the levels in sequence reading the timer before and after each (as
// the paper's OCCAM program did with timer 0), output the torques.
#include <fmt/format.h>

#include "emulator/occam/timer.hpp"
#include "occam_kernels/programs/periodic.hpp"
#include "occam_kernels/programs/shipped.hpp"

namespace t800emu::kernels {

namespace {

using Setup = MappingSetup;

template <class F>
sim::Task controller_process(occam::Process& p, Setup s, ValueChannel<F>& sensors, ValueChannel<F>& actuators,
                             program::ProgramRecord& record) {
  auto c = s.controller->create<F>(p, s.memory, *s.values);
  const PeriodTimer timer = PeriodTimer::for_process(p, s.period_s, record);
  PeriodLoop loop(c->workspace(), s.periods, timer.ticks);
  const auto& shape = *s.shape;
  const std::size_t levels = s.levels->size();
  std::vector<std::uint32_t> t(levels + 1);
  std::vector<sim::Time> at(levels + 1);
  const std::vector<std::string> marks = mark_labels(levels);
  std::uint32_t next = 0;
  co_await occam::Timer::read(p, next);  // tim ? next
  Values<F> sample{}, out{};
  for (std::uint64_t k = 0; k < s.periods; ++k) {
    loop.charge_next();  // next := next PLUS period; tim ? AFTER next
    next += timer.ticks;
    co_await occam::Timer::wait_after(p, next);
    const sim::Time sampled = p.now();
    occam::mark(p, marks[0]);
    co_await sensors.in(p, sample);  // sensors ? q1; q2; ...
    for (std::size_t i = 0; i < shape.sample.size(); ++i) c->preset(shape.sample[i], sample[i]);
    if (k == 0) {  // q(k-1) for the first period: the robot at rest where it starts
      for (const auto& [from, to] : shape.history) c->preset(to, c->value(from));
    }
    co_await occam::Timer::read(p, t[0]);
    at[0] = p.now();
    occam::mark(p, marks[1]);
    for (std::size_t level = 0; level < levels; ++level) {
      for (std::size_t op : (*s.levels)[level]) c->evaluate(op);
      co_await occam::Timer::read(p, t[level + 1]);
      at[level + 1] = p.now();
      occam::mark(p, marks[level + 2]);
    }
    for (std::size_t i = 0; i < shape.outputs.size(); ++i) out[i] = c->value(shape.outputs[i]);
    co_await actuators.out(p, out);  // actuators ! tau1; tau2
    c->shift_history();
    const bool more = loop.end_iteration();
    const sim::Duration latency = p.now() - sampled;
    // The loop's own instructions end this period's work (tin spends them anyway, at once).
    co_await p.spend();
    record.add_levels(t, at, timer.tick_ns);
    // The throughput is bound by the periods that another follows (the last one's loop exit
    // starts nothing), unless there is only one.
    record.add_latency(latency, more || s.periods == 1 ? p.now() - sampled : sim::Duration{});
    record.add_outputs<F>(std::span<const F>(out.data(), shape.outputs.size()));
  }
}

template <class F>
class SingleProgram final : public session::ProgramInstance {
 public:
  explicit SingleProgram(const session::ProgramContext& ctx)
      : shape_(ctx.controller->shape(ctx.parameters)), levels_(operations_by_level(shape_)), side_(ctx, shape_) {
    const net::PlaceSpec* place = nullptr;
    for (const auto& p : ctx.topology.places) {
      if (p.process != "controller") {
        throw net::TopologyError(p.where, fmt::format("program single has no process '{}' (it has: controller)", p.process));
      }
      place = &p;
    }
    if (place == nullptr) throw net::TopologyError(ctx.topology.program_where, "program single needs: PLACE controller ON <node>");
    describe_record(shape_, levels_.size(), ctx.record);
    t800::Processor& cpu = *ctx.network.processor(place->node);
    occam::Process& controller = cpu.create("controller", priority_of(place->priority));
    const Setup s{ctx.controller, &ctx.parameters, &shape_, &levels_, cpu.memory(), ctx.periods, ctx.period_s};
    cpu.start(controller, controller_process<F>(controller, s, side_.sensors, side_.actuators, ctx.record));
    side_.start(ctx, shape_);
  }

 private:
  program::ControllerShape shape_;
  std::vector<std::vector<std::size_t>> levels_;
  PlantSide<F> side_;
};

}  // namespace

std::unique_ptr<session::ProgramInstance> build_single(const session::ProgramContext& ctx) {
  if (ctx.controller->precision(ctx.parameters) == program::Precision::real64) return std::make_unique<SingleProgram<double>>(ctx);
  return std::make_unique<SingleProgram<float>>(ctx);
}

}  // namespace t800emu::kernels
