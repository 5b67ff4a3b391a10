#pragma once
// One occam program on one T800 with its console (docs/occam.md, "Running"): what
// `t800emu run FILE.occ` does, and what tests run programs with.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/occam2run/interpreter.hpp"
#include "emulator/sim/time.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/memory.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::occam2run {

struct ConsoleSettings {
  occam::Priority priority = occam::Priority::low;
  t800::Clock clock = t800::Clock::mhz20();
  t800::MemoryConfig memory = t800::MemoryConfig::onchip();
  t800::CompileOptions compile{};
  std::optional<double> max_time_s;  // emulated seconds
  std::string keyboard;              // the bytes the keyboard gives, then 255 for ever
  TimerObserver timer_observer;
};

struct ConsoleRun {
  std::string screen, error;  // what the program output on them
  bool ended = false;         // the entry PROC ended
  std::string failure;        // else why: a run-time error, a deadlock (with every blocked process), the time bound
  sim::Duration emulated;     // the run's emulated time
  sim::Duration busy;         // the processor's busy time
  std::uint64_t cycles = 0;   // emulated time in processor cycles
  std::string speed;          // the clock's grade, "20"
  std::vector<ProcessTime> processes;  // the CPU time of the program's processes, by where they start
};

// Runs the interpreter's entry PROC. Throws only what is the emulator's own fault.
ConsoleRun run_on_console(Interpreter& program, const ConsoleSettings& settings);

}  // namespace t800emu::occam2run
