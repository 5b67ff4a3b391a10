#pragma once
// An exception thrown inside a process, re-raised from Kernel::run() with the process's name.
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace t800emu::sim {

class ProcessError : public std::runtime_error {
 public:
  // cause: the exception the process threw (not null).
  ProcessError(std::string process, std::exception_ptr cause);

  const std::string& process() const { return process_; }
  // The exception itself, to rethrow or inspect.
  const std::exception_ptr& cause() const { return cause_; }
  // Whether the cause is a broken invariant of the emulator, a std::logic_error (InvariantError
  // is one): our bug, not the emulated program's fault, which is a runtime_error.
  bool internal() const { return internal_; }

 private:
  ProcessError(std::string process, std::exception_ptr cause, std::pair<std::string, bool> what_and_internal);

  std::string process_;
  std::exception_ptr cause_;
  bool internal_;
};

}  // namespace t800emu::sim
