#pragma once
// The predefined routines a running program may call: those whose cost the kernels derive
// (the maths library's routines, transliterated line by line: occam_kernels/maths/), those
// that are one FPU instruction or a few (ABS: fpuabs; SQRT: the fpusqrt sequence), and those
// occ21 compiles inline (intrinsics.hpp: LONGADD ... FRACMUL, MULBY2 ... MINUSX). The front end
// knows more (emulator/occam2/predefined.cpp); a program calling one of the others is refused
// before it runs (docs/occam.md).
#include <string>
#include <string_view>

#include "emulator/t800/costed.hpp"

namespace t800emu::occam2run {

bool is_costed_predefined(std::string_view name);
std::string costed_predefined_list();  // "SIN, COS, DSIN, DCOS, ABS, DABS, SQRT, DSQRT, LONGADD, ..."

// Why a routine that is not costed is refused, beyond "not costed yet": " (occ21 calls its
// library routine, not inline code)" for COPYSIGN, LOGB, SCALEB, NEXTAFTER and their D twins.
std::string refusal_reason(std::string_view name);


// The library body of a one-argument REAL32 maths routine (SIN, COS, ATAN, EXP, ...), called
// once its argument is passed in a word; nullptr for any other name.
using Real32Routine = t800::Fp<float> (*)(t800::Workspace& caller, float x);
Real32Routine real32_library_routine(std::string_view name);
// The same for a REAL64 routine (DSIN, DCOS, DASIN, DACOS), its argument passed by reference.
using Real64Routine = t800::Fp<double> (*)(t800::Workspace& caller, double x);
Real64Routine real64_library_routine(std::string_view name);

}  // namespace t800emu::occam2run
