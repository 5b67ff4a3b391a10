#pragma once
// Shared pieces of the cost tests: a process to charge, and the cycle count of one table entry.
#include <cstdint>

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/processor.hpp"

namespace costs_test {

using t800emu::t800::Instr;

// Cycles of one instruction as the cost table lists it (on-chip memory, no operand prefixes).
constexpr std::uint64_t cyc(Instr i) { return t800emu::t800::info(i).cycles; }

// One pfix or nfix byte: one cycle (t800-timing.md §1). Expected sums write `n * kPrefix` with
// n counted by hand from the operand.
constexpr std::uint64_t kPrefix = 1;

// A process that is never started: the costed code only charges cycles into it.
struct Machine {
  t800emu::sim::Kernel kernel;
  t800emu::t800::Processor cpu{kernel, "cpu", t800emu::t800::Clock::mhz20()};
  t800emu::occam::Process& p = cpu.create("t", t800emu::occam::Priority::high);
};

}  // namespace costs_test
