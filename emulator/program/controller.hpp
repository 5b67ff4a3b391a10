#pragma once
// The controller concept: what a control kernel declares, in one place, so that every mapping
// (one CPU, a pipeline per level, a farm), the precedence graph and the reports work for any
// controller without knowing which one it is.
//
// A controller declares, for its parameter values:
//  - its per-period variables (names), and which of them form the sample message that arrives
//    each period and the output message (torques) that leaves;
//  - its operations in the order the one-CPU program writes them, each with the variables it
//    reads and writes: expressions, and library calls whose result several expressions share;
//  - its history (variables copied at the end of a period for the next: q(k-1) := q(k));
//  - its parameters (parameter.hpp), precision and a plant for the environment side.
// The levels are not declared: they are found from the reads and writes (precedence_graph.hpp).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/program/parameter.hpp"
#include "emulator/program/program_record.hpp"
#include "emulator/t800/memory.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::program {

struct Operation {
  enum class Kind {
    expression,  // one of the controller's equations: a node of the paper's precedence graph
    call,        // a library call computed once and shared: part of the level of its operands
  };
  std::string name;
  Kind kind = Kind::expression;
  std::vector<std::size_t> reads, writes;  // per-period variables, by index
};

struct ControllerShape {
  std::string controller;
  std::size_t joints = 0;
  std::vector<std::string> variables;
  std::vector<Operation> operations;
  std::vector<std::size_t> sample;   // the sample message, in order
  std::vector<std::size_t> outputs;  // the output message, in order
  std::vector<std::pair<std::size_t, std::size_t>> history;  // (this period's, next period's copy)
  std::string outputs_name = "torques";
  std::string output_name = "torque";  // one of them
  std::string output_unit = "N m";
  // A published measurement per level and in all, for the report's comparison column. It was
  // taken on one T800 at 20 MHz in on-chip memory (the paper's §4.3), so the mappings show it only
  // for a run set up the same way (program single on such a processor), never for a farm's or a
  // pipeline's level times, which it does not measure.
  std::vector<double> reference_level_us;
  std::optional<double> reference_total_us;

  // The index of a variable; throws std::out_of_range for an undeclared name.
  std::size_t variable(std::string_view name) const;
  bool is_input(std::size_t v) const;  // in the sample message or a history copy
};

enum class Precision { real32, real64 };

// One process's copy of the controller: its workspace and its variables.
template <class F>
class ControllerInstance {
 public:
  virtual ~ControllerInstance() = default;
  virtual t800::Workspace& workspace() = 0;
  // The operation's code, charged as compiled.
  virtual void evaluate(std::size_t operation) = 0;
  virtual F value(std::size_t variable) const = 0;
  // A value that arrives by channel input straight into the variable (the input's cost is the
  // channel's).
  virtual void preset(std::size_t variable, F value) = 0;
  // The history assignments at the end of a period, charged as compiled.
  virtual void shift_history() = 0;
};

// The environment side: the robot and its trajectory. Plain C++, no emulated cost. The
// environment (kernels/programs/periodic.hpp) integrates it to each sampling instant and to each
// instant an output message arrives, so the network's latency acts on the robot; with
// ideal_timing() it instead applies each period's outputs at its sample's instant, over the
// period (the textbook simulation), whatever the latency.
class Plant {
 public:
  virtual ~Plant() = default;
  virtual bool ideal_timing() const { return false; }
  // Integrates up to t (from the run's start), the outputs held.
  virtual void advance_to(sim::Time t) = 0;
  // The sample message's values at the plant's present time (shape().sample order).
  virtual void sample(std::span<double> values) = 0;
  // Outputs (shape().outputs order) applied from the plant's present time until the next.
  virtual void hold(std::span<const double> outputs) = 0;
  // Metrics into the record (tracking error, ...), called when the run's outputs are all in.
  virtual void observe(ProgramRecord&) const {}
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual std::string doc() const = 0;
  virtual std::vector<ParameterSpec> parameters() const = 0;
  // Checks across parameters (one parameter's range is in its spec); throws net::TopologyError.
  virtual void check(const ParameterValues&, const net::Topology&) const {}
  virtual ControllerShape shape(const ParameterValues&) const = 0;
  virtual Precision precision(const ParameterValues&) const = 0;
  // The reading in words for the report's first line ("REAL32, trig once, parameters as VAL"),
  // and as key/value pairs for its JSON form.
  virtual std::string description(const ParameterValues&) const = 0;
  virtual std::vector<std::pair<std::string, std::string>> settings(const ParameterValues&) const = 0;
  virtual std::unique_ptr<ControllerInstance<float>> create_real32(occam::Process&, t800::MemoryConfig,
                                                                   const ParameterValues&) const = 0;
  virtual std::unique_ptr<ControllerInstance<double>> create_real64(occam::Process&, t800::MemoryConfig,
                                                                    const ParameterValues&) const = 0;
  virtual std::unique_ptr<Plant> plant(const ParameterValues&, double period_s) const = 0;

  template <class F>
  std::unique_ptr<ControllerInstance<F>> create(occam::Process& p, t800::MemoryConfig m, const ParameterValues& v) const {
    if constexpr (sizeof(F) == 4) return create_real32(p, m, v);
    else return create_real64(p, m, v);
  }
};

}  // namespace t800emu::program
