#include "emulator/occam2run/predefined_run.hpp"

#include <array>

#include "occam_kernels/maths/maths_routines.hpp"

#include "emulator/occam2run/intrinsics.hpp"

namespace t800emu::occam2run {

namespace {

// The FPU's, then those occ21 compiles inline (intrinsics.cpp); the maths library's are
// kernels::maths_routines().
constexpr std::array<std::string_view, 32> kInline = {
    "ABS", "DABS", "SQRT", "DSQRT", "LONGADD", "LONGSUB", "LONGSUM", "LONGDIFF", "LONGPROD", "LONGDIV", "SHIFTRIGHT",
    "SHIFTLEFT", "NORMALISE", "ASHIFTRIGHT", "ASHIFTLEFT", "ROTATERIGHT", "ROTATELEFT", "FRACMUL", "MULBY2", "DMULBY2",
    "DIVBY2", "DDIVBY2", "FPINT", "DFPINT", "ISNAN", "DISNAN", "NOTFINITE", "DNOTFINITE", "ORDERED", "DORDERED",
    "MINUSX", "DMINUSX"};

}  // namespace

bool is_costed_predefined(std::string_view name) {
  if (kernels::find_maths_routine(name) != nullptr) return true;
  for (std::string_view n : kInline) {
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
  const auto add = [&out](std::string_view n) {
    if (!out.empty()) out += ", ";
    out += n;
  };
  for (const kernels::MathsRoutine& r : kernels::maths_routines()) add(r.name);
  for (std::string_view n : kInline) add(n);
  return out;
}

}  // namespace t800emu::occam2run
