#pragma once
// DPOWER (Base.r, Expn.r) of dblmath.lib (dpowfl.occ, inmos_maths_dpower.cpp): VAL REAL64s by
// reference, passed `ldl Expn.r; ldl Base.r`; the NaNs through REAL64OP, then DFLOATING.UNPACK,
// DFPINT and DSCALEB. (Its own header, beside inmos_maths.hpp's DATAN2_body, so that adding it
// does not rebuild every file that includes inmos_maths.hpp.)
#include "occam_kernels/maths/inmos_maths.hpp"

namespace t800emu::kernels {

Fp<double> DPOWER_body(Workspace& caller, double x, double y);

}  // namespace t800emu::kernels
