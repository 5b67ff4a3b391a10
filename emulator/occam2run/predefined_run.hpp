#pragma once
// The predefined routines a running program may call: those whose cost the kernels derive
// (the maths library's routines, transliterated line by line: occam_kernels/maths/), those
// that are one FPU instruction or a few (ABS: fpuabs; SQRT: the fpusqrt sequence), and those
// occ21 compiles inline (intrinsics.hpp: LONGADD ... FRACMUL, MULBY2 ... MINUSX). The front end
// knows more (emulator/occam2/predefined.cpp); a program calling one of the others is refused
// before it runs (docs/occam.md).
#include <string>
#include <string_view>


namespace t800emu::occam2run {

bool is_costed_predefined(std::string_view name);
// "SIN, COS, ..., DSIN, ..., ABS, DABS, SQRT, DSQRT, LONGADD, ...": the maths library's
// (occam_kernels/maths/maths_routines.hpp), then the FPU's and the inline ones.
std::string costed_predefined_list();

// Why a routine that is not costed is refused, beyond "not costed yet": " (occ21 calls its
// library routine, not inline code)" for COPYSIGN, LOGB, SCALEB, NEXTAFTER and their D twins.
std::string refusal_reason(std::string_view name);


}  // namespace t800emu::occam2run
