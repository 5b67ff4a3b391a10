#pragma once
// The IEEE 754 recommended functions of occam 2's predefined set (Appendix of the occam 2
// reference manual; ANSI/IEEE 754-1985 appendix): COPYSIGN, LOGB, NEXTAFTER and SCALEB, and
// their REAL64 twins. occ21 compiles none inline (occ21-asm on `COPYSIGN (a, b)`: "cannot open
// file forall.lib"), so each is a call of the T8 compiler library's routine (KRoC
// modules/inmoslibs/libsrc/forall: rcpysign.occ V1.2, dcpysign.occ V1.1, rlogb.occ V1.1,
// dlogb.occ V1.1, rnxtaftr.occ V1.4, dnxtaftr.occ V1.4, rscaleb.occ V1.1), charged as the code
// occ21-asm prints for that file (integer code on the REAL's bits), instruction by instruction.
// Bodies as maths_routines.hpp calls them: the arguments passed, the body from the `call` on.
#include <cstdint>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels {

t800::Fp<float> COPYSIGN_body(t800::Workspace& caller, float y, float z);
t800::Fp<double> DCOPYSIGN_body(t800::Workspace& caller, double y, double z);
t800::Fp<float> LOGB_body(t800::Workspace& caller, float y);
t800::Fp<double> DLOGB_body(t800::Workspace& caller, double y);
t800::Fp<float> NEXTAFTER_body(t800::Workspace& caller, float y, float z);
t800::Fp<double> DNEXTAFTER_body(t800::Workspace& caller, double y, double z);
// SCALEB is inmos_library::scaleb_body (inmos_real32_support.hpp), which EXP and SINH call too.

}  // namespace t800emu::kernels
