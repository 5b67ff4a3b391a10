#pragma once
// IEEE32OP's instruction paths, from occ21-asm's listing of forall/ie32op.occ, for the tests
// that sum a path of IEEE32OP or of a routine calling REAL32OP by hand.
#include <cstdint>
#include <vector>

#include "test_support.hpp"

namespace ieee32_op_paths {

using costs_test::cyc;
using costs_test::kPrefix;
using t800emu::t800::Instr;

struct Step {
  Instr op;
  int prefixes;        // pfix/nfix bytes of the operand, counted by hand
  std::uint64_t extra = 0;  // the operand-dependent cycles (lshl/lshr n, shr n, norm n places)
};
using Path = std::vector<Step>;
inline std::uint64_t sum(const Path& p) {
  std::uint64_t s = 0;
  for (const Step& st : p) s += cyc(st.op) + static_cast<std::uint64_t>(st.prefixes) * kPrefix + st.extra;
  return s;
}
inline Path operator+(Path a, const Path& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// From occ21-asm's listing of ie32op.occ. Every slot is below 16; ldc 255/128/127/32 need one
// pfix, ajw -12 and ldc L0 - L2 (-30) one nfix, the call two pfix (offset #400).
inline const Path kEntry = {{Instr::call, 2}, {Instr::ajw, 1}, {Instr::ldc, 1}, {Instr::ldpi, 0}, {Instr::stl, 0}};
// lines 79-83, Op and RoundMode in range: three tests fall through (cj not taken), the last
// jumps over CAUSEERROR
inline const Path kRangeCheck = {
    {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::gt, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::gt, 0}, {Instr::cj_taken, 0}};
// lines 87-99, Op <> Sub: Y := Yp; both operands unpacked; Carry, Error := 0
inline const Path kUnpackOne = {{Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::ldc, 0},
                         {Instr::lshl_base, 0, 8}, {Instr::stl, 0}, {Instr::stl, 0},
                         {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::shr_base, 0, 1}, {Instr::stl, 0}};
inline const Path kUnpack = Path{{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},
                          {Instr::ldl, 0}, {Instr::stl, 0}, {Instr::j, 0}} +
                     kUnpackOne + kUnpackOne +
                     Path{{Instr::ldc, 0}, {Instr::stl, 0}, {Instr::ldc, 0}, {Instr::stl, 0}};
// lines 100-110, both normal: the two exponents <> RealExp, <> 0; Carry := 1, leading bits set;
// j L11; L11: j L9
inline const Path kBothNormal = {
    {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldl, 0}, {Instr::cj_not_taken, 0}, {Instr::ldl, 0}, {Instr::cj_not_taken, 0},
    {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::mint, 0}, {Instr::ldl, 0}, {Instr::or_, 0}, {Instr::stl, 0},
    {Instr::mint, 0}, {Instr::ldl, 0}, {Instr::or_, 0}, {Instr::stl, 0}, {Instr::j, 0}, {Instr::j, 0}};
// lines 233-241: Carry <> 0; then Op < Mul (ldc 2; ldl Op; gt; cj)
inline const Path kEvaluate = {{Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0}, {Instr::ldc, 0}, {Instr::ldl, 0},
                        {Instr::gt, 0}};
// lines 383-386: in range; Places := Xfrac /\ RealExp; pack (lshr 9); RoundMode = RN
inline const Path kPack = {{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::cj_not_taken, 0},
                    {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::stl, 0},
                    {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::dup, 0}, {Instr::bsub, 0}, {Instr::ldc, 0},
                    {Instr::lshr_base, 0, 9}, {Instr::stl, 0}, {Instr::stl, 0},
                    {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_not_taken, 0}};
// lines 408-409 and the return: Error := (Xfrac = RealInf); Result := Ans \/ Xfrac; j L88;
// L88: j L56; RESULT Error, Result: ldl; ldl; ajw 12; ret
inline const Path kFinish = {{Instr::ldl, 0}, {Instr::ldnl, 0}, {Instr::ldl, 0}, {Instr::diff, 0}, {Instr::eqc, 0},
                      {Instr::stl, 0}, {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::or_, 0}, {Instr::stl, 0},
                      {Instr::j, 0}, {Instr::j, 0},
                      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::ajw, 0}, {Instr::ret, 0}};

// Div of two normal numbers whose fractions need no normalising (1.0 / 3.0, 1.0 / 5.0): the
// quotient LONGDIV leaves a remainder (Guard := 1), needs one place of NORMALISE, and rounds up
// on its round bit and sticky bits.
inline Path divide_round_up_path() {
  const Path div = {
      {Instr::cj_taken, 0},                                                       // not Op < Mul
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::xor_, 0}, {Instr::mint, 0}, {Instr::and_, 0},
      {Instr::stl, 0},                                                            // Ans := sign
      {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},                     // Op = Mul: no
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::norm_base, 0, 0},
      {Instr::stl, 0}, {Instr::stl, 0}, {Instr::stl, 0},                          // NORMALISE (Yfrac, 0): 0 places
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::sub, 0}, {Instr::stl, 0},         // Yexp := Yexp - Places
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::norm_base, 0, 0},
      {Instr::stl, 0}, {Instr::stl, 0}, {Instr::stl, 0},                          // NORMALISE (Xfrac, 0)
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::shr_base, 0, 1}, {Instr::ldc, 0}, {Instr::ldl, 0},
      {Instr::ldiv, 0}, {Instr::stl, 0}, {Instr::stl, 0},                         // LONGDIV (Xfrac >> 1, 0, Yfrac)
      {Instr::ldl, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},                     // Carry = 0: no (remainder 2^30)
      {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j, 0},                            // Guard := 1
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::sub, 0}, {Instr::ldc, 1}, {Instr::ldl, 0},
      {Instr::sub, 0}, {Instr::add, 0}, {Instr::stl, 0}, {Instr::j, 0},           // Xexp := ... (126)
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::norm_base, 0, 1},
      {Instr::stl, 0}, {Instr::stl, 0}, {Instr::stl, 0},                          // NORMALISE: 1 place
      {Instr::ldl, 0}, {Instr::ldl, 0}, {Instr::sub, 0}, {Instr::stl, 0},         // Xexp := 125
      {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::gt, 0}, {Instr::cj_not_taken, 0}, // Xexp >= RealExp: no
      {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::gt, 0}, {Instr::eqc, 0}, {Instr::cj_taken, 0},  // Xexp > 0
      {Instr::j, 0}};                                                             // L85: j L58
  const Path round = {{Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::cj_not_taken, 0},  // round bit set
                      {Instr::ldc, 1}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::ldl, 0}, {Instr::or_, 0},
                      {Instr::ldc, 0}, {Instr::ldl, 0}, {Instr::and_, 0}, {Instr::or_, 0},
                      {Instr::cj_not_taken, 0},                                                       // sticky: up
                      {Instr::ldl, 0}, {Instr::adc, 0}, {Instr::stl, 0}, {Instr::j, 0},               // Xfrac + 1
                      {Instr::j, 0}};                                                                 // L92: j L90
  return kEntry + kRangeCheck + kUnpack + kBothNormal + kEvaluate + div + kPack + round + kFinish;
}

// REAL32OP around IEEE32OP once its caller has loaded X, Op, Y: call (two pfix); ajw -3 (nfix);
// ldl Y; stl 0; ldl Op; ldc RN; ldl X; then after IEEE32OP: stl dummy; stl answer; ldlp
// answer; fpldnlsn; ajw 3; ret (occ21-asm on r32op.occ).
inline const Path kReal32OpBefore = {{Instr::call, 2}, {Instr::ajw, 1}, {Instr::ldl, 0}, {Instr::stl, 0},
                              {Instr::ldl, 0}, {Instr::ldc, 0}, {Instr::ldl, 0}};
inline const Path kReal32OpAfter = {{Instr::stl, 0}, {Instr::stl, 0}, {Instr::ldlp, 0}, {Instr::fpldnlsn, 0},
                             {Instr::ajw, 0}, {Instr::ret, 0}};

}  // namespace ieee32_op_paths
