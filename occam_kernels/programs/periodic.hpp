#pragma once
// What every mapping of a controller shares: the message of values a channel carries, the
// period kept in ticks of the timer a priority reads, the levels found by the precedence graph,
// the environment process (the plant), and the topology's PLACE lines looked up by process.
#include <array>
#include <deque>
#include <memory>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "emulator/occam/channel.hpp"
#include "emulator/occam/probe.hpp"
#include "emulator/program/controller.hpp"
#include "emulator/program/program_record.hpp"
#include "emulator/session/program.hpp"
#include "emulator/sim/task.hpp"
#include "emulator/t800/kernel_sdk.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::kernels {

// A message of REALs; each channel is priced by the bytes its own messages have.
inline constexpr std::size_t kMaxMessageValues = 64;  // the PUMA 560 pipeline's widest hop is 52
template <class F>
using Values = std::array<F, kMaxMessageValues>;
template <class F>
using ValueChannel = occam::Channel<Values<F>>;
// Throws net::TopologyError at `where` if n values do not fit one message.
std::uint32_t message_bytes(std::size_t n, std::size_t value_bytes, const net::SourceLocation& where);

// The period in whole ticks of the timer the process's priority reads (timer 0, 1 us, at high;
// timer 1, 64 us, at low: t800-timing.md §5). A period that is not a whole number of ticks is
// rounded to the nearest, the record says so, and deadlines are judged against the kept one.
struct PeriodTimer {
  std::uint32_t ticks = 0;    // per period
  std::uint32_t tick_ns = 0;  // of the timer read
  static PeriodTimer for_process(const occam::Process& p, double period_s, program::ProgramRecord& record);
};

// What a mapping's processes share for the run: the controller, its parameter values, its shape
// and levels (owned by the program instance), the memory of the process's processor, and the
// periods.
struct MappingSetup {
  const program::Controller* controller;
  const program::ParameterValues* values;
  const program::ControllerShape* shape;
  const std::vector<std::vector<std::size_t>>* levels;
  t800::MemoryConfig memory;
  std::uint64_t periods;
  double period_s;
};

// The probe marks a mapping sets (occam::mark): "sample" when a period's sample is taken,
// "level N" when level N starts and "levels end" after the last; labels[0] is "sample",
// labels[n] "level n", labels[levels + 1] "levels end".
std::vector<std::string> mark_labels(std::size_t levels);

// The controller's operations by level (1-based levels, index 0 = level 1), in program order.
std::vector<std::vector<std::size_t>> operations_by_level(const program::ControllerShape& shape);

// The period loop as the occam program writes it, charged by the kernel SDK:
//   INT next, k, n:                     -- after the controller's variables
//   SEQ
//     tim ? next
//     k, n := 0, periods
//     WHILE k < n
//       SEQ
//         next := next PLUS period      -- charge_next(), before tim ? AFTER next
//         ... the period's work ...
//         k := k + 1                    -- end_iteration(): then the test and the jump back
// or, for a process that serves until the network stops (a pipeline stage), WHILE TRUE: only
// the jump back.
class PeriodLoop {
 public:
  enum class Kind { counted, forever };
  PeriodLoop(t800::Workspace& ws, std::uint64_t periods, std::uint32_t period_ticks, Kind kind = Kind::counted);
  void charge_next();
  // The end of one period's work: k := k + 1, the jump back and the test. False after the last.
  bool end_iteration();

 private:
  t800::Int next_, k_, n_;
  std::int32_t period_ticks_;
  Kind kind_;
  t800::While loop_;
  t800::Cond test();
};

occam::Priority priority_of(net::Priority p);

// The record's levels and outputs from the controller's shape, and its reference column if the
// run is set up as the reference was measured (ControllerShape::reference_level_us).
void describe_record(const program::ControllerShape& shape, std::size_t levels, program::ProgramRecord& record,
                     bool measured_as_reference);

// The sensors and actuators of a controller mapping and the plant behind them, in the
// environment (docs/plant.md, "Timing"). With emulated timing three processes share the plant:
//  - `sampler` integrates the robot to each sampling instant k T (T the period the reading
//    process keeps, from time 0) and stores the sample in the sensor register;
//  - `sensors` offers the register to the controller whenever it holds a sample the controller
//    has not taken; the controller gets the latest one at the instant it reads (a sample that
//    a newer one replaced before it was read is skipped and counted);
//  - `actuators` takes each output message when it arrives, integrates the robot to that
//    instant and holds the new torques from there.
// With ideal timing one process alternates: sample k at plant time k T, the outputs in, held
// over [k T, (k + 1) T] whatever the emulated time (the textbook simulation, and the lockstep
// environment this project had before).
template <class F>
struct PlantSide {
  std::unique_ptr<program::Plant> plant;
  ValueChannel<F> sensors, actuators;
  PlantSide(const session::ProgramContext& ctx, const program::ControllerShape& shape);
  // reader: the priority of the process that reads the sensors (its timer keeps the period).
  void start(const session::ProgramContext& ctx, const program::ControllerShape& shape, occam::Priority reader);
  // Before any process starts: with a link to the host's adapter (CONNECT p[link][n] TO HOST),
  // the sensors travel over reader_node's and the actuators over writer_node's, else they stay
  // the environment's zero-cost channels. Throws net::TopologyError if a node has none.
  void join_host(const session::ProgramContext& ctx, const std::string& reader_node, const std::string& writer_node);

  // The state the emulated-timing processes share.
  struct Register {
    Values<F> sample{};
    std::uint64_t index = 0;  // of the sampling instant
    sim::Time at;
    bool fresh = false;       // not taken yet
  } reg;
  occam::Channel<std::int32_t> fresh_signal{"sample ready"};
  bool server_waiting = false;
  std::uint64_t delivered = 0, skipped = 0, last_index = 0;
  std::deque<sim::Time> in_flight;  // sampling instants of the samples taken, in order
  program::LatencyDistribution sample_to_torque;
  std::size_t sample_values = 0, output_values = 0;
  std::uint64_t periods = 0;
  sim::Duration period;
};

}  // namespace t800emu::kernels
