// RealIDiv (forall/ridiv.occ V1.2, lines 40-81), transliterated as IEEE64QUOTREM is
// (ieee64_quotrem.cpp): each occam line the instructions occ21 emits for it (occ21-asm of
// ridiv.occ shows the same sequence), the branch the words take.
#include "occam_kernels/maths/real_idiv.hpp"

#include <stdexcept>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels::inmos_library {

using t800::Instr;
using t800::Workspace;

// Guard, Xfrac[hi], Xfrac[lo] := RealIDiv (Guard, Xfrac[hi], Xfrac[lo], Yfrac): one 32-bit
// quotient digit of the 96-by-64-bit division, from an estimate by LONGDIV on the top words,
// corrected by adding the divisor back while the remainder is negative (ridiv.occ:40-81).
Division real_idiv(Workspace& ws, Word hi, Word lo, Word guard, Two y) {
  // The caller: ldlp Yfrac; stl 0 (the fourth parameter); ldl Xfrac[lo]; ldl Xfrac[hi]; ldl Guard.
  seq(ws, {Instr::ldlp, Instr::stl, Instr::ldl, Instr::ldl, Instr::ldl});
  ws.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(ws, "RealIDiv");
  ws.op(Instr::ajw, -8);  // Quot, Rem.Hi, Rem.Lo, Carry, Borrow, W[3]
  Division d{};
  // IF Yfrac[hi] = Hi
  seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::diff, Instr::eqc});
  const bool top = y.first == hi;
  ws.cj(!top);
  if (top) {
    ws.op(Instr::ldc, -1);  // Quot := (~0)
    seq(ws, {Instr::stl, Instr::j});
    d.quot = ~Word{0};
  } else {
    // TRUE: Quot, Carry := LONGDIV (Hi, Lo, Yfrac[hi])
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldnl, Instr::ldiv, Instr::stl, Instr::stl, Instr::j});
    if (hi > y.first) throw std::logic_error("RealIDiv: LONGDIV would overflow (Hi > Yfrac[hi])");
    d.quot = static_cast<Word>(join(hi, lo) / y.first);
  }
  // IF Quot <> 0
  ws.op(Instr::ldl);
  ws.cj(d.quot == 0);
  if (d.quot != 0) {
    // W[1], W[0] := LONGPROD (Quot, Yfrac[lo], 0); W[2], W[1] := LONGPROD (Quot, Yfrac[hi], W[1])
    ws.op(Instr::ldc, 0);
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::lmul, Instr::stl, Instr::stl});
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldnl, Instr::ldl, Instr::lmul, Instr::stl, Instr::stl});
    const Two w10 = long_prod(d.quot, y.second, 0);
    const Two w21 = long_prod(d.quot, y.first, w10.first);
    // Carry, Rem.Lo := LONGDIFF (Guard, W[0], 0); Carry, Rem.Hi := LONGDIFF (Lo, W[1], Carry);
    // Carry, Borrow := LONGDIFF (Hi, W[2], Carry)
    ws.op(Instr::ldc, 0);
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
    seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
    Two c = long_diff(guard, w10.second, 0);
    d.rem_lo = c.second;
    c = long_diff(lo, w21.second, c.first);
    d.rem_hi = c.second;
    c = long_diff(hi, w21.first, c.first);
    Word borrow = c.second;
    // WHILE (Borrow /\ (MOSTNEG INT)) <> 0 -- too big, add back
    for (;;) {
      seq(ws, {Instr::ldl, Instr::mint, Instr::and_});
      const bool again = (borrow & kSign) != 0;
      ws.cj(!again);
      if (!again) break;
      // Quot := Quot MINUS 1; three LONGSUMs; j back to the test
      ws.op(Instr::ldl);
      ws.op(Instr::ldc, 1);
      seq(ws, {Instr::diff, Instr::stl});
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::lsum, Instr::stl, Instr::stl});
      seq(ws, {Instr::ldl, Instr::ldl, Instr::ldnl, Instr::ldl, Instr::lsum, Instr::stl, Instr::stl});
      seq(ws, {Instr::ldl});
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::ldl, Instr::lsum, Instr::stl, Instr::stl, Instr::j});
      d.quot -= 1;
      c = long_sum(d.rem_lo, y.second, 0);
      d.rem_lo = c.second;
      c = long_sum(d.rem_hi, y.first, c.first);
      d.rem_hi = c.second;
      borrow = long_sum(borrow, 0, c.first).second;
    }
    ws.op(Instr::j);
  } else {
    // TRUE: Rem.Hi := Lo; Rem.Lo := Guard
    seq(ws, {Instr::ldl, Instr::stl, Instr::ldl, Instr::stl, Instr::j});
    d.rem_hi = lo;
    d.rem_lo = guard;
  }
  // RESULT Quot, Rem.Hi, Rem.Lo (in A, B, C); the caller stores them
  seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl});
  ws.op(Instr::ajw, 8);
  ws.op(Instr::ret);
  seq(ws, {Instr::stl, Instr::stl, Instr::stl});
  return d;
}

}  // namespace t800emu::kernels::inmos_library
