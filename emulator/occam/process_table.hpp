#pragma once
// The processes of one scheduler (a Processor or the Environment), by slot. An ended process's
// slot is reused, and each slot's wake epoch only ever increases, so a timer wake-up an ended
// process left pending can never match the slot's next process (on_wake checks slot and epoch).
#include <cstdint>
#include <memory>
#include <vector>

#include "emulator/occam/process.hpp"

namespace t800emu::occam {

class ProcessTable {
 public:
  Process& add(std::unique_ptr<Process> p) {
    std::uint32_t slot;
    if (!free_.empty()) {
      slot = free_.back();
      free_.pop_back();
    } else {
      slot = static_cast<std::uint32_t>(slots_.size());
      slots_.emplace_back();
      epochs_.push_back(0);
    }
    p->slot = slot;
    p->wake_epoch = epochs_[slot];
    slots_[slot] = std::move(p);
    return *slots_[slot];
  }
  // Ends p: voids every wake-up it left pending and frees its slot.
  void remove(const Process& p) {
    const std::uint32_t slot = p.slot;
    epochs_[slot] = p.wake_epoch + 1;
    slots_[slot].reset();
    free_.push_back(slot);
  }
  // The live process in a slot, or nullptr.
  Process* at(std::uint32_t slot) const { return slot < slots_.size() ? slots_[slot].get() : nullptr; }
  // The live processes in slot order.
  std::vector<const Process*> live() const {
    std::vector<const Process*> out;
    for (const auto& s : slots_) {
      if (s) out.push_back(s.get());
    }
    return out;
  }

 private:
  std::vector<std::unique_ptr<Process>> slots_;
  std::vector<std::uint32_t> free_;
  std::vector<std::uint32_t> epochs_;
};

}  // namespace t800emu::occam
