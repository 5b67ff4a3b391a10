#include "occam_kernels/pipeline.hpp"

#include <cmath>

#include "emulator/occam/timer.hpp"

namespace t800emu::kernels {

namespace {

template <class F>
void pack(const Controller2Dof<F>& c, int level, HopMessage<F>& m) {
  m = {};
  switch (level) {
    case 1:
      m = {c.q1.value(), c.q2.value(), c.q1d.value(), c.q2d.value(), c.dq1d.value(), c.dq2d.value(),
           c.ddq1d.value(), c.ddq2d.value(), c.dq1.value(), c.dq2.value(), c.h11.value(), c.h12.value(),
           c.g2.value(), c.c1.value(), c.s2.value()};
      break;
    case 2:
      m = {c.dq1.value(), c.dq2.value(), c.h11.value(), c.h12.value(), c.a1.value(), c.a2.value(),
           c.c11.value(), c.c12v.value(), c.c21.value(), c.g1.value(), c.g2.value()};
      break;
    case 3:
      m = {c.A1.value(), c.A2.value(), c.B1.value(), c.B2.value(), c.g1.value(), c.g2.value()};
      break;
    default: break;
  }
}

// The input lands in the receiving stage's variables (the in instruction copies into them).
template <class F>
void unpack(Controller2Dof<F>& c, int from_level, const HopMessage<F>& m) {
  switch (from_level) {
    case 1:
      c.take_sample({m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7]});
      c.dq1.preset(m[8]); c.dq2.preset(m[9]); c.h11.preset(m[10]); c.h12.preset(m[11]);
      c.h21.preset(m[11]); c.g2.preset(m[12]); c.c1.preset(m[13]); c.s2.preset(m[14]);
      break;
    case 2:
      c.dq1.preset(m[0]); c.dq2.preset(m[1]); c.h11.preset(m[2]); c.h12.preset(m[3]); c.h21.preset(m[3]);
      c.a1.preset(m[4]); c.a2.preset(m[5]); c.c11.preset(m[6]); c.c12v.preset(m[7]); c.c21.preset(m[8]);
      c.g1.preset(m[9]); c.g2.preset(m[10]);
      break;
    case 3:
      c.A1.preset(m[0]); c.A2.preset(m[1]); c.B1.preset(m[2]); c.B2.preset(m[3]);
      c.g1.preset(m[4]); c.g2.preset(m[5]);
      break;
    default: break;
  }
}

}  // namespace

template <class F>
sim::Task pipeline_stage(occam::Process& p, ControlLoopConfig cfg, int level,
                         occam::Channel<Sample<F>>* sensors, occam::Channel<HopMessage<F>>* from_previous,
                         occam::Channel<HopMessage<F>>* to_next, occam::Channel<Torques<F>>* actuators,
                         ControlRecord& record, PipelineClock& clock) {
  Controller2Dof<F> c(p, cfg.memory, cfg.robot, cfg.options);
  // The period in ticks of the clock this priority reads (timer 0 at high, timer 1 at low).
  const double tick_s = 1e-9 * static_cast<double>(p.priority() == occam::Priority::high ? t800::facts::timer0_tick_ns : t800::facts::timer1_tick_ns);
  const auto period_ticks = static_cast<std::uint32_t>(std::llround(cfg.options.period_s / tick_s));
  if (level == 1) record.timer_tick_ns = static_cast<std::uint32_t>(std::llround(tick_s * 1e9));
  std::uint32_t next = 0;
  if (level == 1) co_await occam::Timer::read(p, next);
  Sample<F> sample{};
  HopMessage<F> message{};
  auto& stats = record.levels[static_cast<std::size_t>(level - 1)];
  for (std::uint64_t k = 0; k < cfg.periods; ++k) {
    sim::Time started;
    if (level == 1) {
      next += period_ticks;
      c.workspace().op(t800::Instr::ldl, 20);
      c.workspace().op(t800::Instr::ldc, period_ticks);
      c.workspace().op(t800::Instr::sum);
      c.workspace().op(t800::Instr::stl, 20);
      co_await occam::Timer::wait_after(p, next);
      clock.sampled.push_back(p.now());
      started = p.now();
      co_await sensors->in(p, sample);
      c.take_sample(sample);
      if (k == 0) {
        c.q1_old.preset(sample.q1);
        c.q2_old.preset(sample.q2);
      }
    } else {
      co_await from_previous->in(p, message);
      started = p.now();
      unpack(c, level - 1, message);
    }
    std::uint32_t t0 = 0, t1 = 0;
    co_await occam::Timer::read(p, t0);
    const sim::Time at0 = p.now();
    c.level(level);
    co_await occam::Timer::read(p, t1);
    stats.add(t1 - t0, p.now() - at0);
    if (level < 4) {
      pack(c, level, message);
      co_await to_next->out(p, message);
      if (level == 1) c.shift_history();
    } else {
      const Torques<F> tau = c.torques();
      co_await actuators->out(p, tau);
      const sim::Duration latency = p.now() - clock.sampled.front();
      clock.sampled.pop_front();
      ++record.periods;
      record.latency_sum += latency;
      if (latency > record.latency_worst) record.latency_worst = latency;
      if (latency.as_s() > cfg.options.period_s) ++record.deadline_misses;
      record.add_torques(&tau, sizeof tau);
      record.last_torques = {static_cast<double>(tau.tau1), static_cast<double>(tau.tau2)};
    }
    c.workspace().op(t800::Instr::j);
    // This stage's share of a period: from its input to its output done (the next period's
    // input cannot be taken sooner).
    if (p.now() - started > record.cycle_worst) record.cycle_worst = p.now() - started;
  }
}

#define T800EMU_STAGE(F)                                                                                      \
  template sim::Task pipeline_stage<F>(occam::Process&, ControlLoopConfig, int, occam::Channel<Sample<F>>*,  \
                                       occam::Channel<HopMessage<F>>*, occam::Channel<HopMessage<F>>*,       \
                                       occam::Channel<Torques<F>>*, ControlRecord&, PipelineClock&);
T800EMU_STAGE(float)
T800EMU_STAGE(double)
#undef T800EMU_STAGE

}  // namespace t800emu::kernels
