#include "emulator/occam2run/predefined_run.hpp"

#include <array>

namespace t800emu::occam2run {

namespace {
constexpr std::array<std::string_view, 8> kCosted = {"SIN", "COS", "DSIN", "DCOS", "ABS", "DABS", "SQRT", "DSQRT"};
}

bool is_costed_predefined(std::string_view name) {
  for (std::string_view n : kCosted) {
    if (n == name) return true;
  }
  return false;
}

std::string costed_predefined_list() {
  std::string out;
  for (std::string_view n : kCosted) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace t800emu::occam2run
