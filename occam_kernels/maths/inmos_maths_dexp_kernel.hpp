#pragma once
// The lines DEXP's general case (maths/dexpfl.occ:54-72) and dhyperfl.occ's guard-less Dexp
// (lines 43-52) share: DARGUMENT.REDUCE by DLn2, a 2/3-term rational form, DSCALEB by N + 1
// (Cody & Waite ch. 6). inmos_maths_dexp_dlog.cpp.
#include "emulator/t800/costed.hpp"

namespace t800emu::kernels {

// ok, N, XWork := DARGUMENT.REDUCE (X, DLn2, DLn2.err); Z := XWork * XWork; GPZ := ...;
// the DSCALEB (...) that RWork is assigned, on the FPU stack. X a VAL REAL64 parameter of `ws`
// (by reference) with |X| <= 745.5 (the callers' guards: the reduction is always accurate).
t800::Fp<double> dexp_reduced(t800::Workspace& ws, t800::Real64& xwork, t800::Int32& n, t800::Int32& ok, t800::Real64& z,
                              t800::Real64& gpz, double x);

}  // namespace t800emu::kernels
