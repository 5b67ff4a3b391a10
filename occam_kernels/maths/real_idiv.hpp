#pragma once
// RealIDiv (KRoC modules/inmoslibs/libsrc/forall/ridiv.occ V1.2, lines 40-81): one 32-bit
// quotient digit of a 96-by-64-bit division, called by IEEE64QUOTREM (ieee64_quotrem.cpp) and
// REAL64OP's division (real64_op.cpp), both with the same calling sequence.
#include "emulator/t800/workspace.hpp"
#include "occam_kernels/maths/integer_words.hpp"

namespace t800emu::kernels::inmos_library {

struct Division {
  Word quot, rem_hi, rem_lo;
};

// a, b, c := RealIDiv (Hi, Lo, Guard, Yfrac): charged from the caller's parameter loads
// (ldlp Yfrac; stl 0; ldl Guard; ldl Lo; ldl Hi) to its three stl of the results, along the
// branch the words take. Yfrac = {hi, lo}, Hi <= Yfrac[hi] (LONGDIV's precondition; throws
// std::logic_error otherwise).
Division real_idiv(t800::Workspace& ws, Word hi, Word lo, Word guard, Two y);

}  // namespace t800emu::kernels::inmos_library
