#include "emulator/sim/process_error.hpp"

#include <utility>

namespace t800emu::sim {

namespace {
// The cause's message, and whether it is a broken invariant (a logic_error).
std::pair<std::string, bool> describe(const std::exception_ptr& cause) {
  try {
    std::rethrow_exception(cause);
  } catch (const std::logic_error& e) {
    return {e.what(), true};
  } catch (const std::exception& e) {
    return {e.what(), false};
  } catch (...) {
    return {"unknown exception", false};
  }
}
}  // namespace

ProcessError::ProcessError(std::string process, std::exception_ptr cause)
    : ProcessError(std::move(process), cause, describe(cause)) {}

ProcessError::ProcessError(std::string process, std::exception_ptr cause, std::pair<std::string, bool> what_and_internal)
    : std::runtime_error("process '" + process + "': " + what_and_internal.first),
      process_(std::move(process)),
      cause_(std::move(cause)),
      internal_(what_and_internal.second) {}

}  // namespace t800emu::sim
