#pragma once
// An occam run-time error: an arithmetic overflow, a subscript out of range, an IF with no TRUE
// condition, a CASE with no matching selection, a negative replicator count. In occam's default
// (HALT) error mode the processor stops; the kernel SDK throws this instead, and Kernel::run
// reports it with the process's name (a ProcessError). The SDK raises it whether or not the
// checking code is compiled in (CompileOptions::error_checks decides only what is charged):
// without the checks the real program would go on with a wrong value or a wild store.
#include <stdexcept>
#include <string>

namespace t800emu::t800 {

class RunTimeError : public std::runtime_error {
 public:
  explicit RunTimeError(const std::string& what) : std::runtime_error("occam run-time error: " + what) {}
};

}  // namespace t800emu::t800
