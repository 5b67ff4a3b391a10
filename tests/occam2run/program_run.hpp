// Helpers of the occam2run tests: run an occam 2 source text on one emulated T800 and read
// what it printed and the cycles its processor spent; measure one construct's cycles as the
// difference between two programs that differ only in that construct, so that the entry PROC's
// own code (its ajw, the end) cancels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/occam2run/interpreter.hpp"
#include "emulator/sim/time.hpp"
#include "emulator/t800/workspace.hpp"

namespace occam2run_test {

using t800emu::occam::Priority;
using t800emu::t800::Cost;
using t800emu::t800::Instr;

// One run of a program's entry PROC (CHAN OF BYTE keyboard, screen, error).
struct Run {
  std::string screen;           // the bytes output on screen
  std::string error;            // the bytes output on error
  bool ended = false;           // the entry PROC and all its processes ended
  std::string failure;          // else why: "t.occ:L:C: run-time error: ...", or a deadlock
  std::uint64_t busy_cycles = 0;  // the processor's busy time, in 20 MHz cycles
  std::uint64_t end_cycles = 0;   // the emulated time when the run stopped, in cycles
  t800emu::sim::Time end;
  std::vector<t800emu::occam2run::ProcessTime> processes;  // the interpreter's per-process time
  std::uint64_t code_bytes = 0;  // the processor's code on the memory map
};

// Compiles `source` as the file "t.occ" (occam2::compile_text) and runs its last PROC on one
// T800-20 with on-chip memory at `priority`; the keyboard gives `keyboard`, then 255s.
Run run_source(const std::string& source, Priority priority = Priority::high, const std::string& keyboard = "");

// A program around one construct: the prelude's PROCs (out.int), `top` at the top level, then
//   PROC main (CHAN OF BYTE keyboard, screen, error)
//     <decls>
//     SEQ
//       SKIP
//       <setup>
//       <construct>
//       <after>
//   :
// Each part is written unindented, one statement (or declaration) a line; the builder indents.
struct Program {
  std::string top;
  std::string decls;
  std::string setup;
  std::string construct;
  std::string after;  // prints what the construct computed (only in the value run)
};

std::string source_of(const Program& p, bool with_construct, bool with_after);

// The program with its construct and its printing: what it printed, whether it ended.
Run run_with_output(const Program& p, Priority priority = Priority::high);

// The construct's cycles: busy cycles with it, less busy cycles without it (neither prints).
// Both runs must end; a failure is reported through Catch.
std::int64_t construct_cycles(const Program& p, Priority priority = Priority::high);

// The checks of a construct's test, each reported with the program's parts: what the program
// printed, the construct's cycles (construct_cycles), both.
void check_value(const Program& p, const std::string& printed, Priority priority = Priority::high);
void check_cycles(const Program& p, std::int64_t cycles, Priority priority = Priority::high);
void check(const Program& p, const std::string& printed, std::int64_t cycles, Priority priority = Priority::high);
// A whole program (`text`, ending with its last line) stops with `failure`.
void check_failure_of(const std::string& text, const std::string& failure);

// `out.int (e, screen)` and a space after it: a line for Program::after.
std::string print(const std::string& e);

// One instruction's cycles on-chip with its operand's pfix/nfix bytes (cost_table.hpp;
// docs/cost-model.md rule 13): what the hand sums of the tests are made of.
inline std::int64_t cyc(Instr i, std::int64_t operand = 0) { return static_cast<std::int64_t>(Cost::of(i, operand).cycles()); }

}  // namespace occam2run_test
