// PROGRAM single: the whole controller in one process, "controller", as in §4.3: every period,
// input the sample, evaluate the levels in sequence reading the timer before and after each (as
// the paper's OCCAM program did with timer 0), output the torques.
#include <fmt/format.h>

#include "occam_kernels/programs/period_process.hpp"
#include "occam_kernels/programs/shipped.hpp"

namespace t800emu::kernels {

namespace {

using Setup = MappingSetup;

// One CPU: a level is its operations evaluated in place, in program order.
template <class F>
struct LocalLevels {
  static constexpr bool awaits = false;
  program::ControllerInstance<F>& c;
  const std::vector<std::vector<std::size_t>>& operations;
  void run(std::size_t level) {
    for (std::size_t op : operations[level]) c.evaluate(op);
  }
};

template <class F>
sim::Task controller_process(occam::Process& p, Setup s, ValueChannel<F>& sensors, ValueChannel<F>& actuators,
                             program::ProgramRecord& record) {
  auto c = s.controller->create<F>(p, s.memory, *s.values);
  const PeriodTimer timer = PeriodTimer::for_process(p, s.period_s, record);
  PeriodLoop loop(c->workspace(), s.periods, timer.ticks);
  LocalLevels<F> levels{*c, *s.levels};
  co_await period_process<F>(p, s, *c, loop, timer, levels, sensors, actuators, record);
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
    t800::Processor& cpu = *ctx.network.processor(place->node);
    describe_record(shape_, levels_.size(), ctx.record,
                    cpu.clock().half_multiple() == t800::Clock::mhz20().half_multiple() && cpu.memory().all_onchip());
    side_.join_host(ctx, place->node, place->node);
    occam::Process& controller = cpu.create("controller", priority_of(place->priority));
    const Setup s{ctx.controller, &ctx.parameters, &shape_, &levels_, cpu.memory(), ctx.periods, ctx.period_s};
    cpu.start(controller, controller_process<F>(controller, s, side_.sensors, side_.actuators, ctx.record));
    side_.start(ctx, shape_, priority_of(place->priority));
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
