#pragma once
// The predefined routines the T800 compiler expands inline, run and charged the instructions
// occ21 emits for them (occ21-asm on one-routine programs; docs/cost-model.md, "Predefined
// routines compiled inline"): the double-length integer routines (LONGADD ... FRACMUL, the
// occam 2 Reference Manual's appendix K) and the REAL ones the FPU does in an instruction or
// a few (MULBY2, DIVBY2, FPINT, ISNAN, NOTFINITE, ORDERED, MINUSX and their D twins).
#include <string_view>
#include <vector>

#include "emulator/occam2run/expression.hpp"

namespace t800emu::occam2run {

// True for the routines this file runs.
bool is_intrinsic(std::string_view name);
// A single INT result (LONGADD, LONGSUB, the shifts and rotations of one word, FRACMUL): its
// code is the Word's load, charged by the user; a run-time error is the Word's error.
t800::Word intrinsic_word(Ctx& cx, Activation& a, const occam2::Expr& call);
// ISNAN, NOTFINITE, ORDERED and their D twins.
t800::Cond intrinsic_cond(Ctx& cx, Activation& a, const occam2::Expr& call);
// MULBY2, DIVBY2, FPINT, MINUSX and their D twins.
template <class F>
t800::Operand<F> intrinsic_real(Ctx& cx, Activation& a, const occam2::Expr& call);
// targets := call of a routine with several results (LONGSUM, LONGDIFF, LONGPROD, LONGDIV,
// SHIFTRIGHT, SHIFTLEFT, NORMALISE): the code, the results left in A, B (and C), each stored.
void intrinsic_assign(Ctx& cx, Activation& a, const occam2::Expr& call, const std::vector<occam2::ExprPtr>& targets);

}  // namespace t800emu::occam2run
