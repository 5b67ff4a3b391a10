#include "emulator/occam2run/predefined_run.hpp"

#include <array>

#include "emulator/occam2run/intrinsics.hpp"

namespace t800emu::occam2run {

namespace {
// the maths library's and the FPU's, then those occ21 compiles inline (intrinsics.cpp)
constexpr std::array<std::string_view, 36> kCosted = {
    "SIN",       "COS",        "DSIN",       "DCOS",        "ABS",        "DABS",       "SQRT",     "DSQRT",   "LONGADD",
    "LONGSUB",   "LONGSUM",    "LONGDIFF",   "LONGPROD",    "LONGDIV",    "SHIFTRIGHT", "SHIFTLEFT", "NORMALISE", "ASHIFTRIGHT",
    "ASHIFTLEFT", "ROTATERIGHT", "ROTATELEFT", "FRACMUL",    "MULBY2",     "DMULBY2",    "DIVBY2",   "DDIVBY2", "FPINT",
    "DFPINT",    "ISNAN",      "DISNAN",     "NOTFINITE",   "DNOTFINITE", "ORDERED",    "DORDERED", "MINUSX",  "DMINUSX"};
}

bool is_costed_predefined(std::string_view name) {
  for (std::string_view n : kCosted) {
    if (n == name) return true;
  }
  return false;
}

std::string refusal_reason(std::string_view name) {
  if (is_library_call(name)) return " (occ21 calls its library routine, not inline code)";
  return "";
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
