#pragma once
// The single-transputer program of §4.3: every 1 ms, input the sample, evaluate the four levels
// in sequence reading timer 0 before and after each (as the paper's OCCAM program did), output
// the torques. And the environment's side: the robot plant and the trajectory.
#include <cstdint>

#include "emulator/occam/channel.hpp"
#include "emulator/sim/task.hpp"
#include "emulator/t800/memory.hpp"
#include "emulator/t800/workspace.hpp"
#include "occam_kernels/control_record.hpp"
#include "occam_kernels/controller_2dof.hpp"
#include "occam_kernels/robot_plant.hpp"

namespace t800emu::kernels {

struct ControlLoopConfig {
  RobotParameters robot;
  ControllerOptions options;
  Trajectory trajectory;
  std::uint64_t periods = 1000;
  t800::MemoryConfig memory;
};

// The end of the period loop as compiled (a WHILE): k := k + 1; k > n test; jump back.
void charge_loop_end(t800::Workspace& ws, std::uint16_t counter_slot, std::uint16_t limit_slot);

template <class F>
sim::Task control_loop(occam::Process& p, ControlLoopConfig cfg, occam::Channel<Sample<F>>& sensors,
                       occam::Channel<Torques<F>>& actuators, ControlRecord& record);

// The environment: samples the plant and the trajectory, takes the torques, integrates.
template <class F>
sim::Task robot_environment(occam::Process& p, ControlLoopConfig cfg, occam::Channel<Sample<F>>& sensors,
                            occam::Channel<Torques<F>>& actuators, ControlRecord& record);

}  // namespace t800emu::kernels
