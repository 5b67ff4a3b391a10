// REAL64OP (forall/r64op.occ V1.3, lines 35-547) and RealIMul (forall/rimul.occ V1.2, lines
// 31-58), transliterated line by line. Each occam line charges the instructions occ21 emits for
// it: `/work/shared/tools/occ21-asm` of r64op.occ's 32-bit part (with stubs for RealIMul and
// RealIDiv, `VAL hi IS 1: VAL lo IS 0:` for endian.inc) and of rimul.occ, read, not copied. What
// it shows, and this follows: the workspace is 17 words (Xfrac 1-2, Ans 3-4, Xexp 5, Guard 6,
// Yfrac 7-8, Places 9, Carry 10, Y 11-12, Yexp 13, the constant table's address 14, Result
// 15-16), so the parameters X, Op, Yp are slots 18-20 (one pfix each); the large constants
// (DRealInf and the NaNs' high words) are words of a constant table addressed at entry
// (ldc; ldpi; stl 14) and loaded as `ldl 14; ldnl k`; an IF's guard that is false is `cj` past
// its branch, a branch that runs ends in `j`, a `TRUE SKIP` branch emits nothing and a `SKIP`
// first branch is the test inverted (`eqc 0`); `Ans := X` is `ldc 8; move`; a shift by a
// variable count is `lshl`/`lshr` (n + 3 cycles, t800-timing.md §2b), `shr` after a `csub0`
// range check of its count; `NORMALISE` is `norm`.
#include "occam_kernels/maths/real64_op.hpp"

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/integer_words.hpp"
#include "occam_kernels/maths/real_idiv.hpp"

namespace t800emu::kernels::inmos_library {

namespace {

using t800::Instr;
using t800::Workspace;
using enum t800::Instr;

// realvals.inc and nan32.inc (forall/, the 32-bit values).
constexpr Word kDRealShift = 11;
constexpr Word kDRealExp = 0x7FF;
constexpr std::int32_t kDRealXcess = 1023;
constexpr Word kDRealRBit = 0x400;
constexpr Word kDRealInf = 0x7FF0'0000u;
constexpr Word kZeroZeroDivNaNHi = 0x7FF8'0000u;
constexpr Word kInfInfDivNaNHi = 0x7FF4'0000u;
constexpr Word kZeroInfMulNaNHi = 0x7FF2'0000u;
constexpr Word kAddSubInfInfNaNHi = 0x7FF1'0000u;
// The constant table's words (ldl 14; ldnl k), in the order occ21 lays them out.
constexpr std::int64_t kInfWord = 0, kZeroInfMulWord = 1, kAddSubInfInfWord = 2, kInfInfDivWord = 3,
                       kZeroZeroDivWord = 4;
// ldc L4 - L6: the table (5 words) lies before the routine's first instructions (ajw -17, 2
// bytes; the ldc, 2; ldpi, 2): one nfix.
constexpr std::int64_t kConstantTableOffset = -26;

// Workspace slots (occ21's allocation, above).
constexpr std::int64_t kXfracLo = 1, kXfracHi = 2, kAnsLo = 3, kAnsHi = 4, kXexp = 5, kGuard = 6, kYfracLo = 7,
                       kYfracHi = 8, kPlaces = 9, kCarry = 10, kYLo = 11, kYHi = 12, kYexp = 13, kConstPtr = 14,
                       kResult = 15, kResultHi = 16, kX = 18, kOp = 19, kYp = 20;
constexpr std::int64_t kFrameWords = 17;

struct I {
  Instr instr;
  std::int64_t operand = 0;
};
void code(Workspace& ws, std::initializer_list<I> instrs) {
  for (const I& i : instrs) ws.op(i.instr, i.operand);
}
void lshr(Workspace& ws, Word places) { ws.op_plus(lshr_base, t800::long_shift_extra(places)); }
void lshl(Workspace& ws, Word places) { ws.op_plus(lshl_base, t800::long_shift_extra(places)); }
// norm of hi:lo: n + 5 cycles for n places, 3 for a zero operand (§2b). Returns the places.
Word norm(Workspace& ws, Word hi, Word lo) {
  const std::uint64_t v = join(hi, lo);
  if (v == 0) {
    ws.op(norm_zero);
    return 64;
  }
  const auto places = static_cast<Word>(std::countl_zero(v));
  ws.op_plus(norm_base, t800::norm_extra(places));
  return places;
}
// Ans := X / Ans := Y: the source's address, ldlp Ans; ldc 8; move (2 words, §2b).
void move_two_words(Workspace& ws) {
  code(ws, {{ldlp, kAnsLo}, {ldc, 8}});
  ws.charge(t800::Cost::of(move_base) + t800::Cost::copy(2));
}
// ((Xexp \/ Xfrac [hi]) \/ Xfrac [lo]) = 0, and Y's: before a cj.
void test_zero(Workspace& ws, std::int64_t exp, std::int64_t hi, std::int64_t lo) {
  code(ws, {{ldl, exp}, {ldl, hi}, {or_}, {ldl, lo}, {or_}, {eqc, 0}});
}
// (X [hi] >< Y [hi]) /\ Sign
void sign_of_product(Workspace& ws) { code(ws, {{ldl, kX}, {ldnl, 1}, {ldl, kYHi}, {xor_}, {mint}, {and_}}); }
// Ans [hi] := ((X [hi] >< Y [hi]) /\ Sign) \/ DRealInf
void signed_infinity(Workspace& ws) {
  sign_of_product(ws);
  code(ws, {{ldl, kConstPtr}, {ldnl, kInfWord}, {or_}, {stl, kAnsHi}, {j}});
}
// Op < Mul: ldc 2; ldl Op; gt before a cj.
void test_add_or_sub(Workspace& ws) { code(ws, {{ldc, 2}, {ldl, kOp}, {gt}}); }

struct Product {
  Word hi, lo, guard;
};

// Xfrac[hi], Xfrac[lo], Guard := RealIMul (Xfrac, Yfrac): ldlp Yfrac; ldlp Xfrac; the call;
// rimul.occ:43-55 (ajw -8: Carry 0, Guard 1, R.lo 2, R.hi 3, D 4-7; X, Y slots 9, 10); three stl.
Product real_imul(Workspace& ws, Two x, Two y) {
  code(ws, {{ldlp, kYfracLo}, {ldlp, kXfracLo}, {call, kLibraryCallOffset}});
  const t800::CodeOnce once(ws, "RealIMul");
  code(ws, {{ajw, -8}});
  // Carry, D[0] := LONGPROD (X[lo], Y[lo], 0); Carry, D[1] := LONGPROD (X[lo], Y[hi], Carry)
  code(ws, {{ldc, 0}, {ldl, 10}, {ldnl, 0}, {ldl, 9}, {ldnl, 0}, {lmul}, {stl, 4}, {stl, 0}});
  code(ws, {{ldl, 0}, {ldl, 10}, {ldnl, 1}, {ldl, 9}, {ldnl, 0}, {lmul}, {stl, 5}, {stl, 0}});
  // D[3], D[2] := LONGPROD (X[hi], Y[lo], 0); R.hi, R.lo := LONGPROD (X[hi], Y[hi], Carry)
  code(ws, {{ldc, 0}, {ldl, 10}, {ldnl, 0}, {ldl, 9}, {ldnl, 1}, {lmul}, {stl, 6}, {stl, 7}});
  code(ws, {{ldl, 0}, {ldl, 10}, {ldnl, 1}, {ldl, 9}, {ldnl, 1}, {lmul}, {stl, 2}, {stl, 3}});
  Two c = long_prod(x.second, y.second, 0);
  const Word d0 = c.second;
  c = long_prod(x.second, y.first, c.first);
  const Word d1 = c.second;
  const Two d32 = long_prod(x.first, y.second, 0);
  Two r = long_prod(x.first, y.first, c.first);
  // Carry, Guard := LONGSUM (D[2], D[1], 0); Carry, R.lo := LONGSUM (R.lo, D[3], Carry);
  // Carry, R.hi := LONGSUM (R.hi, 0, Carry)
  code(ws, {{ldc, 0}, {ldl, 5}, {ldl, 6}, {lsum}, {stl, 1}, {stl, 0}});
  code(ws, {{ldl, 0}, {ldl, 7}, {ldl, 2}, {lsum}, {stl, 2}, {stl, 0}});
  code(ws, {{ldl, 0}, {ldc, 0}, {ldl, 3}, {lsum}, {stl, 3}, {stl, 0}});
  c = long_sum(d32.second, d1, 0);
  Product p{0, 0, c.second};
  c = long_sum(r.second, d32.first, c.first);
  p.lo = c.second;
  p.hi = long_sum(r.first, 0, c.first).second;
  // IF D[0] = 0 SKIP; TRUE Guard := Guard \/ 1 (the sticky bit)
  code(ws, {{ldl, 4}});
  ws.cj(d0 == 0);
  if (d0 != 0) {
    code(ws, {{ldc, 1}, {ldl, 1}, {or_}, {stl, 1}, {j}});
    p.guard |= 1;
  }
  // RESULT R.hi, R.lo, Guard
  code(ws, {{ldl, 1}, {ldl, 2}, {ldl, 3}, {ajw, 8}, {ret}});
  code(ws, {{stl, kXfracHi}, {stl, kXfracLo}, {stl, kGuard}});
  return p;
}

}  // namespace

t800::Fp<double> real64_op(Workspace& ws, double x_value, Real64Op operation, double y_value) {
  const auto op = static_cast<std::int32_t>(operation);
  const Two X = split(std::bit_cast<std::uint64_t>(x_value));   // VAL [2]INT X RETYPES X: [hi] first
  const Two Yp = split(std::bit_cast<std::uint64_t>(y_value));
  ws.op(call, kLibraryCallOffset);
  const t800::CodeOnce once(ws, "REAL64OP");
  code(ws, {{ajw, -kFrameWords}, {ldc, kConstantTableOffset}, {ldpi}, {stl, kConstPtr}});

  // IF (Op < 0) OR (3 < Op): CAUSEERROR ()  TRUE SKIP
  code(ws, {{ldc, 0}, {ldl, kOp}, {gt}, {eqc, 0}});
  ws.cj(op < 0);
  if (op >= 0) {
    code(ws, {{ldl, kOp}, {ldc, 3}, {gt}});
    ws.cj(op <= 3);
  }
  if (op < 0 || op > 3) throw std::logic_error("REAL64OP: Op out of range (CAUSEERROR)");

  // IF Op = Sub: Y [hi] := Yp [hi] >< Sign  TRUE Y [hi] := Yp [hi]
  code(ws, {{ldl, kOp}, {eqc, 1}});
  ws.cj(op != 1);
  Two Y = Yp;
  if (op == 1) {
    code(ws, {{mint}, {ldl, kYp}, {ldnl, 1}, {xor_}, {stl, kYHi}, {j}});
    Y.first ^= kSign;
  } else {
    code(ws, {{ldl, kYp}, {ldnl, 1}, {stl, kYHi}, {j}});
  }
  code(ws, {{ldl, kYp}, {ldnl, 0}, {stl, kYLo}});  // Y [lo] := Yp [lo]
  // Xfrac := SHIFTLEFT (X [hi], X [lo], DRealShift); Yfrac := SHIFTLEFT (Y [hi], Yp [lo], DRealShift)
  code(ws, {{ldl, kX}, {ldnl, 1}, {ldl, kX}, {ldnl, 0}, {ldc, kDRealShift}});
  lshl(ws, kDRealShift);
  code(ws, {{stl, kXfracLo}, {stl, kXfracHi}});
  code(ws, {{ldl, kYHi}, {ldl, kYp}, {ldnl, 0}, {ldc, kDRealShift}});
  lshl(ws, kDRealShift);
  code(ws, {{stl, kYfracLo}, {stl, kYfracHi}});
  Two xf = shift_left(X.first, X.second, kDRealShift), yf = shift_left(Y.first, Yp.second, kDRealShift);
  // Xexp := (X [hi] >> DRealExpSh) /\ DRealExp; Yexp likewise (shr 20: 22 cycles)
  code(ws, {{ldl, kX}, {ldnl, 1}, {ldc, 20}});
  ws.op_plus(shr_base, 20);
  code(ws, {{ldc, kDRealExp}, {and_}, {stl, kXexp}});
  code(ws, {{ldl, kYHi}, {ldc, 20}});
  ws.op_plus(shr_base, 20);
  code(ws, {{ldc, kDRealExp}, {and_}, {stl, kYexp}});
  auto xexp = static_cast<std::int32_t>((X.first >> 20) & kDRealExp);
  auto yexp = static_cast<std::int32_t>((Y.first >> 20) & kDRealExp);
  constexpr auto kInfExp = static_cast<std::int32_t>(kDRealExp);
  // Ans [lo] := 0; Carry := 0
  code(ws, {{ldc, 0}, {stl, kAnsLo}, {ldc, 0}, {stl, kCarry}});
  Two ans{0, 0};
  Word carry = 0, guard = 0;
  std::int32_t places = 0;
  const bool x_zero = xexp == 0 && xf.first == 0 && xf.second == 0;
  const bool y_zero = yexp == 0 && yf.first == 0 && yf.second == 0;

  // IF (Xexp <> DRealExp) AND (Yexp <> DRealExp)
  code(ws, {{ldc, kDRealExp}, {ldl, kXexp}, {diff}});
  ws.cj(xexp == kInfExp);
  if (xexp != kInfExp) {
    code(ws, {{ldc, kDRealExp}, {ldl, kYexp}, {diff}});
    ws.cj(yexp == kInfExp);
  }
  if (xexp != kInfExp && yexp != kInfExp) {
    // zeros or real nos: IF (Xexp <> 0) AND (Yexp <> 0)
    code(ws, {{ldl, kXexp}});
    ws.cj(xexp == 0);
    if (xexp != 0) {
      code(ws, {{ldl, kYexp}});
      ws.cj(yexp == 0);
    }
    if (xexp != 0 && yexp != 0) {
      // both normal: Carry := 1; Xfrac [hi] := Xfrac [hi] \/ Sign; Yfrac [hi] := Yfrac [hi] \/ Sign
      code(ws, {{ldc, 1}, {stl, kCarry}, {mint}, {ldl, kXfracHi}, {or_}, {stl, kXfracHi},
                {mint}, {ldl, kYfracHi}, {or_}, {stl, kYfracHi}, {j}});
      carry = 1;
      xf.first |= kSign;
      yf.first |= kSign;
    } else {
      test_zero(ws, kXexp, kXfracHi, kXfracLo);  // ((Xexp \/ Xfrac [hi]) \/ Xfrac [lo]) = 0
      ws.cj(!x_zero);
      if (x_zero) {
        test_zero(ws, kYexp, kYfracHi, kYfracLo);  // both zero?
        ws.cj(!y_zero);
        if (y_zero) {
          test_add_or_sub(ws);  // IF Op < Mul
          ws.cj(op >= 2);
          if (op < 2) {
            // Ans [lo] := 0; Ans [hi] := X [hi] /\ Y [hi]
            code(ws, {{ldc, 0}, {stl, kAnsLo}, {ldl, kX}, {ldnl, 1}, {ldl, kYHi}, {and_}, {stl, kAnsHi}, {j}});
            ans = {X.first & Y.first, 0};
          } else {
            code(ws, {{ldl, kOp}, {eqc, 2}});  // Op = Mul
            ws.cj(op != 2);
            if (op == 2) {
              // Ans [hi] := X [hi] >< Y [hi] (signed zero)
              code(ws, {{ldl, kX}, {ldnl, 1}, {ldl, kYHi}, {xor_}, {stl, kAnsHi}, {j}});
              ans.first = X.first ^ Y.first;
            } else {
              // div: Ans [hi] := ZeroZeroDivNaN.hi; Ans [lo] := 0
              code(ws, {{ldl, kConstPtr}, {ldnl, kZeroZeroDivWord}, {stl, kAnsHi}, {ldc, 0}, {stl, kAnsLo}, {j}});
              ans = {kZeroZeroDivNaNHi, 0};
            }
          }
          code(ws, {{j}});
        } else {
          test_add_or_sub(ws);  // Op < Mul: the result is Y
          ws.cj(op >= 2);
          if (op < 2) {
            code(ws, {{ldl, kYHi}, {stl, kAnsHi}, {ldl, kYLo}, {stl, kAnsLo}, {j}});
            ans = Y;
          } else {
            // mul or div: Ans [hi] := (X [hi] >< Y [hi]) /\ Sign (zero)
            sign_of_product(ws);
            code(ws, {{stl, kAnsHi}, {j}});
            ans.first = (X.first ^ Y.first) & kSign;
          }
        }
        code(ws, {{j}});
      } else {
        test_zero(ws, kYexp, kYfracHi, kYfracLo);  // Y is zero?
        ws.cj(!y_zero);
        if (y_zero) {
          test_add_or_sub(ws);
          ws.cj(op >= 2);
          if (op < 2) {
            // Ans := X (word by word)
            code(ws, {{ldl, kX}, {ldnl, 1}, {stl, kAnsHi}, {ldl, kX}, {ldnl, 0}, {stl, kAnsLo}, {j}});
            ans = X;
          } else {
            code(ws, {{ldl, kOp}, {eqc, 2}});
            ws.cj(op != 2);
            if (op == 2) {
              sign_of_product(ws);  // zero
              code(ws, {{stl, kAnsHi}, {j}});
              ans.first = (X.first ^ Y.first) & kSign;
            } else {
              signed_infinity(ws);  // div by zero
              ans.first = ((X.first ^ Y.first) & kSign) | kDRealInf;
            }
          }
          code(ws, {{j}});
        } else {
          // one or both denormalised: Carry := 1; the implicit MSB, or for Mul/Div normalise
          code(ws, {{ldc, 1}, {stl, kCarry}});
          carry = 1;
          const auto unpack = [&](std::int32_t& exp, Two& frac, std::int64_t exp_slot, std::int64_t hi_slot,
                                  std::int64_t lo_slot) {
            code(ws, {{ldl, exp_slot}});  // IF Xexp <> 0
            ws.cj(exp == 0);
            if (exp != 0) {
              code(ws, {{mint}, {ldl, hi_slot}, {or_}, {stl, hi_slot}, {j}});
              frac.first |= kSign;
              return;
            }
            code(ws, {{ldl, kOp}, {ldc, 1}, {gt}});  // IF Op > Sub
            ws.cj(op <= 1);
            if (op > 1) {
              // Places, Xfrac [hi], Xfrac [lo] := NORMALISE (...); Xexp := 1 - Places
              code(ws, {{ldl, hi_slot}, {ldl, lo_slot}});
              const Word shifted = norm(ws, frac.first, frac.second);
              code(ws, {{stl, lo_slot}, {stl, hi_slot}, {stl, kPlaces}, {ldc, 1}, {ldl, kPlaces}, {sub},
                        {stl, exp_slot}, {j}});
              frac = shift_left(frac.first, frac.second, shifted);
              places = static_cast<std::int32_t>(shifted);
              exp = 1 - places;
            } else {
              code(ws, {{ldc, 1}, {stl, exp_slot}, {j}});  // Xexp := 1
              exp = 1;
            }
            code(ws, {{j}});
          };
          unpack(xexp, xf, kXexp, kXfracHi, kXfracLo);
          unpack(yexp, yf, kYexp, kYfracHi, kYfracLo);
          code(ws, {{j}});
        }
      }
    }
    code(ws, {{j}});
  } else {
    // one or other inf/NaN: clear the top bits
    code(ws, {{mint}, {not_}, {ldl, kXfracHi}, {and_}, {stl, kXfracHi}, {mint}, {not_}, {ldl, kYfracHi}, {and_},
              {stl, kYfracHi}});
    xf.first &= ~kSign;
    yf.first &= ~kSign;
    const bool x_nan = (xf.first | xf.second) != 0, y_nan = (yf.first | yf.second) != 0;
    // IF (Xexp = DRealExp) AND (Yexp = DRealExp)
    code(ws, {{ldl, kXexp}, {eqc, kDRealExp}});
    ws.cj(xexp != kInfExp);
    if (xexp == kInfExp) {
      code(ws, {{ldl, kYexp}, {eqc, kDRealExp}});
      ws.cj(yexp != kInfExp);
    }
    if (xexp == kInfExp && yexp == kInfExp) {
      // both inf/NaN: IF (((Xfrac [hi] \/ Xfrac [lo]) \/ Yfrac [hi]) \/ Yfrac [lo]) <> 0
      code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}, {or_}, {ldl, kYfracHi}, {or_}, {ldl, kYfracLo}, {or_}});
      ws.cj(!x_nan && !y_nan);
      if (x_nan || y_nan) {
        // Guard, Places := LONGDIFF (Xfrac[lo], Yfrac[lo], 0); ... (Xfrac[hi], Yfrac[hi], Guard)
        code(ws, {{ldc, 0}, {ldl, kXfracLo}, {ldl, kYfracLo}, {ldiff}, {stl, kPlaces}, {stl, kGuard}});
        code(ws, {{ldl, kGuard}, {ldl, kXfracHi}, {ldl, kYfracHi}, {ldiff}, {stl, kPlaces}, {stl, kGuard}});
        Two c = long_diff(xf.second, yf.second, 0);
        c = long_diff(xf.first, yf.first, c.first);
        places = static_cast<std::int32_t>(c.second);
        // IF Places < 0: Ans := Y  TRUE Ans := X
        code(ws, {{ldc, 0}, {ldl, kPlaces}, {gt}});
        ws.cj(places >= 0);
        if (places < 0) {
          code(ws, {{ldlp, kYLo}});
          move_two_words(ws);
          ans = Y;
        } else {
          code(ws, {{ldl, kX}});
          move_two_words(ws);
          ans = X;
        }
        code(ws, {{j}});
        // IF Op < Mul SKIP  TRUE Ans [hi] := (Ans [hi] /\ (~Sign)) \/ ((X [hi] >< Y [hi]) /\ Sign)
        code(ws, {{ldc, 2}, {ldl, kOp}, {gt}, {eqc, 0}});
        ws.cj(op < 2);
        if (op >= 2) {
          code(ws, {{mint}, {not_}, {ldl, kAnsHi}, {and_}});
          sign_of_product(ws);
          code(ws, {{or_}, {stl, kAnsHi}, {j}});
          ans.first = (ans.first & ~kSign) | ((X.first ^ Y.first) & kSign);
        }
        code(ws, {{j}});
      } else {
        // (Op < Mul) AND (((X [hi] >< Y [hi]) /\ Sign) = 0): add/sub the same infinity
        test_add_or_sub(ws);
        ws.cj(op >= 2);
        const bool same = ((X.first ^ Y.first) & kSign) == 0;
        if (op < 2) {
          sign_of_product(ws);
          code(ws, {{eqc, 0}});
          ws.cj(!same);
        }
        if (op < 2 && same) {
          code(ws, {{ldl, kX}, {ldnl, 1}, {stl, kAnsHi}, {j}});
          ans.first = X.first;
        } else {
          code(ws, {{ldl, kOp}, {eqc, 2}});  // Op = Mul
          ws.cj(op != 2);
          if (op == 2) {
            signed_infinity(ws);
            ans.first = ((X.first ^ Y.first) & kSign) | kDRealInf;
          } else {
            code(ws, {{ldl, kOp}, {eqc, 3}});  // IF Op = Div
            ws.cj(op != 3);
            if (op == 3) {
              code(ws, {{ldl, kConstPtr}, {ldnl, kInfInfDivWord}, {stl, kAnsHi}, {j}});
              ans.first = kInfInfDivNaNHi;
            } else {
              code(ws, {{ldl, kConstPtr}, {ldnl, kAddSubInfInfWord}, {stl, kAnsHi}, {j}});
              ans.first = kAddSubInfInfNaNHi;
            }
            code(ws, {{ldc, 0}, {stl, kAnsLo}, {j}});  // Ans [lo] := 0
            ans.second = 0;
          }
        }
      }
      code(ws, {{j}});
    } else {
      code(ws, {{ldl, kXexp}, {eqc, kDRealExp}});  // Xexp = DRealExp
      ws.cj(xexp != kInfExp);
      if (xexp == kInfExp) {
        // X is inf/NaN
        test_add_or_sub(ws);
        ws.cj(op >= 2);
        if (op < 2) {
          code(ws, {{ldl, kX}});  // Ans := X
          move_two_words(ws);
          code(ws, {{j}});
          ans = X;
        } else {
          code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}, {or_}});  // (Xfrac [hi] \/ Xfrac [lo]) <> 0: NaN
          ws.cj(!x_nan);
          if (x_nan) {
            // Ans [lo] := X [lo]; Ans [hi] := X [hi] >< (Y [hi] /\ Sign)
            code(ws, {{ldl, kX}, {ldnl, 0}, {stl, kAnsLo}, {mint}, {ldl, kYHi}, {and_}, {ldl, kX}, {ldnl, 1},
                      {xor_}, {stl, kAnsHi}, {j}});
            ans = {X.first ^ (Y.first & kSign), X.second};
          } else {
            code(ws, {{ldl, kOp}, {eqc, 2}});  // Op = Mul
            ws.cj(op != 2);
            if (op == 2) {
              test_zero(ws, kYexp, kYfracHi, kYfracLo);  // mul by zero
              ws.cj(!y_zero);
              if (y_zero) {
                code(ws, {{ldl, kConstPtr}, {ldnl, kZeroInfMulWord}, {stl, kAnsHi}, {ldc, 0}, {stl, kAnsLo}, {j}});
                ans = {kZeroInfMulNaNHi, 0};
              } else {
                signed_infinity(ws);
                ans.first = ((X.first ^ Y.first) & kSign) | kDRealInf;
              }
              code(ws, {{j}});
            } else {
              signed_infinity(ws);  // inf / finite
              ans.first = ((X.first ^ Y.first) & kSign) | kDRealInf;
            }
          }
        }
        code(ws, {{j}});
      } else {
        code(ws, {{ldl, kYfracHi}, {ldl, kYfracLo}, {or_}});  // (Yfrac [hi] \/ Yfrac [lo]) <> 0: Y is NaN
        ws.cj(!y_nan);
        if (y_nan) {
          test_add_or_sub(ws);
          ws.cj(op >= 2);
          if (op < 2) {
            code(ws, {{ldlp, kYLo}});  // Ans := Y
            move_two_words(ws);
            code(ws, {{j}});
            ans = Y;
          } else {
            // Ans [hi] := Y [hi] >< (X [hi] /\ Sign); Ans [lo] := Y [lo]
            code(ws, {{mint}, {ldl, kX}, {ldnl, 1}, {and_}, {ldl, kYHi}, {xor_}, {stl, kAnsHi}, {ldl, kYLo},
                      {stl, kAnsLo}, {j}});
            ans = {Y.first ^ (X.first & kSign), Y.second};
          }
          code(ws, {{j}});
        } else {
          // Y is inf
          test_add_or_sub(ws);
          ws.cj(op >= 2);
          if (op < 2) {
            code(ws, {{ldl, kYHi}, {stl, kAnsHi}, {ldl, kYLo}, {stl, kAnsLo}, {j}});
            ans = Y;
          } else {
            code(ws, {{ldl, kOp}, {eqc, 2}});
            ws.cj(op != 2);
            if (op == 2) {
              test_zero(ws, kXexp, kXfracHi, kXfracLo);  // mul by zero
              ws.cj(!x_zero);
              if (x_zero) {
                code(ws, {{ldl, kConstPtr}, {ldnl, kZeroInfMulWord}, {stl, kAnsHi}, {ldc, 0}, {stl, kAnsLo}, {j}});
                ans = {kZeroInfMulNaNHi, 0};
              } else {
                signed_infinity(ws);
                ans.first = ((X.first ^ Y.first) & kSign) | kDRealInf;
              }
              code(ws, {{j}});
            } else {
              sign_of_product(ws);  // finite / inf: zero
              code(ws, {{stl, kAnsHi}, {j}});
              ans.first = (X.first ^ Y.first) & kSign;
            }
          }
          code(ws, {{j}});
        }
      }
    }
    code(ws, {{j}});
  }

  // evaluate: IF Carry = 0 (the answer is set up)
  Two result{};
  code(ws, {{ldl, kCarry}, {eqc, 0}});
  ws.cj(carry != 0);
  if (carry == 0) {
    code(ws, {{ldl, kAnsHi}, {stl, kResultHi}, {ldl, kAnsLo}, {stl, kResult}, {j}});
    result = ans;
  } else {
    test_add_or_sub(ws);  // IF Op < Mul
    ws.cj(op >= 2);
    if (op < 2) {
      // Places := Xexp - Yexp
      code(ws, {{ldl, kXexp}, {ldl, kYexp}, {sub}, {stl, kPlaces}});
      places = xexp - yexp;
      // Align mantissas: IF Places = 0
      code(ws, {{ldl, kPlaces}, {eqc, 0}});
      ws.cj(places != 0);
      if (places == 0) {
        code(ws, {{ldc, 0}, {stl, kGuard}, {j}});  // Guard := 0
        guard = 0;
      } else {
        code(ws, {{ldl, kPlaces}, {ldc, 0}, {gt}});  // Places > 0
        ws.cj(places <= 0);
        if (places > 0) {
          // shift Y: IF Places > ((3 * BitsPerWord) - (DBitsInFrac + 1)) = 42
          const auto n = static_cast<Word>(places);
          code(ws, {{ldl, kPlaces}, {ldc, 42}, {gt}});
          ws.cj(places <= 42);
          if (places > 42) {
            code(ws, {{ldl, kPlaces}, {ldc, 54}, {gt}});  // IF Places > (DBitsInFrac + 1)
            ws.cj(places <= 54);
            if (places > 54) {
              // Total loss of significance: Yfrac := 0; Guard := 1
              code(ws, {{ldc, 0}, {stl, kYfracHi}, {ldc, 0}, {stl, kYfracLo}, {ldc, 1}, {stl, kGuard}, {j}});
              yf = {0, 0};
              guard = 1;
            } else {
              // Carry := Yfrac [lo]; Yfrac [lo], Guard := SHIFTRIGHT (Yfrac [hi], Yfrac [lo], Places - 32);
              // Guard := Guard \/ Carry; Yfrac [hi] := 0
              code(ws, {{ldl, kYfracLo}, {stl, kCarry}, {ldl, kYfracHi}, {ldl, kYfracLo}, {ldl, kPlaces}, {adc, -32}});
              lshr(ws, n - 32);
              code(ws, {{stl, kGuard}, {stl, kYfracLo}, {ldl, kGuard}, {ldl, kCarry}, {or_}, {stl, kGuard}, {ldc, 0},
                        {stl, kYfracHi}, {j}});
              carry = yf.second;
              const Two s = shift_right(yf.first, yf.second, n - 32);
              yf = {0, s.first};
              guard = s.second | carry;
            }
            code(ws, {{j}});
          } else {
            // Carry, Guard := SHIFTRIGHT (Yfrac [lo], 0, Places)
            code(ws, {{ldl, kYfracLo}, {ldc, 0}, {ldl, kPlaces}});
            lshr(ws, n);
            code(ws, {{stl, kGuard}, {stl, kCarry}});
            Two s = shift_right(yf.second, 0, n);
            carry = s.first;
            guard = s.second;
            // IF Places > BitsPerWord: Yexp, Carry := SHIFTRIGHT (Yfrac [hi], 0, Places - 32);
            // Guard := Guard \/ Carry  (TRUE SKIP)
            code(ws, {{ldl, kPlaces}, {ldc, 32}, {gt}});
            ws.cj(places <= 32);
            if (places > 32) {
              code(ws, {{ldl, kYfracHi}, {ldc, 0}, {ldl, kPlaces}, {adc, -32}});
              lshr(ws, n - 32);
              code(ws, {{stl, kCarry}, {stl, kYexp}, {ldl, kGuard}, {ldl, kCarry}, {or_}, {stl, kGuard}, {j}});
              s = shift_right(yf.first, 0, n - 32);
              yexp = static_cast<std::int32_t>(s.first);
              carry = s.second;
              guard |= carry;
            }
            // Yfrac [hi], Yfrac [lo] := SHIFTRIGHT (Yfrac [hi], Yfrac [lo], Places)
            code(ws, {{ldl, kYfracHi}, {ldl, kYfracLo}, {ldl, kPlaces}});
            lshr(ws, n);
            code(ws, {{stl, kYfracLo}, {stl, kYfracHi}, {j}});
            yf = shift_right(yf.first, yf.second, n);
          }
          code(ws, {{j}});
        } else {
          // shift X: IF Places < (-42)
          const auto n = static_cast<Word>(-places);
          code(ws, {{ldc, -42}, {ldl, kPlaces}, {gt}});
          ws.cj(places >= -42);
          if (places < -42) {
            code(ws, {{ldc, -54}, {ldl, kPlaces}, {gt}});  // IF Places < (-(DBitsInFrac + 1))
            ws.cj(places >= -54);
            if (places < -54) {
              // Xfrac := 0; Guard := 1; Xexp := Yexp
              code(ws, {{ldc, 0}, {stl, kXfracHi}, {ldc, 0}, {stl, kXfracLo}, {ldc, 1}, {stl, kGuard}, {ldl, kYexp},
                        {stl, kXexp}, {j}});
              xf = {0, 0};
              guard = 1;
            } else {
              // Carry := Xfrac [lo]; Xfrac [lo], Guard := SHIFTRIGHT (Xfrac [hi], Carry, (-Places) - 32);
              // Guard := Guard \/ Carry; Xfrac [hi] := 0; Xexp := Yexp
              code(ws, {{ldl, kXfracLo}, {stl, kCarry}, {ldl, kXfracHi}, {ldl, kCarry}, {ldl, kPlaces}, {not_},
                        {adc, 1}, {adc, -32}});
              lshr(ws, n - 32);
              code(ws, {{stl, kGuard}, {stl, kXfracLo}, {ldl, kGuard}, {ldl, kCarry}, {or_}, {stl, kGuard}, {ldc, 0},
                        {stl, kXfracHi}, {ldl, kYexp}, {stl, kXexp}, {j}});
              carry = xf.second;
              const Two s = shift_right(xf.first, carry, n - 32);
              xf = {0, s.first};
              guard = s.second | carry;
            }
            xexp = yexp;
            code(ws, {{j}});
          } else {
            // Xexp := Yexp; Carry, Guard := SHIFTRIGHT (Xfrac [lo], 0, -Places)
            code(ws, {{ldl, kYexp}, {stl, kXexp}, {ldl, kXfracLo}, {ldc, 0}, {ldl, kPlaces}, {not_}, {adc, 1}});
            lshr(ws, n);
            code(ws, {{stl, kGuard}, {stl, kCarry}});
            xexp = yexp;
            Two s = shift_right(xf.second, 0, n);
            carry = s.first;
            guard = s.second;
            // IF Places < (-BitsPerWord): Yexp, Carry := SHIFTRIGHT (Xfrac [hi], 0, (-Places) - 32);
            // Guard := Guard \/ Carry  (TRUE SKIP)
            code(ws, {{ldc, -32}, {ldl, kPlaces}, {gt}});
            ws.cj(places >= -32);
            if (places < -32) {
              code(ws, {{ldl, kXfracHi}, {ldc, 0}, {ldl, kPlaces}, {not_}, {adc, 1}, {adc, -32}});
              lshr(ws, n - 32);
              code(ws, {{stl, kCarry}, {stl, kYexp}, {ldl, kGuard}, {ldl, kCarry}, {or_}, {stl, kGuard}, {j}});
              s = shift_right(xf.first, 0, n - 32);
              yexp = static_cast<std::int32_t>(s.first);
              carry = s.second;
              guard |= carry;
            }
            // Xfrac [hi], Xfrac [lo] := SHIFTRIGHT (Xfrac [hi], Xfrac [lo], -Places)
            code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}, {ldl, kPlaces}, {not_}, {adc, 1}});
            lshr(ws, n);
            code(ws, {{stl, kXfracLo}, {stl, kXfracHi}, {j}});
            xf = shift_right(xf.first, xf.second, n);
          }
          code(ws, {{j}});
        }
      }
      // IF ((X [hi] >< Y [hi]) /\ Sign) = 0: add magnitudes
      sign_of_product(ws);
      code(ws, {{eqc, 0}});
      const bool same_sign = ((X.first ^ Y.first) & kSign) == 0;
      ws.cj(!same_sign);
      if (same_sign) {
        // Ans [hi] := X [hi] /\ Sign; Carry, Xfrac := Xfrac + Yfrac (two LONGSUMs)
        code(ws, {{mint}, {ldl, kX}, {ldnl, 1}, {and_}, {stl, kAnsHi}});
        code(ws, {{ldc, 0}, {ldl, kYfracLo}, {ldl, kXfracLo}, {lsum}, {stl, kXfracLo}, {stl, kCarry}});
        code(ws, {{ldl, kCarry}, {ldl, kYfracHi}, {ldl, kXfracHi}, {lsum}, {stl, kXfracHi}, {stl, kCarry}});
        ans.first = X.first & kSign;
        Two c = long_sum(xf.second, yf.second, 0);
        xf.second = c.second;
        c = long_sum(xf.first, yf.first, c.first);
        xf.first = c.second;
        carry = c.first;
        code(ws, {{ldl, kCarry}});  // IF Carry <> 0
        ws.cj(carry == 0);
        if (carry != 0) {
          // Xexp := Xexp + 1; Carry, Guard := SHIFTRIGHT (Xfrac [lo], Guard, 1);
          // Xfrac [hi], Xfrac [lo] := SHIFTRIGHT (Xfrac [hi], Xfrac [lo], 1)
          code(ws, {{ldl, kXexp}, {adc, 1}, {stl, kXexp}, {ldl, kXfracLo}, {ldl, kGuard}, {ldc, 1}});
          lshr(ws, 1);
          code(ws, {{stl, kGuard}, {stl, kCarry}, {ldl, kXfracHi}, {ldl, kXfracLo}, {ldc, 1}});
          lshr(ws, 1);
          code(ws, {{stl, kXfracLo}, {stl, kXfracHi}, {j}});
          xexp += 1;
          const Two s = shift_right(xf.second, guard, 1);
          carry = s.first;
          guard = s.second;
          // SHIFTRIGHT's top bit is 0: the carry out of the sum is the leading bit, kept by
          // the exponent's increment (r64op.occ:378 "Overflow deals with itself")
          xf = shift_right(xf.first, xf.second, 1);
        } else {
          code(ws, {{ldl, kXexp}, {eqc, 1}});  // Xexp = 1: check normalisation
          ws.cj(xexp != 1);
          if (xexp == 1) {
            code(ws, {{mint}, {ldl, kXfracHi}, {and_}, {eqc, 0}});  // IF (Xfrac [hi] /\ Sign) = 0
            const bool still_denormal = (xf.first & kSign) == 0;
            ws.cj(!still_denormal);
            if (still_denormal) {
              code(ws, {{ldc, 0}, {stl, kXexp}, {j}});
              xexp = 0;
            }
            code(ws, {{j}});
          }
        }
        code(ws, {{j}});
      } else {
        // sub magnitudes: Carry, Guard := LONGDIFF (0, Guard, 0);
        // Places, Ans [lo] := LONGDIFF (Xfrac [lo], Yfrac [lo], Carry); Places, Ans [hi] := ...
        code(ws, {{ldc, 0}, {ldc, 0}, {ldl, kGuard}, {ldiff}, {stl, kGuard}, {stl, kCarry}});
        code(ws, {{ldl, kCarry}, {ldl, kXfracLo}, {ldl, kYfracLo}, {ldiff}, {stl, kAnsLo}, {stl, kPlaces}});
        code(ws, {{ldl, kPlaces}, {ldl, kXfracHi}, {ldl, kYfracHi}, {ldiff}, {stl, kAnsHi}, {stl, kPlaces}});
        Two c = long_diff(0, guard, 0);
        carry = c.first;
        guard = c.second;
        c = long_diff(xf.second, yf.second, carry);
        ans.second = c.second;
        c = long_diff(xf.first, yf.first, c.first);
        ans.first = c.second;
        places = static_cast<std::int32_t>(c.first);
        // Has a sign change occurred? IF Places = 0
        code(ws, {{ldl, kPlaces}, {eqc, 0}});
        ws.cj(places != 0);
        if (places == 0) {
          // Xfrac := Ans; Ans [hi] := X [hi] /\ Sign
          code(ws, {{ldl, kAnsHi}, {stl, kXfracHi}, {ldl, kAnsLo}, {stl, kXfracLo}, {mint}, {ldl, kX}, {ldnl, 1},
                    {and_}, {stl, kAnsHi}, {j}});
          xf = ans;
          ans.first = X.first & kSign;
        } else {
          // Ans [hi] := Y [hi] /\ Sign; Carry, Xfrac := Yfrac - Xfrac (two LONGDIFFs, borrow Carry)
          code(ws, {{mint}, {ldl, kYHi}, {and_}, {stl, kAnsHi}});
          code(ws, {{ldl, kCarry}, {ldl, kYfracLo}, {ldl, kXfracLo}, {ldiff}, {stl, kXfracLo}, {stl, kCarry}});
          code(ws, {{ldl, kCarry}, {ldl, kYfracHi}, {ldl, kXfracHi}, {ldiff}, {stl, kXfracHi}, {stl, kCarry}, {j}});
          ans.first = Y.first & kSign;
          c = long_diff(yf.second, xf.second, carry);
          xf.second = c.second;
          c = long_diff(yf.first, xf.first, c.first);
          xf.first = c.second;
          carry = c.first;
        }
        // IF (Xfrac [hi] /\ Sign) <> 0 SKIP (normalised)
        code(ws, {{mint}, {ldl, kXfracHi}, {and_}, {eqc, 0}});
        const bool normalised = (xf.first & kSign) != 0;
        ws.cj(normalised);
        if (!normalised) {
          // ((Xfrac [hi] \/ Xfrac [lo]) \/ Guard) = 0: the result is zero
          code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}, {or_}, {ldl, kGuard}, {or_}, {eqc, 0}});
          const bool zero = (xf.first | xf.second | guard) == 0;
          ws.cj(!zero);
          if (zero) {
            code(ws, {{ldc, 0}, {stl, kXexp}, {ldc, 0}, {stl, kAnsHi}, {j}});  // +0
            xexp = 0;
            ans.first = 0;
          } else {
            code(ws, {{ldl, kXexp}, {ldc, 1}, {gt}});  // Xexp > 1: not yet denormalised
            ws.cj(xexp <= 1);
            if (xexp > 1) {
              // Places, Xfrac [hi], Carry := NORMALISE (Xfrac [hi], Xfrac [lo]); Xexp := Xexp - Places
              code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}});
              const Word shifted = norm(ws, xf.first, xf.second);
              code(ws, {{stl, kCarry}, {stl, kXfracHi}, {stl, kPlaces}, {ldl, kXexp}, {ldl, kPlaces}, {sub},
                        {stl, kXexp}});
              const Two nrm = shift_left(xf.first, xf.second, shifted);
              carry = nrm.second;
              places = static_cast<std::int32_t>(shifted);
              xexp -= places;
              code(ws, {{ldl, kXexp}, {ldc, 0}, {gt}});  // IF Xexp > 0: still normal
              ws.cj(xexp <= 0);
              if (xexp > 0) {
                // Xfrac [lo], Guard := SHIFTLEFT (Xfrac [lo], Guard, Places)
                code(ws, {{ldl, kXfracLo}, {ldl, kGuard}, {ldl, kPlaces}});
                lshl(ws, shifted);
                code(ws, {{stl, kGuard}, {stl, kXfracLo}, {j}});
                xf.first = nrm.first;
                const Two s = shift_left(xf.second, guard, shifted);
                xf.second = s.first;
                guard = s.second;
              } else {
                // gone denormalised: Xfrac [hi], Carry := SHIFTRIGHT (Xfrac [hi], 0, 1 - Xexp);
                // Xfrac [lo], Guard := SHIFTLEFT (Xfrac [lo], Guard, Places - (1 - Xexp)); Xexp := 0
                const auto right = static_cast<Word>(1 - xexp);
                code(ws, {{ldl, kXfracHi}, {ldc, 1}, {ldl, kXexp}, {sub}, {ldc, 0}, {rev}});
                lshr(ws, right);
                code(ws, {{stl, kCarry}, {stl, kXfracHi}});
                Two s = shift_right(nrm.first, 0, right);
                xf.first = s.first;
                carry = s.second;
                const Word left = shifted - right;
                code(ws, {{ldl, kXfracLo}, {ldc, 1}, {ldl, kXexp}, {sub}, {ldl, kPlaces}, {rev}, {sub}, {ldl, kGuard},
                          {rev}});
                lshl(ws, left);
                code(ws, {{stl, kGuard}, {stl, kXfracLo}, {ldc, 0}, {stl, kXexp}, {j}});
                s = shift_left(xf.second, guard, left);
                xf.second = s.first;
                guard = s.second;
                xexp = 0;
              }
              code(ws, {{j}});
            } else {
              code(ws, {{ldc, 0}, {stl, kXexp}, {j}});  // already denormalised
              xexp = 0;
            }
          }
        }
        code(ws, {{j}});
      }
      code(ws, {{j}});
    } else {
      // multiply or division: Ans [hi] := (X [hi] >< Y [hi]) /\ Sign
      sign_of_product(ws);
      code(ws, {{stl, kAnsHi}});
      ans.first = (X.first ^ Y.first) & kSign;
      code(ws, {{ldl, kOp}, {eqc, 2}});  // IF Op = Mul
      ws.cj(op != 2);
      if (op == 2) {
        // Xexp := (Xexp + Yexp) + (1 - DRealXcess); Xfrac[hi], Xfrac[lo], Guard := RealIMul (Xfrac, Yfrac)
        code(ws, {{ldl, kXexp}, {ldl, kYexp}, {add}, {adc, 1 - kDRealXcess}, {stl, kXexp}});
        xexp = (xexp + yexp) + (1 - kDRealXcess);
        const Product p = real_imul(ws, {xf.first, xf.second}, {yf.first, yf.second});
        xf = {p.hi, p.lo};
        guard = p.guard;
        code(ws, {{j}});
      } else {
        // Xexp := (Xexp - Yexp) + DRealXcess; Xfrac := SHIFTRIGHT (Xfrac [hi], Xfrac [lo], 1); Guard := 0
        code(ws, {{ldl, kXexp}, {ldl, kYexp}, {sub}, {adc, kDRealXcess}, {stl, kXexp}, {ldl, kXfracHi},
                  {ldl, kXfracLo}, {ldc, 1}});
        lshr(ws, 1);
        code(ws, {{stl, kXfracLo}, {stl, kXfracHi}, {ldc, 0}, {stl, kGuard}});
        xexp = (xexp - yexp) + kDRealXcess;
        xf = shift_right(xf.first, xf.second, 1);
        guard = 0;
        // Xfrac [hi], Xfrac [lo], Guard := RealIDiv (Xfrac [hi], Xfrac [lo], Guard, Yfrac)
        Division d = real_idiv(ws, xf.first, xf.second, guard, yf);
        xf = {d.quot, d.rem_hi};
        guard = d.rem_lo;
        // Carry := 0; Xfrac [lo], Guard, Carry := RealIDiv (Xfrac [lo], Guard, Carry, Yfrac)
        code(ws, {{ldc, 0}, {stl, kCarry}});
        d = real_idiv(ws, xf.second, guard, 0, yf);
        xf.second = d.quot;
        guard = d.rem_hi;
        carry = d.rem_lo;
        code(ws, {{ldl, kCarry}});  // IF Carry = 0 SKIP  TRUE Guard := Guard \/ 1 (sticky)
        ws.cj(carry == 0);
        if (carry != 0) {
          code(ws, {{ldc, 1}, {ldl, kGuard}, {or_}, {stl, kGuard}, {j}});
          guard |= 1;
        }
        code(ws, {{j}});
      }
      // Normalise: Places, Xfrac [hi], Carry := NORMALISE (Xfrac [hi], Xfrac [lo])
      code(ws, {{ldl, kXfracHi}, {ldl, kXfracLo}});
      const Word shifted = norm(ws, xf.first, xf.second);
      code(ws, {{stl, kCarry}, {stl, kXfracHi}, {stl, kPlaces}});
      const Two nrm = shift_left(xf.first, xf.second, shifted);
      carry = nrm.second;
      places = static_cast<std::int32_t>(shifted);
      const Word lo_before = xf.second;
      xf.first = nrm.first;
      // IF Places > BitsPerWord: Xfrac [hi] := Xfrac [hi] \/ (Guard >> ((2 * BitsPerWord) - Places))
      code(ws, {{ldl, kPlaces}, {ldc, 32}, {gt}});
      ws.cj(places <= 32);
      if (places > 32) {
        const Word count = 64 - shifted;
        code(ws, {{ldl, kGuard}, {ldc, 64}, {ldl, kPlaces}, {sub}, {ldc, 33}, {csub0}});
        ws.op_plus(shr_base, count);
        code(ws, {{ldl, kXfracHi}, {or_}, {stl, kXfracHi}, {j}});
        xf.first |= count >= 32 ? 0 : guard >> count;
      }
      // Xfrac [lo], Guard := SHIFTLEFT (Xfrac [lo], Guard, Places); Xexp := Xexp - Places
      code(ws, {{ldl, kXfracLo}, {ldl, kGuard}, {ldl, kPlaces}});
      lshl(ws, shifted);
      code(ws, {{stl, kGuard}, {stl, kXfracLo}, {ldl, kXexp}, {ldl, kPlaces}, {sub}, {stl, kXexp}});
      const Two s = shift_left(lo_before, guard, shifted);
      xf.second = s.first;
      guard = s.second;
      xexp -= places;
      // Correct after normalisation: IF Xexp >= DRealExp (overflow)
      code(ws, {{ldc, kDRealExp}, {ldl, kXexp}, {gt}, {eqc, 0}});
      ws.cj(xexp < kInfExp);
      if (xexp >= kInfExp) {
        code(ws, {{ldc, kDRealExp}, {stl, kXexp}, {j}});
        xexp = kInfExp;
      } else {
        code(ws, {{ldl, kXexp}, {ldc, 0}, {gt}, {eqc, 0}});  // Xexp > 0 SKIP (correct range)
        ws.cj(xexp > 0);
        if (xexp <= 0) {
          code(ws, {{ldc, -52}, {ldl, kXexp}, {gt}});  // Xexp < (-(DBitsInFrac - 1)): to insignificance
          ws.cj(xexp >= -52);
          if (xexp < -52) {
            code(ws, {{ldc, 0}, {stl, kXfracLo}, {ldc, 0}, {stl, kXfracHi}, {ldc, 1}, {stl, kGuard}, {ldc, 0},
                      {stl, kXexp}, {j}});
            xf = {0, 0};
            guard = 1;
            xexp = 0;
          } else {
            // denormalised: Places := (Xfrac [lo] /\ (DRealRBit \/ DRealXcess)) \/ Guard
            code(ws, {{ldc, kDRealRBit | kDRealXcess}, {ldl, kXfracLo}, {and_}, {ldl, kGuard}, {or_}, {stl, kPlaces}});
            Word round_bits = (xf.second & (kDRealRBit | kDRealXcess)) | guard;
            code(ws, {{ldc, -30}, {ldl, kXexp}, {gt}});  // IF Xexp < (-(BitsPerWord - 2))
            ws.cj(xexp >= -30);
            if (xexp < -30) {
              // Places := Places \/ Xfrac [lo] (Bug fix 42);
              // Xfrac [lo], Guard := SHIFTRIGHT (Xfrac [hi], Xfrac [lo], (-Xexp) - (BitsPerWord - 1));
              // Xfrac [hi] := 0
              const auto n = static_cast<Word>(-xexp - 31);
              code(ws, {{ldl, kPlaces}, {ldl, kXfracLo}, {or_}, {stl, kPlaces}, {ldl, kXfracHi}, {ldl, kXfracLo},
                        {ldl, kXexp}, {not_}, {adc, 1}, {adc, -31}});
              lshr(ws, n);
              code(ws, {{stl, kGuard}, {stl, kXfracLo}, {ldc, 0}, {stl, kXfracHi}, {j}});
              round_bits |= xf.second;
              const Two r = shift_right(xf.first, xf.second, n);
              xf = {0, r.first};
              guard = r.second;
            } else {
              // Carry, Guard := SHIFTRIGHT (Xfrac [lo], Guard, 1 - Xexp);
              // Xfrac [hi], Xfrac [lo] := SHIFTRIGHT (Xfrac [hi], Xfrac [lo], 1 - Xexp)
              const auto n = static_cast<Word>(1 - xexp);
              code(ws, {{ldl, kXfracLo}, {ldc, 1}, {ldl, kXexp}, {sub}, {ldl, kGuard}, {rev}});
              lshr(ws, n);
              code(ws, {{stl, kGuard}, {stl, kCarry}, {ldl, kXfracHi}, {ldc, 1}, {ldl, kXexp}, {sub}, {ldl, kXfracLo},
                        {rev}});
              lshr(ws, n);
              code(ws, {{stl, kXfracLo}, {stl, kXfracHi}, {j}});
              const Two g = shift_right(xf.second, guard, n);
              carry = g.first;
              guard = g.second;
              xf = shift_right(xf.first, xf.second, n);
            }
            // Xexp := 0; Guard := Guard \/ Places
            code(ws, {{ldc, 0}, {stl, kXexp}, {ldl, kGuard}, {ldl, kPlaces}, {or_}, {stl, kGuard}, {j}});
            xexp = 0;
            guard |= round_bits;
          }
        }
      }
      code(ws, {{j}});
    }
    // round & pack result: IF Xexp < DRealExp (still in range)
    code(ws, {{ldc, kDRealExp}, {ldl, kXexp}, {gt}});
    ws.cj(xexp >= kInfExp);
    if (xexp < kInfExp) {
      // Places := Xfrac [lo]; Xfrac := SHIFTRIGHT (Xfrac [hi] /\ (~Sign), Xfrac [lo], DRealShift)
      code(ws, {{ldl, kXfracLo}, {stl, kPlaces}, {mint}, {not_}, {ldl, kXfracHi}, {and_}, {ldl, kXfracLo},
                {ldc, kDRealShift}});
      lshr(ws, kDRealShift);
      const Word round_word = xf.second;
      xf = shift_right(xf.first & ~kSign, xf.second, kDRealShift);
      // Carry, Xexp := SHIFTRIGHT (Xexp, 0, DRealShift + 1); Xfrac [hi] := Xfrac [hi] \/ Xexp
      code(ws, {{stl, kXfracLo}, {stl, kXfracHi}, {ldl, kXexp}, {ldc, 0}, {ldc, kDRealShift + 1}});
      lshr(ws, kDRealShift + 1);
      code(ws, {{stl, kXexp}, {stl, kCarry}, {ldl, kXfracHi}, {ldl, kXexp}, {or_}, {stl, kXfracHi}});
      xf.first |= shift_right(static_cast<Word>(xexp), 0, kDRealShift + 1).second;
      // IF (Places /\ DRealRBit) = 0 SKIP; ((Guard \/ (Places /\ DRealXcess)) \/ (Xfrac [lo] /\ 1)) = 0
      // SKIP; TRUE round up (two LONGSUMs; "Overflow deals with itself")
      code(ws, {{ldc, kDRealRBit}, {ldl, kPlaces}, {and_}});
      const bool round_bit = (round_word & kDRealRBit) != 0;
      ws.cj(!round_bit);
      if (round_bit) {
        code(ws, {{ldc, kDRealXcess}, {ldl, kPlaces}, {and_}, {ldl, kGuard}, {or_}, {ldc, 1}, {ldl, kXfracLo}, {and_},
                  {or_}});
        const bool down = ((guard | (round_word & static_cast<Word>(kDRealXcess))) | (xf.second & 1)) == 0;
        ws.cj(down);
        if (!down) {
          code(ws, {{ldc, 0}, {ldc, 1}, {ldl, kXfracLo}, {lsum}, {stl, kXfracLo}, {stl, kCarry}});
          code(ws, {{ldl, kCarry}, {ldc, 0}, {ldl, kXfracHi}, {lsum}, {stl, kXfracHi}, {stl, kCarry}, {j}});
          const Two c = long_sum(xf.second, 1, 0);
          xf.second = c.second;
          xf.first = long_sum(xf.first, 0, c.first).second;
        }
      }
      // Result [hi] := Ans [hi] \/ Xfrac [hi]; Result [lo] := Xfrac [lo]
      code(ws, {{ldl, kAnsHi}, {ldl, kXfracHi}, {or_}, {stl, kResultHi}, {ldl, kXfracLo}, {stl, kResult}, {j}});
      result = {ans.first | xf.first, xf.second};
    } else {
      // OVERFLOW to infinity: Result [hi] := Ans [hi] \/ DRealInf; Result [lo] := 0
      code(ws, {{ldl, kAnsHi}, {ldl, kConstPtr}, {ldnl, kInfWord}, {or_}, {stl, kResultHi}, {ldc, 0}, {stl, kResult},
                {j}});
      result = {ans.first | kDRealInf, 0};
    }
    code(ws, {{j}});
  }
  // RESULT Result: ldlp Result; fpldnldb; ajw 17; ret
  code(ws, {{ldlp, kResult}, {fpldnldb}, {ajw, kFrameWords}, {ret}});
  return t800::Fp<double>(ws, std::bit_cast<double>(join(result.first, result.second)), 1);
}

}  // namespace t800emu::kernels::inmos_library
