#pragma once
// Where a processor's code and data live: the 4 KB on-chip RAM (one cycle a word) or external
// memory (at least 3 cycles a word plus programmed wait states), t800-timing.md §3.
#include <cstdint>

#include "emulator/t800/cost_table.hpp"

namespace t800emu::t800 {

struct MemoryConfig {
  bool external = false;  // workspace and code in external memory
  int wait_states = 0;    // extra processor cycles per external access (MemWait)

  // Cycles an access costs beyond the on-chip cycle the listed instruction times assume.
  std::uint32_t extra_cycles_per_word() const {
    return external ? static_cast<std::uint32_t>(facts::external_min_cycles + wait_states - 1) : 0;
  }
};

}  // namespace t800emu::t800
