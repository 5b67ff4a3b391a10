#include "occam_kernels/control_loop.hpp"

#include <cmath>

#include "emulator/occam/timer.hpp"

namespace t800emu::kernels {

using occam::Timer;
using t800::Instr;

template <class F>
sim::Task control_loop(occam::Process& p, ControlLoopConfig cfg, occam::Channel<Sample<F>>& sensors,
                       occam::Channel<Torques<F>>& actuators, ControlRecord& record) {
  Controller2Dof<F> c(p, cfg.memory, cfg.robot, cfg.options);
  t800::Workspace& ws = c.workspace();
  // The period in ticks of the clock this priority reads (timer 0 at high, timer 1 at low).
  const double tick_s = 1e-9 * static_cast<double>(p.priority() == occam::Priority::high ? t800::facts::timer0_tick_ns : t800::facts::timer1_tick_ns);
  const auto period_ticks = static_cast<std::uint32_t>(std::llround(cfg.options.period_s / tick_s));
  record.timer_tick_ns = static_cast<std::uint32_t>(std::llround(tick_s * 1e9));
  std::uint32_t next = 0;
  co_await Timer::read(p, next);  // tim ? next
  Sample<F> sample{};
  for (std::uint64_t k = 0; k < cfg.periods; ++k) {
    // next := next PLUS period; tim ? AFTER next
    ws.op(Instr::ldl, 20);
    ws.op(Instr::ldc, period_ticks);
    ws.op(Instr::sum);
    ws.op(Instr::stl, 20);
    next += period_ticks;
    co_await Timer::wait_after(p, next);
    const sim::Time sampled = p.now();
    co_await sensors.in(p, sample);  // sensors ? q1; q2; ...
    c.take_sample(sample);
    if (k == 0) {  // q(k-1) for the first period: the robot at rest where it starts
      c.q1_old.preset(sample.q1);
      c.q2_old.preset(sample.q2);
    }

    std::uint32_t t[5];
    sim::Time at[5];
    co_await Timer::read(p, t[0]);
    at[0] = p.now();
    for (int level = 1; level <= 4; ++level) {
      c.level(level);
      co_await Timer::read(p, t[level]);
      at[level] = p.now();
    }
    const Torques<F> tau = c.torques();
    co_await actuators.out(p, tau);  // actuators ! tau1; tau2
    c.shift_history();
    charge_loop_end(ws, 21, 22);

    const sim::Duration latency = p.now() - sampled;
    // The loop's own instructions end this period's work (tin spends them anyway, at once).
    co_await p.spend();
    const sim::Duration cycle = p.now() - sampled;
    record.add_period(t, at, latency, cycle, cfg.options.period_s, tau);
  }
}

void charge_loop_end(t800::Workspace& ws, std::uint16_t counter_slot, std::uint16_t limit_slot) {
  ws.op(Instr::ldl, counter_slot);
  ws.op(Instr::adc, 1);
  ws.op(Instr::stl, counter_slot);
  ws.op(Instr::ldl, counter_slot);
  ws.op(Instr::ldl, limit_slot);
  ws.op(Instr::gt);
  ws.op(Instr::cj_not_taken);
  ws.op(Instr::j);
}

template <class F>
sim::Task robot_environment(occam::Process& p, ControlLoopConfig cfg, occam::Channel<Sample<F>>& sensors,
                            occam::Channel<Torques<F>>& actuators, ControlRecord& record) {
  const double dt = cfg.options.period_s;
  const auto start = cfg.trajectory.at(0);
  RobotPlant plant(cfg.robot, start.q);
  for (std::uint64_t k = 0; k < cfg.periods; ++k) {
    const auto want = cfg.trajectory.at(static_cast<double>(k) * dt);
    const auto q = plant.q();
    for (int j = 0; j < 2; ++j) {
      record.worst_tracking_error = std::max(record.worst_tracking_error, std::abs(q[j] - want.q[j]));
    }
    co_await sensors.out(p, Sample<F>{static_cast<F>(q[0]), static_cast<F>(q[1]),
                                      static_cast<F>(want.q[0]), static_cast<F>(want.q[1]),
                                      static_cast<F>(want.qd[0]), static_cast<F>(want.qd[1]),
                                      static_cast<F>(want.qdd[0]), static_cast<F>(want.qdd[1])});
    Torques<F> tau{};
    co_await actuators.in(p, tau);
    plant.step({static_cast<double>(tau.tau1), static_cast<double>(tau.tau2)}, dt);
  }
}

template sim::Task control_loop<float>(occam::Process&, ControlLoopConfig, occam::Channel<Sample<float>>&,
                                       occam::Channel<Torques<float>>&, ControlRecord&);
template sim::Task control_loop<double>(occam::Process&, ControlLoopConfig, occam::Channel<Sample<double>>&,
                                        occam::Channel<Torques<double>>&, ControlRecord&);
template sim::Task robot_environment<float>(occam::Process&, ControlLoopConfig, occam::Channel<Sample<float>>&,
                                            occam::Channel<Torques<float>>&, ControlRecord&);
template sim::Task robot_environment<double>(occam::Process&, ControlLoopConfig, occam::Channel<Sample<double>>&,
                                             occam::Channel<Torques<double>>&, ControlRecord&);

}  // namespace t800emu::kernels
