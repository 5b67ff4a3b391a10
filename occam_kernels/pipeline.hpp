#pragma once
// The paper's first distribution (§4.4): one transputer per level, intermediate values
// forwarded over links. Each stage runs the same Controller2Dof code for its own level; the
// values a later level needs travel in one message per hop (sizes in docs/kernels.md).
#include <array>
#include <cstdint>
#include <deque>

#include "emulator/occam/channel.hpp"
#include "emulator/sim/task.hpp"
#include "occam_kernels/control_loop.hpp"

namespace t800emu::kernels {

// Values carried from stage k to stage k+1 (k = 1..3): 15, 11 and 6 REALs.
inline constexpr std::array<std::size_t, 3> kPipelineHopValues = {15, 11, 6};

template <class F>
using HopMessage = std::array<F, 15>;  // the largest; each hop's channel is priced by its own size

// Sample instants of the periods in flight, first stage to last: the latency's start.
struct PipelineClock {
  std::deque<sim::Time> sampled;
};

template <class F>
sim::Task pipeline_stage(occam::Process& p, ControlLoopConfig cfg, int level,
                         occam::Channel<Sample<F>>* sensors, occam::Channel<HopMessage<F>>* from_previous,
                         occam::Channel<HopMessage<F>>* to_next, occam::Channel<Torques<F>>* actuators,
                         ControlRecord& record, PipelineClock& clock);

}  // namespace t800emu::kernels
