#pragma once
// A process's workspace as the occam compiler lays it out, and the meter that charges the cycles
// of the instructions the compiler would emit (docs/cost-model.md). Costed arithmetic (costed.hpp)
// and the maths library charge through it; the cycles land in the process and are spent on its
// processor at the next point where time matters.
#include <cstdint>

#include "emulator/occam/process.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/memory.hpp"

namespace t800emu::t800 {

struct CompileOptions {
  bool error_checks = true;  // occam's default error mode: fpchkerr after each FP assignment
};

class Workspace {
 public:
  Workspace(occam::Process& p, MemoryConfig memory, CompileOptions options = {})
      : process_(&p), memory_(memory), options_(options) {}

  // Charge one instruction; `operand` decides its pfix/nfix bytes (one cycle each).
  [[gnu::always_inline]] void op(Instr i, std::int64_t operand = 0) {
    const InstrInfo& in = info(i);
    const int prefixes = prefix_bytes(operand);
    std::uint64_t cycles = in.cycles + static_cast<unsigned>(prefixes);
    if (memory_.external) cycles += external_cost(in, prefixes);
    process_->charge(cycles);
  }
  // An instruction whose time grows with its operand (prod b+4, shl n+2, ...): base + extra.
  void op_plus(Instr i, std::uint32_t extra, std::int64_t operand = 0) {
    op(i, operand);
    process_->charge(extra);
  }
  // Selector-sequence FPU op: ldc n; fpentry (t800-timing.md §1).
  void fpu_selector(Instr i) {
    op(Instr::ldc, selector_code(i));
    op(Instr::fpentry);
    op(i);
  }
  // cj: taken when the condition is false (the IF branch is skipped).
  void cj(bool taken) { op(taken ? Instr::cj_taken : Instr::cj_not_taken); }

  // Workspace slots in words, allocated in declaration order from offset 0.
  std::uint16_t allocate(std::uint16_t words) {
    const std::uint16_t slot = next_slot_;
    next_slot_ = static_cast<std::uint16_t>(next_slot_ + words);
    return slot;
  }
  std::uint16_t size_words() const { return next_slot_; }

  bool error_checks() const { return options_.error_checks; }
  const CompileOptions& options() const { return options_; }
  const MemoryConfig& memory() const { return memory_; }
  occam::Process& process() const { return *process_; }

 private:
  // External memory (t800-timing.md §3, modelling suggestion L): each data word and each
  // 4-byte instruction fetch costs the external cycle minus the on-chip cycle.
  std::uint64_t external_cost(const InstrInfo& in, int prefixes) {
    const std::uint32_t extra = memory_.extra_cycles_per_word();
    fetch_bytes_ += in.code_bytes + static_cast<unsigned>(prefixes);
    const std::uint64_t fetches = fetch_bytes_ / 4;
    fetch_bytes_ %= 4;
    return (in.data_words + fetches) * extra;
  }

  occam::Process* process_;
  MemoryConfig memory_;
  CompileOptions options_;
  std::uint16_t next_slot_ = 0;
  std::uint32_t fetch_bytes_ = 0;
};

}  // namespace t800emu::t800
