#pragma once
// What a processor's programs occupy, for the memory map (docs/cost-model.md, "The memory map"):
// the most workspace each of its processes uses, and the code bytes of the instructions its
// kernels run, each routine (a library function, a loop's body) counted the first time it runs. The workspaces (workspace.hpp) record into
// it; the processor owns it.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <unordered_set>

#include "emulator/t800/cost_table.hpp"
#include "emulator/t800/memory.hpp"

namespace t800emu::t800 {

class MemoryUse {
 public:
  // One process's part. Its workspaces (a kernel's, the library frames it calls) are nested, so
  // their live words add up; `peak_words` is the most at any time.
  struct ProcessPart {
    std::uint32_t live_words = 0, peak_words = 0;
    int repeats = 0;  // non-zero inside a routine already counted (CodeOnce): no code is counted
  };

  // The part of process `key` (its occam::Process), made on first use; the address is stable.
  ProcessPart& part(const void* key) {
    auto& p = parts_[key];
    if (!p) p = std::make_unique<ProcessPart>();
    return *p;
  }
  void add_code(std::uint32_t bytes) { code_bytes_ += bytes; }
  // True the first time a routine of this name is entered on this processor.
  bool first_call(std::string_view routine) {
    if (routines_.contains(routine)) return false;  // no string made: it runs every call
    routines_.emplace(routine);
    return true;
  }

  // True the first time a piece of code known by its address runs on this processor (the
  // occam interpreter's statements).
  bool first_run(const void* code) { return code_.insert(code).second; }

  std::uint64_t code_bytes() const { return code_bytes_; }
  std::size_t processes() const { return parts_.size(); }
  // The words of all processes' workspaces at their peaks (they may all be live at once).
  std::uint64_t workspace_words() const {
    std::uint64_t w = 0;
    for (const auto& [key, p] : parts_) w += p->peak_words;
    return w;
  }

 private:
  std::map<const void*, std::unique_ptr<ProcessPart>> parts_;  // summed only: the order is irrelevant
  std::set<std::string, std::less<>> routines_;
  std::unordered_set<const void*> code_;
  std::uint64_t code_bytes_ = 0;
};

// A processor's memory map: its workspaces (each process's peak and the scheduler's words below
// its Wptr, t800-timing.md §8), its code, and what of them the 4 KB on-chip RAM holds above the
// reserved low words (§0).
struct MemoryMap {
  std::uint64_t workspace_bytes = 0, code_bytes = 0, onchip_bytes = 0;
  bool fits_onchip() const { return onchip_bytes <= static_cast<std::uint64_t>(facts::onchip_bytes); }
};

inline MemoryMap memory_map(const MemoryUse& use, const MemoryConfig& config) {
  MemoryMap m;
  const auto word = static_cast<std::uint64_t>(4);
  m.workspace_bytes = (use.workspace_words() + use.processes() * static_cast<std::uint64_t>(facts::process_reserved_words)) * word;
  m.code_bytes = use.code_bytes();
  m.onchip_bytes = static_cast<std::uint64_t>(facts::onchip_reserved_bytes);
  if (config.workspace == MemoryPlace::onchip) m.onchip_bytes += m.workspace_bytes;
  if (config.code == MemoryPlace::onchip) m.onchip_bytes += m.code_bytes;
  return m;
}

}  // namespace t800emu::t800
