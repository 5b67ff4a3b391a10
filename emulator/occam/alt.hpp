#pragma once
// occam ALT with channel-input, timer (AFTER) and SKIP guards, each with an optional boolean
// precondition. Selection follows the T800's enable/disable sequence (databook, ALT
// construction): guards are enabled in order; if none is ready the process waits; the first
// ready guard in textual order, found while disabling, is selected. Like the compiled code,
// select() only chooses: the chosen branch then performs its own input.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "emulator/occam/channel.hpp"
#include "emulator/occam/process.hpp"

namespace t800emu::occam {

class Alt {
 public:
  struct Guard {
    enum class Kind { input, timer, skip };
    Kind kind;
    ChannelBase* channel = nullptr;
    std::uint32_t after = 0;
    bool enabled = true;  // the boolean precondition
  };
  static Guard input(ChannelBase& c, bool enabled = true) { return {Guard::Kind::input, &c, 0, enabled}; }
  static Guard timer_after(std::uint32_t t, bool enabled = true) { return {Guard::Kind::timer, nullptr, t, enabled}; }
  static Guard skip(bool enabled = true) { return {Guard::Kind::skip, nullptr, 0, enabled}; }

  Alt(std::initializer_list<Guard> guards) : guards_(guards) {}
  explicit Alt(std::vector<Guard> guards) : guards_(std::move(guards)) {}  // a replicated ALT

  // Waits until a guard is ready and sets `chosen` to its index. An ALT with no enabled guard
  // behaves as STOP (occam 2): the process blocks forever, which a deadlock report will show.
  sim::Task select(Process& p, int& chosen);

 private:
  std::vector<Guard> guards_;
  std::string channel_names_;  // for deadlock reports, built at the first wait
};

}  // namespace t800emu::occam
