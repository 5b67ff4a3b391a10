#pragma once
// Runs a checked occam 2 program on an emulated T800 (docs/occam.md, "Running"). Each occam
// process is an emulated process (occam layer), and each construct charges, as it runs, the
// instruction sequence the INMOS compiler emits for it, through the same kernel SDK that the
// C++ kernels charge through (docs/cost-model.md, "occam 2 programs"): so the same occam costs
// the same, written either way.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>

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

// Where each live emulated process is (its innermost PROC call), for deadlock reports.
struct Whereabouts {
  std::string proc;     // the PROC it runs
  occam2::Position at;  // the statement it runs, or waits at
};
using WhereaboutsTable = std::unordered_map<const occam::Process*, Whereabouts>;

// Told the exact emulated instant of every timer read (`tim ? t`) and its statement: what a
// test compares level times with, finer than the timer's ticks.
using TimerObserver = std::function<void(occam2::Position, sim::Time)>;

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

  // Starts the entry PROC as a process on `cpu`; its code is compiled with `options`.
  void start(t800::Processor& cpu, occam::Priority priority, t800::CompileOptions options, EntryChannels channels);

  struct Context;  // one running occam process: its emulated process and workspace meter

  // For deadlock reports: the PROC and statement of every live process of the program.
  std::string whereabouts(const occam::Process& p) const;

 private:
  occam2::Compilation& compilation_;
  Layout layout_;
  const occam2::Spec* entry_ = nullptr;
  WhereaboutsTable where_;  // before the contexts, which leave it as they go
  TimerObserver timer_observer_;
  std::unique_ptr<Activation> top_;
  std::unique_ptr<Activation> entry_activation_;
  std::unique_ptr<Context> entry_context_;
};

}  // namespace t800emu::occam2run
