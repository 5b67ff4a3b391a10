#pragma once
// A process's workspace as the occam compiler lays it out, and the meter that charges the cycles
// of the instructions the compiler would emit (docs/cost-model.md). Costed arithmetic (costed.hpp)
// and the maths library charge through it; the cycles land in the process and are spent on its
// processor at the next point where time matters.
#include <algorithm>
#include <cstdint>

#include "emulator/occam/process.hpp"
#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/memory.hpp"
#include "emulator/t800/memory_use.hpp"

namespace t800emu::t800 {

struct CompileOptions {
  bool error_checks = true;  // occam's default error mode: fpchkerr after each FP assignment
  // The FPU finishes an arithmetic op while the integer unit issues the integer instructions
  // after it (docs/cost-model.md, "FPU/CPU overlap"): a model, not sourced, so off by default.
  bool fpu_overlap = false;
};

// What a sequence of instructions costs: its on-chip cycles, and the code bytes (prefixes
// included) and data words that the external-memory rule prices. Packed in one word, so that
// adding up a sequence is one addition and a sequence known at compile time is one constant:
// cycles in bits 0-31, code bytes in bits 32-47, data words in bits 48-63. A charged sequence
// is a statement or a library routine's few lines, far below each field's limit.
class Cost {
 public:
  constexpr Cost() = default;
  // One instruction; `operand` decides its pfix/nfix bytes (one cycle and one code byte each).
  static constexpr Cost of(Instr i, std::int64_t operand = 0) {
    const InstrInfo& in = info(i);
    const auto prefixes = static_cast<std::uint64_t>(prefix_bytes(operand));
    return Cost(in.cycles + prefixes, in.code_bytes + prefixes, in.data_words);
  }
  // The pfix/nfix bytes `operand` needs, alone (the operand of a jump whose distance is known).
  static constexpr Cost prefixes(std::int64_t operand) {
    const auto n = static_cast<std::uint64_t>(prefix_bytes(operand));
    return Cost(n, n, 0);
  }
  // A soft channel's copy of w words: 2w cycles (t800-timing.md §2b), each word read and written.
  static constexpr Cost copy(std::uint64_t w) { return Cost(2 * w, 0, 2 * w); }
  // Cycles that are neither code nor data (the operand-dependent part of prod, shl, ...).
  static constexpr Cost cycles_only(std::uint64_t cycles) { return Cost(cycles, 0, 0); }

  constexpr std::uint64_t cycles() const { return bits_ & 0xFFFF'FFFFu; }
  constexpr std::uint32_t code_bytes() const { return static_cast<std::uint32_t>((bits_ >> 32) & 0xFFFFu); }
  constexpr std::uint32_t data_words() const { return static_cast<std::uint32_t>(bits_ >> 48); }

  friend constexpr Cost operator+(Cost a, Cost b) { return Cost(Packed{a.bits_ + b.bits_}); }
  constexpr Cost& operator+=(Cost b) {
    bits_ += b.bits_;
    return *this;
  }
  friend constexpr bool operator==(Cost a, Cost b) = default;

 private:
  struct Packed {
    std::uint64_t bits;
  };
  constexpr explicit Cost(Packed p) : bits_(p.bits) {}
  constexpr Cost(std::uint64_t cycles, std::uint64_t code_bytes, std::uint64_t data_words)
      : bits_(cycles | code_bytes << 32 | data_words << 48) {}
  std::uint64_t bits_ = 0;
};

// ldc n; fpentry; op: a selector-sequence FPU op (t800-timing.md §1).
constexpr Cost selector_cost(Instr i) {
  return Cost::of(Instr::ldc, selector_code(i)) + Cost::of(Instr::fpentry) + Cost::of(i);
}

class Workspace {
 public:
  Workspace(occam::Process& p, MemoryConfig memory, CompileOptions options = {})
      : process_(&p),
        memory_(memory),
        options_(options),
        use_(memory.use != nullptr ? &memory.use->part(&p) : nullptr),
        repeats_(use_ != nullptr ? &use_->repeats : &kNotCounting),
        external_(memory.any_external()) {}
  // A library routine's frame: the caller's process, layout and memory-map part, without looking
  // the part up again (it runs at every call).
  struct SameProcess {};
  Workspace(SameProcess, const Workspace& caller)
      : process_(caller.process_),
        memory_(caller.memory_),
        options_(caller.options_),
        use_(caller.use_),
        repeats_(caller.repeats_),
        external_(caller.external_) {}
  ~Workspace() {
    if (use_ != nullptr) use_->live_words -= next_slot_;
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  // Charge an instruction sequence. Charging a sequence at once is the same as charging its
  // instructions one by one: the external-memory fetch count carries its remainder across
  // charges, so it is the floor of all code bytes so far over 4 either way.
  [[gnu::always_inline]] void charge(Cost c) { charge_less(c, 0); }
  // FPU/CPU overlap (docs/cost-model.md): `integer` is integer-unit instructions (address loads)
  // that follow the last FPU arithmetic op charged, `rest` what follows them (it begins with an
  // FPU instruction, which waits for the FPU). Up to the FPU's remaining busy cycles of
  // `integer` are hidden. Without the option (or without a busy FPU) it is charge(integer + rest).
  [[gnu::always_inline]] void charge_after_fpu(Cost integer, Cost rest) { charge_after_fpu(integer + rest, integer.cycles()); }
  // The same for a sequence `c` whose first `integer_cycles` are integer-unit instructions.
  [[gnu::always_inline]] void charge_after_fpu(Cost c, std::uint64_t integer_cycles) {
    charge_less(c, fpu_busy_ < integer_cycles ? fpu_busy_ : integer_cycles);
  }
  // The FPU arithmetic op `i` was just charged: it stays busy for its FPU cycles beyond issue.
  [[gnu::always_inline]] void fpu_started(Instr i) {
    if (options_.fpu_overlap) [[unlikely]] fpu_busy_ = fpu_busy_cycles(i);
  }
  // Charge one instruction; `operand` decides its pfix/nfix bytes (one cycle each).
  [[gnu::always_inline]] void op(Instr i, std::int64_t operand = 0) { charge(Cost::of(i, operand)); }
  // An instruction whose time grows with its operand (prod b+4, shl n+2, ...): base + extra.
  [[gnu::always_inline]] void op_plus(Instr i, std::uint32_t extra, std::int64_t operand = 0) {
    charge(Cost::of(i, operand) + Cost::cycles_only(extra));
  }
  // Selector-sequence FPU op: ldc n; fpentry (t800-timing.md §1).
  [[gnu::always_inline]] void fpu_selector(Instr i) { charge(selector_cost(i)); }
  // cj: taken when the condition is false (the IF branch is skipped).
  [[gnu::always_inline]] void cj(bool taken) { op(taken ? Instr::cj_taken : Instr::cj_not_taken); }

  // Workspace slots in words, allocated in declaration order from offset 0.
  std::uint16_t allocate(std::uint16_t words) {
    const std::uint16_t slot = next_slot_;
    next_slot_ = static_cast<std::uint16_t>(next_slot_ + words);
    if (use_ != nullptr) {
      use_->live_words += words;
      if (use_->live_words > use_->peak_words) use_->peak_words = use_->live_words;
    }
    return slot;
  }
  std::uint16_t size_words() const { return next_slot_; }
  // The end of an occam scope: the slots from `first` up are free again, so a declaration in a
  // loop body takes the same slots in every iteration, and a declaration after a loop takes the
  // slots its control block had (the kernel SDK's loops call it; control_flow.hpp).
  void release(std::uint16_t first) {
    if (first < next_slot_) {
      if (use_ != nullptr) use_->live_words -= next_slot_ - first;
      next_slot_ = first;
    }
  }

  bool error_checks() const { return options_.error_checks; }
  const CompileOptions& options() const { return options_; }
  const MemoryConfig& memory() const { return memory_; }
  occam::Process& process() const { return *process_; }
  MemoryUse::ProcessPart* memory_use() const { return use_; }

 private:
  // `c` less `hidden` cycles that ran under the FPU (no fewer than its on-chip cycles less them).
  [[gnu::always_inline]] void charge_less(Cost c, std::uint64_t hidden) {
    std::uint64_t cycles = c.cycles() - hidden;
    if (*repeats_ == 0) [[unlikely]] memory_.use->add_code(c.code_bytes());
    if (external_) [[unlikely]] cycles += external_cost(c);
    process_->charge(cycles);
    fpu_busy_ = 0;  // any other sequence ends the overlap: it may hold an FPU instruction
  }
  // External memory (t800-timing.md §3, modelling suggestion L): each data word in an external
  // workspace and each 4-byte instruction fetch from external code costs the external cycle
  // minus the on-chip cycle.
  std::uint64_t external_cost(Cost c) {
    fetch_bytes_ += c.code_bytes();
    const std::uint64_t fetches = fetch_bytes_ / facts::fetch_bytes;
    fetch_bytes_ %= facts::fetch_bytes;
    return c.data_words() * memory_.data_extra() + fetches * memory_.fetch_extra();
  }

  occam::Process* process_;
  MemoryConfig memory_;
  CompileOptions options_;
  // Without a memory map nothing is counted: the check reads a shared non-zero value, so that
  // charge() tests one load and not a null pointer first (it runs at every instruction charged).
  static constexpr int kNotCounting = 1;
  MemoryUse::ProcessPart* use_;
  const int* repeats_;  // use_->repeats, or kNotCounting
  bool external_;
  std::uint16_t next_slot_ = 0;
  std::uint32_t fetch_bytes_ = 0;
  std::uint32_t fpu_busy_ = 0;  // the last FPU op's cycles left beyond its issue (overlap on)
};

// A routine's code is counted once on a processor, the first time it runs (docs/cost-model.md,
// "The memory map"): while one already counted runs (a second call of SIN, IEEE64QUOTREM's second
// call in DARGUMENT.REDUCE, a loop's next iteration), the code count of its process pauses; a
// routine run for the first time inside one counts.
class CodeOnce {
 public:
  CodeOnce(Workspace& ws, std::string_view routine) : part_(ws.memory_use()) {
    if (part_ == nullptr) return;
    saved_ = part_->repeats;
    part_->repeats = ws.memory().use->first_call(routine) ? 0 : saved_ + 1;
  }
  // The same for a piece of code known by its address: an occam statement, counted the first
  // time it runs on the processor.
  CodeOnce(Workspace& ws, const void* code) : part_(ws.memory_use()) {
    if (part_ == nullptr) return;
    saved_ = part_->repeats;
    part_->repeats = ws.memory().use->first_run(code) ? 0 : saved_ + 1;
  }
  ~CodeOnce() {
    if (part_ != nullptr) part_->repeats = saved_;
  }
  // What this code charges from here on is its code running again (a loop's next iteration).
  void repeat() {
    if (part_ != nullptr) part_->repeats = saved_ + 1;
  }
  CodeOnce(const CodeOnce&) = delete;
  CodeOnce& operator=(const CodeOnce&) = delete;

 private:
  MemoryUse::ProcessPart* part_;
  int saved_ = 0;
};

}  // namespace t800emu::t800
