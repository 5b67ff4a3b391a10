#pragma once
// ok, N, XWork := DARGUMENT.REDUCE (X, Z, Z.err): the argument reduction of DSIN (Z = DPi) and
// DTAN (Z = DPiBy2), KRoC forall/dargred.occ V1.4 (docs/cost-model.md, "DSIN's argument
// reduction"). occ21 never inlines it: the T800 calls the library's integer code, whose
// remainder is IEEE64QUOTREM (ieee64_quotrem.hpp).
#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// Charged from the caller's parameter loads to the results stored into ok, N and XWork, along
// the branches X takes; the values are the routine's. X finite, Z normal. Returns ok.
bool argument_reduce(t800::Workspace& ws, t800::Real64& xwork, t800::Int32& n, t800::Int32& ok, double x, double z,
                     double z_err);

}  // namespace t800emu::kernels::inmos_library
