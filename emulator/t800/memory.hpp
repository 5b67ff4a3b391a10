#pragma once
// Where a processor's workspace and code live: the 4 KB on-chip RAM (one cycle a word) or external
// memory (at least 3 cycles a word plus programmed wait states), t800-timing.md §3. The common
// real layout puts the workspace on-chip and the code outside (docs/topology-format.md, CODE).
#include <cstdint>

#include "emulator/t800/cost_table.hpp"

namespace t800emu::t800 {

class MemoryUse;

enum class MemoryPlace : std::uint8_t { onchip, external };

struct MemoryConfig {
  MemoryPlace workspace = MemoryPlace::onchip;  // data: the processes' workspaces
  MemoryPlace code = MemoryPlace::onchip;       // instructions and the constant tables
  int wait_states = 0;                          // extra processor cycles per external access (MemWait)
  // Where this processor's workspace and code sizes are recorded (the memory map), or nowhere.
  MemoryUse* use = nullptr;

  static constexpr MemoryConfig onchip() { return {}; }
  static constexpr MemoryConfig external(int wait) { return {MemoryPlace::external, MemoryPlace::external, wait, nullptr}; }
  // Workspace on-chip, code in external memory.
  static constexpr MemoryConfig code_external(int wait) { return {MemoryPlace::onchip, MemoryPlace::external, wait, nullptr}; }

  bool any_external() const { return workspace == MemoryPlace::external || code == MemoryPlace::external; }
  bool all_onchip() const { return !any_external(); }
  // Cycles an external access costs beyond the on-chip cycle the listed instruction times assume.
  std::uint32_t extra_cycles_per_word() const {
    return static_cast<std::uint32_t>(facts::external_min_cycles + wait_states - 1);
  }
  // The same for a data word, and for a word of instructions fetched (t800-timing.md §1: the
  // T800 fetches instructions a word, 4 bytes, at a time).
  std::uint32_t data_extra() const { return workspace == MemoryPlace::external ? extra_cycles_per_word() : 0; }
  std::uint32_t fetch_extra() const { return code == MemoryPlace::external ? extra_cycles_per_word() : 0; }
};

}  // namespace t800emu::t800
