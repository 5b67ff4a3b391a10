#pragma once
// The period loop of a mapping whose one process holds the whole controller's state (single's
// controller, the farm's master), as the occam program writes it:
//
//   tim ? next
//   WHILE k < n                                -- PeriodLoop
//     next := next PLUS period; tim ? AFTER next
//     sensors ? sample                         -- and, the first period, q.old := q
//     tim ? t0; level 1; tim ? t1; ...; level L; tim ? tL
//     actuators ! outputs
//     q.old := q; k := k + 1
//
// What differs between mappings is how a level runs: `levels.run(p, level)` is awaited when
// Levels::awaits (the farm sends its operations to workers), called otherwise (one CPU evaluates
// them in place, with no coroutine frame per level).
#include <span>
#include <string>
#include <vector>

#include "emulator/occam/timer.hpp"
#include "occam_kernels/programs/periodic.hpp"

namespace t800emu::kernels {

template <class F, class Levels>
sim::Task period_process(occam::Process& p, MappingSetup s, program::ControllerInstance<F>& c, PeriodLoop& loop,
                         PeriodTimer timer, Levels& levels, ValueChannel<F>& sensors, ValueChannel<F>& actuators,
                         program::ProgramRecord& record) {
  const auto& shape = *s.shape;
  const std::size_t count = s.levels->size();
  std::vector<std::uint32_t> t(count + 1);
  std::vector<sim::Time> at(count + 1);
  const std::vector<std::string> marks = mark_labels(count);
  std::uint32_t next = 0;
  co_await occam::Timer::read(p, next);  // tim ? next
  Values<F> sample{}, out{};
  for (std::uint64_t k = 0; k < s.periods; ++k) {
    const t800::CodeOnce body(c.workspace(), "period loop");  // the memory map counts one period's code
    loop.charge_next();  // next := next PLUS period; tim ? AFTER next
    next += timer.ticks;
    co_await occam::Timer::wait_after(p, next);
    const sim::Time sampled = p.now();
    occam::mark(p, marks[0]);
    co_await sensors.in(p, sample);  // sensors ? q1; q2; ...
    for (std::size_t i = 0; i < shape.sample.size(); ++i) c.preset(shape.sample[i], sample[i]);
    if (k == 0) {  // q(k-1) for the first period: the robot at rest where it starts
      for (const auto& [from, to] : shape.history) c.preset(to, c.value(from));
    }
    co_await occam::Timer::read(p, t[0]);
    at[0] = p.now();
    occam::mark(p, marks[1]);
    for (std::size_t level = 0; level < count; ++level) {
      if constexpr (Levels::awaits) co_await levels.run(p, level);
      else levels.run(level);
      co_await occam::Timer::read(p, t[level + 1]);
      at[level + 1] = p.now();
      occam::mark(p, marks[level + 2]);
    }
    for (std::size_t i = 0; i < shape.outputs.size(); ++i) out[i] = c.value(shape.outputs[i]);
    co_await actuators.out(p, out);  // actuators ! tau1; tau2
    c.shift_history();
    const bool more = loop.end_iteration();
    const sim::Duration latency = p.now() - sampled;
    // The loop's own instructions end this period's work (tin spends them anyway, at once).
    co_await p.spend();
    record.add_levels(t, at, timer.tick_ns);
    // The throughput is bound by the periods that another follows (the last one's loop exit
    // starts nothing), unless there is only one.
    record.end_period<F>(sampled, latency, more || s.periods == 1 ? p.now() - sampled : sim::Duration{},
                         std::span<const F>(out.data(), shape.outputs.size()));
  }
}

}  // namespace t800emu::kernels
