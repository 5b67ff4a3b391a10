#pragma once
// A broken invariant of the emulator itself: a bug in t800emu, never the emulated program's
// fault (that is a std::runtime_error, such as occam::UsageError). Thrown in a process, it
// leaves Kernel::run() as a ProcessError whose internal() is true, and the command line reports
// an internal error (exit 3) instead of an emulation error (exit 1).
#include <stdexcept>

namespace t800emu::sim {

class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace t800emu::sim
