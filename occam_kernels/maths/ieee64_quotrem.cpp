// IEEE64QUOTREM, transliterated (RealIDiv, which it calls, is real_idiv.cpp): each occam line charges the instructions occ21
// emits for it (docs/cost-model.md, the kernel SDK's rules S1-S14, C1-C5, F1-F2: an IF's tests in
// order, `cj` taken past a branch whose test fails, `j` after the branch that runs), and the
// branch taken is the one the operands' words take. Slots are all below 16 (no pfix); the
// constants' prefixes are charged.
#include "occam_kernels/maths/ieee64_quotrem.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"
#include "occam_kernels/maths/integer_words.hpp"
#include "occam_kernels/maths/real_idiv.hpp"

namespace t800emu::kernels::inmos_library {

namespace {

using t800::Instr;
using t800::Workspace;

// realvals.inc: DRealShift, DRealExpSh, DRealExp (SignBit: integer_words.hpp).
constexpr Word kDRealShift = 11;
constexpr Word kDRealExpSh = 20;
constexpr Word kDRealExp = 0x7FF;
constexpr Word kBitsPerWord = 32;

// The stl of an intrinsic's two results.
void two_results(Workspace& ws) { seq(ws, {Instr::stl, Instr::stl}); }
// A double-length shift by a constant count: ldc n; lshl/lshr (n + 3, §2b); the results stored.
void long_shift(Workspace& ws, Instr op, Word places) {
  ws.op(Instr::ldc, places);
  ws.op_plus(op, t800::long_shift_extra(places));
  two_results(ws);
}

// Places, hi, lo := NORMALISE (hi, lo): ldl hi; ldl lo; norm; three stl. norm's time is the
// number of places shifted (§2b), 64 for a zero operand.
Word normalise(Workspace& ws, Word& hi, Word& lo) {
  seq(ws, {Instr::ldl, Instr::ldl});
  const std::uint64_t v = join(hi, lo);
  const Word places = v == 0 ? 64 : static_cast<Word>(std::countl_zero(v));
  if (v == 0) ws.op(Instr::norm_zero);
  else ws.op_plus(Instr::norm_base, t800::norm_extra(places));
  seq(ws, {Instr::stl, Instr::stl, Instr::stl});
  const Two n = shift_left(hi, lo, places);
  hi = n.first;
  lo = n.second;
  return places;
}

// `a <> DRealExp` before a cj: ldc #7FF; ldl a; diff (C3).
void test_not_inf_exponent(Workspace& ws) {
  ws.op(Instr::ldc, kDRealExp);
  seq(ws, {Instr::ldl, Instr::diff});
}
// ((exp \/ frac[hi]) \/ frac[lo]) = 0 before a cj.
void test_zero(Workspace& ws) {
  seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::ldl, Instr::or_});
  ws.op(Instr::eqc, 0);
}

}  // namespace

QuotRem ieee64_quotrem(Workspace& ws, double x, double y) {
  const auto xb = std::bit_cast<std::uint64_t>(x), yb = std::bit_cast<std::uint64_t>(y);
  const Two X = split(xb), Y = split(yb);  // VAL [2]INT X RETYPES X: [hi] is first
  // The caller has loaded the three addresses (the hidden Result, X, Y).
  ws.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(ws, "IEEE64QUOTREM");
  ws.op(Instr::ajw, -14);  // Error, Quotient, Xexp, Yexp, Xfrac, Yfrac, Carry, Guard, Places, Ans; slot 0 for RealIDiv

  // Xfrac [hi], Xfrac [lo] := SHIFTLEFT (X [hi], X [lo], DRealShift), and Yfrac
  for (int operand = 0; operand < 2; ++operand) {
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::ldnl});
    long_shift(ws, Instr::lshl_base, kDRealShift);
  }
  Two xf = shift_left(X.first, X.second, kDRealShift), yf = shift_left(Y.first, Y.second, kDRealShift);
  // Xexp := (X [hi] >> DRealExpSh) /\ DRealExp, and Yexp
  for (int operand = 0; operand < 2; ++operand) {
    seq(ws, {Instr::ldl, Instr::ldnl});
    ws.op(Instr::ldc, kDRealExpSh);
    ws.op_plus(Instr::shr_base, kDRealExpSh);
    ws.op(Instr::ldc, kDRealExp);
    seq(ws, {Instr::and_, Instr::stl});
  }
  auto xexp = static_cast<std::int32_t>((X.first >> kDRealExpSh) & kDRealExp);
  const auto yexp = static_cast<std::int32_t>((Y.first >> kDRealExpSh) & kDRealExp);

  // Quotient := 0; Ans [lo] := 0; Carry := 0; Error := FALSE
  for (int i = 0; i < 4; ++i) {
    ws.op(Instr::ldc, 0);
    ws.op(Instr::stl);
  }
  std::int32_t quotient = 0;
  Two ans{0, 0};
  Word carry = 0, guard = 0;

  // IF (Xexp <> DRealExp) AND (Yexp <> DRealExp)
  test_not_inf_exponent(ws);
  ws.cj(xexp == static_cast<std::int32_t>(kDRealExp));
  if (xexp != static_cast<std::int32_t>(kDRealExp)) {
    test_not_inf_exponent(ws);
    ws.cj(yexp == static_cast<std::int32_t>(kDRealExp));
  }
  if (xexp == static_cast<std::int32_t>(kDRealExp) || yexp == static_cast<std::int32_t>(kDRealExp)) {
    throw std::logic_error("IEEE64QUOTREM: an infinite or NaN operand (not reached from DSIN; not transliterated)");
  }
  // IF (Xexp <> 0) AND (Yexp <> 0): both normal
  ws.op(Instr::ldl);
  ws.cj(xexp == 0);
  if (xexp != 0) {
    ws.op(Instr::ldl);
    ws.cj(yexp == 0);
  }
  if (xexp != 0 && yexp != 0) {
    // Carry := 1; Xfrac [hi] := Xfrac [hi] \/ Sign; Yfrac [hi] := Yfrac [hi] \/ Sign
    ws.op(Instr::ldc, 1);
    seq(ws, {Instr::stl, Instr::ldl, Instr::mint, Instr::or_, Instr::stl, Instr::ldl, Instr::mint, Instr::or_,
             Instr::stl, Instr::j});
    carry = 1;
    xf.first |= kSign;
    yf.first |= kSign;
  } else {
    test_zero(ws);  // ((Yexp \/ Yfrac [hi]) \/ Yfrac [lo]) = 0
    const bool y_zero = yexp == 0 && yf.first == 0 && yf.second == 0;
    ws.cj(!y_zero);
    if (y_zero) throw std::logic_error("IEEE64QUOTREM: Y is zero (not reached from DSIN; not transliterated)");
    test_zero(ws);  // ((Xexp \/ Xfrac [hi]) \/ Xfrac [lo]) = 0
    const bool x_zero = xexp == 0 && xf.first == 0 && xf.second == 0;
    ws.cj(!x_zero);
    if (x_zero) {
      // Ans := X; Quotient := 0
      seq(ws, {Instr::ldl, Instr::ldnl, Instr::stl, Instr::ldl, Instr::ldnl, Instr::stl});
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::stl, Instr::j});
      ans = X;
    } else {
      // TRUE: one or both denormalised. Carry := 1, then each operand: IF exp <> 0 set the
      // leading bit, TRUE normalise and exp := 1 - Places.
      ws.op(Instr::ldc, 1);
      ws.op(Instr::stl);
      carry = 1;
      ws.op(Instr::ldl);  // IF Xexp <> 0
      ws.cj(xexp == 0);
      if (xexp != 0) {
        seq(ws, {Instr::ldl, Instr::mint, Instr::or_, Instr::stl, Instr::j});
        xf.first |= kSign;
      } else {
        const Word places = normalise(ws, xf.first, xf.second);
        ws.op(Instr::ldc, 1);
        seq(ws, {Instr::ldl, Instr::sub, Instr::stl, Instr::j});
        xexp = 1 - static_cast<std::int32_t>(places);
      }
      ws.op(Instr::ldl);  // IF Yexp <> 0
      ws.cj(yexp == 0);
      if (yexp == 0) throw std::logic_error("IEEE64QUOTREM: Y denormalised (not reached from DSIN; not transliterated)");
      seq(ws, {Instr::ldl, Instr::mint, Instr::or_, Instr::stl, Instr::j});
      yf.first |= kSign;
      ws.op(Instr::j);
    }
  }
  ws.op(Instr::j);  // end of the zeros-or-real-numbers branch

  // IF Carry = 0: the answer is set up
  ws.op(Instr::ldl);
  ws.op(Instr::eqc, 0);
  ws.cj(carry != 0);
  Two result{};
  if (carry == 0) {
    // Result[hi] := Ans[hi]; Result[lo] := Ans[lo]
    seq(ws, {Instr::ldl, Instr::ldl, Instr::stnl, Instr::ldl, Instr::ldl, Instr::stnl, Instr::j});
    result = ans;
  } else {
    // Ans[hi] := X[hi] /\ Sign; Places := Xexp - Yexp
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::mint, Instr::and_, Instr::stl,
             Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
    ans.first = X.first & kSign;
    std::int32_t places = xexp - yexp;
    // IF Places >= 0: NOT (0 > Places)
    ws.op(Instr::ldc, 0);
    seq(ws, {Instr::ldl, Instr::gt});
    ws.op(Instr::eqc, 0);
    ws.cj(places < 0);
    if (places >= 0) {
      // Carry := Places /\ (BitsPerWord - 1)
      ws.op(Instr::ldl);
      ws.op(Instr::ldc, kBitsPerWord - 1);
      seq(ws, {Instr::and_, Instr::stl});
      carry = static_cast<Word>(places) & (kBitsPerWord - 1);
      // Guard, Xexp := SHIFTLEFT (0, Xfrac[hi], Carry);
      // Xfrac[hi], Xfrac[lo] := SHIFTLEFT (Xfrac[hi], Xfrac[lo], Carry): the count is a variable
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::ldl, Instr::ldl});
      ws.op_plus(Instr::lshl_base, t800::long_shift_extra(carry));
      two_results(ws);
      seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl});
      ws.op_plus(Instr::lshl_base, t800::long_shift_extra(carry));
      two_results(ws);
      guard = shift_left(0, xf.first, carry).first;
      xf = shift_left(xf.first, xf.second, carry);
      Division d = real_idiv(ws, guard, xf.first, xf.second, yf);
      guard = d.quot;
      xf = {d.rem_hi, d.rem_lo};
      // Places := Places - Carry
      seq(ws, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
      places -= static_cast<std::int32_t>(carry);
      // WHILE Places > 0
      for (;;) {
        ws.op(Instr::ldl);
        ws.op(Instr::ldc, 0);
        ws.op(Instr::gt);
        ws.cj(places <= 0);
        if (places <= 0) break;
        // Guard := Xfrac[hi]; Xfrac[hi] := Xfrac[lo]; Xfrac[lo] := 0;
        // Carry, Xexp := LONGDIFF (Xfrac[hi], Yfrac[hi], 0)
        seq(ws, {Instr::ldl, Instr::stl, Instr::ldl, Instr::stl});
        ws.op(Instr::ldc, 0);
        ws.op(Instr::stl);
        ws.op(Instr::ldc, 0);
        seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
        guard = xf.first;
        xf = {xf.second, 0};
        carry = long_diff(xf.first, yf.first, 0).first;
        // IF (Guard = 0) AND (Carry <> 0): SKIP (a zero quotient digit)  TRUE: RealIDiv
        ws.op(Instr::ldl);
        ws.op(Instr::eqc, 0);
        ws.cj(guard != 0);
        if (guard == 0) {
          ws.op(Instr::ldl);
          ws.cj(carry == 0);
        }
        if (guard == 0 && carry != 0) {
          ws.op(Instr::j);
        } else {
          d = real_idiv(ws, guard, xf.first, xf.second, yf);
          guard = d.quot;
          xf = {d.rem_hi, d.rem_lo};
          ws.op(Instr::j);
        }
        // Places := Places - BitsPerWord; back to the test
        ws.op(Instr::ldl);
        ws.op(Instr::adc, -static_cast<std::int64_t>(kBitsPerWord));
        seq(ws, {Instr::stl, Instr::j});
        places -= static_cast<std::int32_t>(kBitsPerWord);
      }
      // IF (Xfrac[hi] \/ Xfrac[lo]) = 0 -- divides exactly
      seq(ws, {Instr::ldl, Instr::ldl, Instr::or_});
      ws.op(Instr::eqc, 0);
      const bool exact = xf.first == 0 && xf.second == 0;
      ws.cj(!exact);
      if (exact) {
        // Xexp := 0; Quotient := Guard
        ws.op(Instr::ldc, 0);
        seq(ws, {Instr::stl, Instr::ldl, Instr::stl, Instr::j});
        xexp = 0;
        quotient = static_cast<std::int32_t>(guard);
      } else {
        // Ans[hi], Ans[lo] := SHIFTRIGHT (Yfrac[hi], Yfrac[lo], 1)
        seq(ws, {Instr::ldl, Instr::ldl});
        long_shift(ws, Instr::lshr_base, 1);
        ans = shift_right(yf.first, yf.second, 1);
        // Carry, Ans[lo] := LONGDIFF (Ans[lo], Xfrac[lo], 0); Carry, Ans[hi] := LONGDIFF (..., Carry)
        ws.op(Instr::ldc, 0);
        seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
        seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
        Two c = long_diff(ans.second, xf.second, 0);
        ans.second = c.second;
        c = long_diff(ans.first, xf.first, c.first);
        ans.first = c.second;
        carry = c.first;
        // IF (Carry <> 0) OR (((Ans[hi] \/ Ans[lo]) = 0) AND ((Guard /\ 1) <> 0)) -- round up
        ws.op(Instr::ldl);
        ws.op(Instr::eqc, 0);  // the left side inverted: cj to the branch when Carry <> 0
        ws.cj(carry != 0);
        bool up = carry != 0;
        if (!up) {
          seq(ws, {Instr::ldl, Instr::ldl, Instr::or_});
          ws.op(Instr::eqc, 0);
          const bool half = ans.first == 0 && ans.second == 0;
          ws.cj(!half);
          if (half) {
            ws.op(Instr::ldl);
            ws.op(Instr::ldc, 1);
            ws.op(Instr::and_);
            ws.cj((guard & 1) == 0);
            up = (guard & 1) != 0;
          }
        }
        if (up) {
          // Ans[hi] := (X[hi] >< Sign) /\ Sign; Xfrac := Yfrac - Xfrac (two LONGDIFFs);
          // Quotient := Guard + 1
          seq(ws, {Instr::ldl, Instr::ldnl, Instr::mint, Instr::xor_, Instr::mint, Instr::and_, Instr::stl});
          ws.op(Instr::ldc, 0);
          seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
          seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
          seq(ws, {Instr::ldl, Instr::adc, Instr::stl, Instr::j});
          ans.first = (X.first ^ kSign) & kSign;
          c = long_diff(yf.second, xf.second, 0);
          xf.second = c.second;
          xf.first = long_diff(yf.first, xf.first, c.first).second;
          quotient = static_cast<std::int32_t>(guard + 1);
        } else {
          // TRUE: Ans[hi] := X[hi] /\ Sign; Quotient := Guard
          seq(ws, {Instr::ldl, Instr::ldnl, Instr::mint, Instr::and_, Instr::stl, Instr::ldl, Instr::stl, Instr::j});
          ans.first = X.first & kSign;
          quotient = static_cast<std::int32_t>(guard);
        }
        // Xexp := Yexp
        seq(ws, {Instr::ldl, Instr::stl, Instr::j});
        xexp = yexp;
      }
      ws.op(Instr::j);
    } else {
      // Places = (-1): half to nearly one
      ws.op(Instr::ldl);
      ws.op(Instr::eqc, -1);
      ws.cj(places != -1);
      if (places == -1) {
        // Carry, Guard := LONGDIFF (Yfrac[lo], Xfrac[lo], 0); Carry, Guard := LONGDIFF (Yfrac[hi], ...)
        ws.op(Instr::ldc, 0);
        seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
        seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
        Two c = long_diff(yf.second, xf.second, 0);
        c = long_diff(yf.first, xf.first, c.first);
        carry = c.first;
        // IF Carry = 0: X is the answer, Quotient := 0
        ws.op(Instr::ldl);
        ws.op(Instr::eqc, 0);
        ws.cj(carry != 0);
        if (carry == 0) {
          ws.op(Instr::ldc, 0);
          seq(ws, {Instr::stl, Instr::j});
          quotient = 0;
        } else {
          // TRUE: Y - X is the answer. Ans[hi] := Ans[hi] >< Sign; Xfrac := SHIFTRIGHT (Xfrac, 1);
          // Xfrac := Yfrac - Xfrac; Xexp := Yexp; Quotient := 1
          seq(ws, {Instr::ldl, Instr::mint, Instr::xor_, Instr::stl, Instr::ldl, Instr::ldl});
          long_shift(ws, Instr::lshr_base, 1);
          ws.op(Instr::ldc, 0);
          seq(ws, {Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
          seq(ws, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
          seq(ws, {Instr::ldl, Instr::stl});
          ws.op(Instr::ldc, 1);
          seq(ws, {Instr::stl, Instr::j});
          ans.first ^= kSign;
          xf = shift_right(xf.first, xf.second, 1);
          c = long_diff(yf.second, xf.second, 0);
          xf.second = c.second;
          xf.first = long_diff(yf.first, xf.first, c.first).second;
          xexp = yexp;
          quotient = 1;
        }
        ws.op(Instr::j);
      } else {
        // TRUE: less than half, Quotient := 0
        ws.op(Instr::ldc, 0);
        seq(ws, {Instr::stl, Instr::j});
        quotient = 0;
      }
    }
    // Guard := 0; Places, Xfrac[hi], Xfrac[lo] := NORMALISE (Xfrac[hi], Xfrac[lo]);
    // Xexp := Xexp - Places
    ws.op(Instr::ldc, 0);
    ws.op(Instr::stl);
    const Word shifted = normalise(ws, xf.first, xf.second);
    seq(ws, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
    xexp -= static_cast<std::int32_t>(shifted);
    // IF Xexp <= 0: NOT (Xexp > 0) -- gone denormal
    ws.op(Instr::ldl);
    ws.op(Instr::ldc, 0);
    ws.op(Instr::gt);
    ws.op(Instr::eqc, 0);
    ws.cj(xexp > 0);
    if (xexp <= 0) {
      // Xfrac := SHIFTRIGHT (Xfrac[hi], Xfrac[lo], 1 - Xexp); Xexp := 0
      const auto places_right = static_cast<Word>(1 - xexp);
      seq(ws, {Instr::ldl, Instr::ldl});
      ws.op(Instr::ldc, 1);
      seq(ws, {Instr::ldl, Instr::sub});
      ws.op_plus(Instr::lshr_base, t800::long_shift_extra(places_right));
      two_results(ws);
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::stl, Instr::j});
      xf = shift_right(xf.first, xf.second, places_right);
      xexp = 0;
    } else {
      ws.op(Instr::j);  // TRUE: SKIP
    }
    // pack result: Places := Xfrac[lo];
    // Xfrac[hi], Xfrac[lo] := SHIFTRIGHT (Xfrac[hi] /\ (~Sign), Xfrac[lo], DRealShift)
    seq(ws, {Instr::ldl, Instr::stl, Instr::ldl, Instr::mint, Instr::not_, Instr::and_, Instr::ldl});
    long_shift(ws, Instr::lshr_base, kDRealShift);
    xf = shift_right(xf.first & ~kSign, xf.second, kDRealShift);
    // Carry, Xexp := SHIFTRIGHT (Xexp, 0, DRealShift + 1); Xfrac[hi] := Xfrac[hi] \/ Xexp
    ws.op(Instr::ldl);
    ws.op(Instr::ldc, 0);
    long_shift(ws, Instr::lshr_base, kDRealShift + 1);
    seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::stl});
    xf.first |= shift_right(static_cast<Word>(xexp), 0, kDRealShift + 1).second;
    // Result[hi] := Ans[hi] \/ Xfrac[hi]; Result[lo] := Xfrac[lo]
    seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::ldl, Instr::stnl, Instr::ldl, Instr::ldl, Instr::stnl});
    result = {ans.first | xf.first, xf.second};
    // IF ((X[hi] >< Y[hi]) /\ Sign) <> 0 -- signs differ: Quotient := MINUS Quotient
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::ldnl, Instr::xor_, Instr::mint, Instr::and_});
    const bool differ = ((X.first ^ Y.first) & kSign) != 0;
    ws.cj(!differ);
    if (differ) {
      ws.op(Instr::ldc, 0);
      seq(ws, {Instr::ldl, Instr::diff, Instr::stl, Instr::j});
      quotient = static_cast<std::int32_t>(Word{0} - static_cast<Word>(quotient));
    } else {
      ws.op(Instr::j);  // TRUE: SKIP
    }
    ws.op(Instr::j);
  }
  // RESULT Error, Quotient, Result
  seq(ws, {Instr::ldl, Instr::ldl});
  ws.op(Instr::ajw, 14);
  ws.op(Instr::ret);
  return {false, quotient, std::bit_cast<double>(join(result.first, result.second))};
}

}  // namespace t800emu::kernels::inmos_library
