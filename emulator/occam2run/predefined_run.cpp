#include "emulator/occam2run/predefined_run.hpp"

#include <array>
#include <utility>

#include "occam_kernels/maths/inmos_maths.hpp"

#include "emulator/occam2run/intrinsics.hpp"

namespace t800emu::occam2run {

namespace {

// The maths library's and the FPU's, then those occ21 compiles inline (intrinsics.cpp). TAN,
// ATAN2 and POWER stay refused (and the REAL64 routines but DSIN, DCOS, DASIN, DACOS): on a T800
// their main paths call REAL32OP, the integer IEEE32OP of the compiler library
// (forall/r32op.occ, ie32op.occ), which is not transliterated.
constexpr std::array<std::string_view, 47> kCosted = {
    "SIN", "COS", "DSIN", "DCOS", "DASIN", "DACOS", "ATAN", "ASIN", "ACOS", "EXP", "ALOG", "ALOG10", "SINH",
    "COSH", "TANH", "ABS", "DABS", "SQRT", "DSQRT", "LONGADD", "LONGSUB", "LONGSUM", "LONGDIFF", "LONGPROD",
    "LONGDIV", "SHIFTRIGHT", "SHIFTLEFT", "NORMALISE", "ASHIFTRIGHT", "ASHIFTLEFT", "ROTATERIGHT",
    "ROTATELEFT", "FRACMUL", "MULBY2", "DMULBY2", "DIVBY2", "DDIVBY2", "FPINT", "DFPINT", "ISNAN", "DISNAN",
    "NOTFINITE", "DNOTFINITE", "ORDERED", "DORDERED", "MINUSX", "DMINUSX"};

const std::array<std::pair<std::string_view, Real32Routine>, 11> kReal32Routines = {{
    {"SIN", &kernels::SIN_body}, {"COS", &kernels::COS_body}, {"ATAN", &kernels::ATAN_body},
    {"ASIN", &kernels::ASIN_body}, {"ACOS", &kernels::ACOS_body}, {"EXP", &kernels::EXP_body},
    {"ALOG", &kernels::ALOG_body}, {"ALOG10", &kernels::ALOG10_body}, {"SINH", &kernels::SINH_body},
    {"COSH", &kernels::COSH_body}, {"TANH", &kernels::TANH_body},
}};

const std::array<std::pair<std::string_view, Real64Routine>, 4> kReal64Routines = {{
    {"DSIN", &kernels::DSIN_body}, {"DCOS", &kernels::DCOS_body}, {"DASIN", &kernels::DASIN_body},
    {"DACOS", &kernels::DACOS_body},
}};

}  // namespace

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

Real32Routine real32_library_routine(std::string_view name) {
  for (const auto& [n, routine] : kReal32Routines) {
    if (n == name) return routine;
  }
  return nullptr;
}

Real64Routine real64_library_routine(std::string_view name) {
  for (const auto& [n, routine] : kReal64Routines) {
    if (n == name) return routine;
  }
  return nullptr;
}

}  // namespace t800emu::occam2run
