#pragma once
// The predefined routines a running program may call: those whose cost the kernels derive
// (the maths library's SIN/COS/DSIN/DCOS, transliterated line by line) and those that are one
// FPU instruction or a few (ABS: fpuabs; SQRT: the fpusqrt sequence). The front end knows more (emulator/occam2/predefined.cpp); a
// program calling one of the others is refused before it runs (docs/occam.md).
#include <string>
#include <string_view>

namespace t800emu::occam2run {

bool is_costed_predefined(std::string_view name);
std::string costed_predefined_list();  // "SIN, COS, DSIN, DCOS, ABS, DABS, SQRT, DSQRT"

}  // namespace t800emu::occam2run
