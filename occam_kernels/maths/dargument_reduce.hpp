#pragma once
// DARGUMENT.REDUCE (KRoC modules/inmoslibs/libsrc/forall/dargred.occ V1.4, lines 35-336, the
// 32-bit code with TARGET.HAS.FPU): X REM Z as two IEEE64QUOTREMs (ieee64_quotrem.cpp) with the
// correction X - N * Z.err between them, called by DSIN (Z = DPi), DEXP and dhyperfl.occ's Dexp
// (Z = DLn2), DTAN (DPiBy2). occ21 never inlines it (tools/occ21/be/gen2.c:203, `falseval`).
#include <cstdint>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// How the caller's XWork receives the reduced argument. occ21 passes XWork's address as the
// hidden result (`ldlp XWork` before the call, occ21-asm on dsinfl.occ and dexpfl.occ), so
// nothing follows the call but `stl ok; stl N`: `direct`. DSIN's costing (before this was shared)
// charges a copy `ldlp; fpldnldb; ldlp; fpstnldb` after it: `copied`, kept so that DSIN's
// figures do not move (docs/cost-model.md, "Known defects").
enum class ReducedResult { direct, copied };

// ok, N, XWork := DARGUMENT.REDUCE (X, Z, Z.err), X a VAL REAL64 parameter of `ws` (by
// reference, `ldl X`), Z and Z.err constants (their addresses `ldc #40; ldpi`): charged along
// the branches the argument's bits take; the values are the routine's. X finite, Z normal (the
// branches of IEEE64QUOTREM for infinities, NaNs and a zero Z throw std::logic_error). The
// reduction is made only when the exponent of X exceeds that of Z by at most Max.Diff = 30;
// otherwise ok is FALSE. Returns ok; stores ok and N, and XWork's value.
bool dargument_reduce(t800::Workspace& ws, t800::Real64& xwork, t800::Int32& n, t800::Int32& ok, double x, double z,
                      double z_err, ReducedResult result);

}  // namespace t800emu::kernels::inmos_library
