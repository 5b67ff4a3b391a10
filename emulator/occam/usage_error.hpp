#pragma once
// The emulated program broke an occam rule, such as two processes outputting to one channel at
// once: the program's fault, not the emulator's (that is a sim::InvariantError), so the command
// line reports an emulation error (exit 1), as for a deadlock.
#include <stdexcept>

namespace t800emu::occam {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace t800emu::occam
