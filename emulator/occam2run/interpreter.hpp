#pragma once
// Runs a checked occam 2 program on an emulated T800 (docs/occam.md, "Running"). Each occam
// process is an emulated process (occam layer), and each construct charges, as it runs, the
// instruction sequence the INMOS compiler emits for it, through the same kernel SDK that the
// C++ kernels charge through (docs/cost-model.md, "occam 2 programs"): so the same occam costs
// the same, written either way.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/layout.hpp"
#include "emulator/occam2run/runtime.hpp"
#include "emulator/t800/processor.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::occam2run {

// A run-time error of the program (occam's HALT mode: the processor stops), at a statement:
// "FILE:LINE:COL: run-time error: WHAT".
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

// The CPU time of the occam processes that start at one place of the source: the entry PROC,
// a PAR branch (all the replicas of a replicated one, every time the PAR runs), a placed
// component. A PAR's first branch runs on its parent's emulated process (occam::Par), so the
// time is kept per branch, not per emulated process.
struct ProcessTime {
  std::string name;        // "PROC sink" for a branch that calls a PROC, else "PAR branch in PROC p"
  occam2::Position at;     // where the processes start
  std::uint64_t instances = 0;  // processes started there
  std::uint64_t cycles = 0;     // the cycles they were charged (their code, not the PAR's endp)
};

// Where each live emulated process is (its innermost PROC call), for deadlock reports, and
// which ProcessTime its cycles go to now.
struct Whereabouts {
  std::string proc;     // the PROC it runs
  occam2::Position at;  // the statement it runs, or waits at
  std::uint32_t statements = 0;  // statements that may wait, since its last return to the kernel
  ProcessTime* account = nullptr;
  std::uint64_t mark = 0;  // the process's charged cycles when they last went to `account`
};

// What the interpreter keeps about its processes while the program runs.
struct ProcessRecords {
  std::unordered_map<const occam::Process*, Whereabouts> live;
  std::map<std::tuple<int, int, int>, ProcessTime> times;  // by position in the source

  // The account of the processes starting at `at`, named by `name()` when it is new.
  template <class Name>
  ProcessTime& account(occam2::Position at, Name name) {
    ProcessTime& t = times[{at.file, at.line, at.column}];
    if (t.name.empty()) t = {name(), at, 0, 0};
    return t;
  }
  // The cycles a process has been charged so far, spent or not.
  static std::uint64_t charged(const occam::Process& p) { return p.busy_cycles + p.pending(); }
};

// Told the exact emulated instant of every timer read (`tim ? t`) and its statement: what a
// test compares level times with, finer than the timer's ticks.
using TimerObserver = std::function<void(occam2::Position, sim::Time)>;

// A configuration that cannot be placed: the component it concerns, and why.
class PlacementError : public std::runtime_error {
 public:
  PlacementError(std::size_t component, const std::string& what) : std::runtime_error(what), component_(component) {}
  std::size_t component() const { return component_; }

 private:
  std::size_t component_;
};

struct EntryChannels {
  ByteChannel* keyboard;
  ByteChannel* screen;
  ByteChannel* error;
};

class Interpreter {
 public:
  // Lays the program out and finds its entry, the last top-level PROC, whose parameters must be
  // (CHAN OF BYTE keyboard, screen, error). Throws occam2::CompileError.
  explicit Interpreter(occam2::Compilation& compilation);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  const occam2::Spec& entry() const { return *entry_; }
  const occam2::FileSet& files() const { return compilation_.files; }

  void observe_timer_reads(TimerObserver f) { timer_observer_ = std::move(f); }

  // A configuration (docs/topology-format.md, "occam programs"): the entry PROC's body (after
  // its declarations) is a PAR of PROC calls, each a component a topology PLACEs on a node.
  // Components are named by their PROC, "worker[3]" in a replicated PAR. Throws CompileError
  // at the PAR (or the entry) if the body is not so.
  struct Component {
    std::string name;
    occam2::Position pos;
  };
  std::vector<Component> components() const;

  // Starts each component on its processor. `join(c, writer, reader)` puts channel c between
  // the components of those indices (a soft channel on one processor, else a link) and returns
  // false if it cannot. Throws PlacementError.
  struct Placement {
    t800::Processor* cpu;
    occam::Priority priority;
  };
  using Join = std::function<bool(occam::ChannelBase& c, std::size_t writer, std::size_t reader)>;
  void start_placed(const std::vector<Placement>& placements, occam::Scheduler& configuration, t800::CompileOptions options,
                    EntryChannels channels, const Join& join);

  // Starts the entry PROC as a process on `cpu`; its code is compiled with `options`.
  void start(t800::Processor& cpu, occam::Priority priority, t800::CompileOptions options, EntryChannels channels);

  struct Context;  // one running occam process: its emulated process and workspace meter

  // For deadlock reports: the PROC and statement of every live process of the program.
  std::string whereabouts(const occam::Process& p) const;

  // The CPU time of the program's processes so far, by where they start in the source (in
  // source order): the summary's per-process time.
  std::vector<ProcessTime> process_times() const;

 private:
  occam2::Compilation& compilation_;
  Layout layout_;
  const occam2::Spec* entry_ = nullptr;
  ProcessRecords records_;  // before the contexts, which leave it as they go
  TimerObserver timer_observer_;
  std::unique_ptr<Activation> top_;
  std::unique_ptr<Activation> entry_activation_;
  std::unique_ptr<Context> entry_context_;  // a configuration's, on the environment (no memory map)
  std::vector<std::unique_ptr<Activation>> component_activations_;  // a configuration's components

  // The entry's PAR and the specifications before it (a configuration).
  struct Configuration {
    std::vector<const std::vector<occam2::SpecPtr>*> specs;
    const occam2::Process* par = nullptr;
  };
  Configuration configuration() const;
  void prepare(Context& cx, EntryChannels channels);  // the top level's VALs and the entry's parameters
};

}  // namespace t800emu::occam2run
