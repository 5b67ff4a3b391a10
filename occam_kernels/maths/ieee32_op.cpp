// IEEE32OP (forall/ie32op.occ V1.3, the 32-bit version, lines 40-424) and REAL32OP
// (forall/r32op.occ V1.0, lines 52-62), transliterated line by line: each occam line charges the
// instructions `occ21 -t800` emits for it, read with /work/shared/tools/occ21-asm on ie32op.occ
// (and on r32op.occ with a stub IEEE32OP), label for label: an IF's tests in order, `cj` taken
// past a branch whose test fails, each branch's closing `j` and the `j`s occ21 chains at the
// end of nested IFs; a leading SKIP branch is occ21's inverted test. Locals: Xfrac 0, Ans 1,
// Xexp 2, Guard 3, Y 4, Places 5, Yfrac 6, Carry 7, Yexp 8, the constant pointer 9, Error 10,
// Result 11 (occ21's use-count order); X, RoundMode, Op, Yp at 13-16: all below 16, no pfix.
// The constants RealInf, BiggestFinite and the four NaNs are occ21's constant table, reached by
// `ldl cp; ldnl k`. Left out, as elsewhere (docs/cost-model.md): occ21's KRoC-era zeroing of a
// BOOL at its declaration (`ldc 0; stl` for Error and REAL32OP's dummy).
#include "occam_kernels/maths/ieee32_op.hpp"

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels::inmos_library {

namespace {

using t800::Instr;
using t800::Workspace;
using Word = std::uint32_t;

// realvals.inc (32-bit), ie32op.occ:62-64, nan32.inc: the constant table in occ21's order.
constexpr Word kSign = 0x8000'0000u;
constexpr Word kRealShift = 8, kBitsPerWord = 32, kRealExp = 255, kRealXcess = 127, kRealRBit = 128;
constexpr Word kRealInf = 0x7F80'0000u;            // table 0
constexpr Word kBiggestFinite = 0x7F7F'FFFFu;      // table 1
constexpr Word kZeroInfMulNaN = 0x7F90'0000u;      // table 2
constexpr Word kAddSubInfInfNaN = 0x7F88'0000u;    // table 3
constexpr Word kInfInfDivNaN = 0x7FA0'0000u;       // table 4
constexpr Word kZeroZeroDivNaN = 0x7FC0'0000u;     // table 5
constexpr std::int64_t kMul = 2;                   // Op < Mul is `ldc 2; ldl Op; gt`
// ldc L0 - L2: the table (6 words) lies before the routine's first three instructions (ajw -12,
// the ldc itself, ldpi: 2 bytes each), 30 bytes back: one nfix.
constexpr std::int64_t kConstantTableDistance = -(6 * 4 + 3 * 2);

void seq(Workspace& ws, std::initializer_list<Instr> instrs) {
  for (Instr i : instrs) ws.op(i);
}
constexpr bool sgt(Word a, Word b) { return static_cast<std::int32_t>(a) > static_cast<std::int32_t>(b); }

struct Two {
  Word first, second;
};
constexpr std::uint64_t join(Word hi, Word lo) { return std::uint64_t{hi} << 32 | lo; }
constexpr Two split(std::uint64_t v) { return {static_cast<Word>(v >> 32), static_cast<Word>(v)}; }
constexpr Two shift_left(Word hi, Word lo, Word n) { return n >= 64 ? Two{0, 0} : split(join(hi, lo) << n); }
constexpr Two shift_right(Word hi, Word lo, Word n) { return n >= 64 ? Two{0, 0} : split(join(hi, lo) >> n); }
// borrow, diff := LONGDIFF (x, y, borrow); carry, sum := LONGSUM (x, y, carry)
constexpr Two long_diff(Word x, Word y, Word borrow) {
  const std::uint64_t d = std::uint64_t{x} - y - (borrow & 1);
  return {static_cast<Word>((d >> 32) & 1), static_cast<Word>(d)};
}
constexpr Two long_sum(Word x, Word y, Word carry) {
  const std::uint64_t s = std::uint64_t{x} + y + (carry & 1);
  return {static_cast<Word>(s >> 32), static_cast<Word>(s)};
}

class Ieee32Op {
 public:
  Ieee32Op(Workspace& ws, Word x, Word mode, Word op, Word yp) : ws_(ws), X(x), RoundMode(mode), Op(op), Yp(yp) {}

  Ieee32Result run() {
    ws_.op(Instr::call, kLibraryCallOffset);
    const t800::CodeOnce once(ws_, "IEEE32OP");
    ws_.op(Instr::ajw, -12);
    ws_.op(Instr::ldc, kConstantTableDistance);  // ldc L0 - L2; ldpi; stl constptr
    seq(ws_, {Instr::ldpi, Instr::stl});
    range_check();
    unpack();
    special_cases();
    evaluate();
    // RESULT Error, Result: ldl Result; ldl Error (A = Error, B = Result); ajw 12; ret
    seq(ws_, {Instr::ldl, Instr::ldl});
    ws_.op(Instr::ajw, 12);
    ws_.op(Instr::ret);
    return {Error, Result};
  }

 private:
  void ldc(std::int64_t k) { ws_.op(Instr::ldc, k); }
  void cj(bool taken) { ws_.cj(taken); }
  void j() { ws_.op(Instr::j); }
  void mint() { ws_.op(Instr::mint); }
  bool op_below_mul() {  // Op < Mul: ldc 2; ldl Op; gt
    ldc(kMul);
    seq(ws_, {Instr::ldl, Instr::gt});
    return sgt(static_cast<Word>(kMul), Op);
  }
  bool op_is(Word k) {  // Op = k: ldl Op; eqc k
    ws_.op(Instr::ldl);
    ws_.op(Instr::eqc, k);
    return Op == k;
  }
  Word sign_of_product() const { return (X ^ Y) & kSign; }
  // (X >< Y) /\ Sign: ldl X; ldl Y; xor; mint; and
  void load_sign_of_product() {
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::xor_});
    mint();
    ws_.op(Instr::and_);
  }
  // (X >< Y) /\ Sign \/ RealInf: ... ldl cp; ldnl 0; or
  void load_signed_infinity() {
    load_sign_of_product();
    seq(ws_, {Instr::ldl, Instr::ldnl, Instr::or_});
  }
  // Ans := constant k of the table: ldl cp; ldnl k; stl Ans
  void ans_from_table(Word value) {
    seq(ws_, {Instr::ldl, Instr::ldnl, Instr::stl});
    Ans = value;
  }
  // Places, hi, lo := NORMALISE (hi, lo): ldl; ldl (or ldc 0); norm; stl; stl; stl
  Word normalise(Word& hi, Word& lo) {
    const std::uint64_t v = join(hi, lo);
    const Word places = v == 0 ? 64 : static_cast<Word>(std::countl_zero(v));
    if (v == 0) ws_.op(Instr::norm_zero);
    else ws_.op_plus(Instr::norm_base, t800::norm_extra(places));
    seq(ws_, {Instr::stl, Instr::stl, Instr::stl});
    const Two n = shift_left(hi, lo, places);
    hi = n.first;
    lo = n.second;
    return places;
  }
  void lshr(Word places) { ws_.op_plus(Instr::lshr_base, t800::long_shift_extra(places)); }
  void lshl(Word places) { ws_.op_plus(Instr::lshl_base, t800::long_shift_extra(places)); }

  // ie32op.occ:79-83. ((Op < 0) OR (Op > 3)) OR ((RoundMode < 0) OR (RoundMode > 3)): each
  // test inverted before its cj to CAUSEERROR (seterr), the last one straight to the SKIP.
  void range_check() {
    const bool bad_op = sgt(0, Op) || sgt(Op, 3);
    const bool bad_mode = sgt(0, RoundMode) || sgt(RoundMode, 3);
    ldc(0);
    seq(ws_, {Instr::ldl, Instr::gt});
    ws_.op(Instr::eqc, 0);
    cj(sgt(0, Op));
    if (!sgt(0, Op)) {
      ws_.op(Instr::ldl);
      ldc(3);
      ws_.op(Instr::gt);
      ws_.op(Instr::eqc, 0);
      cj(sgt(Op, 3));
    }
    if (!bad_op) {
      ldc(0);
      seq(ws_, {Instr::ldl, Instr::gt});
      ws_.op(Instr::eqc, 0);
      cj(sgt(0, RoundMode));
      if (!sgt(0, RoundMode)) {
        ws_.op(Instr::ldl);
        ldc(3);
        ws_.op(Instr::gt);
        cj(!sgt(RoundMode, 3));
      }
    }
    if (bad_op || bad_mode) throw std::invalid_argument("IEEE32OP: Op or RoundMode out of range (CAUSEERROR)");
  }

  // ie32op.occ:87-95
  void unpack() {
    const bool sub = op_is(1);  // IF Op = Sub
    cj(!sub);
    if (sub) {
      mint();  // Y := Yp >< Sign
      seq(ws_, {Instr::ldl, Instr::xor_, Instr::stl, Instr::j});
      Y = Yp ^ kSign;
    } else {
      seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Y := Yp
      Y = Yp;
    }
    // Xexp, Xfrac := SHIFTLEFT (0, X << 1, RealShift): ldc 0; ldl X; dup; bsub; ldc 8; lshl;
    // stl Xfrac; stl Xexp. Then Xfrac := Xfrac >> 1: ldl; ldc 1; shr; stl. The same for Y.
    for (Word* w : {&X, &Y}) {
      ldc(0);
      seq(ws_, {Instr::ldl, Instr::dup, Instr::bsub});
      ldc(kRealShift);
      lshl(kRealShift);
      seq(ws_, {Instr::stl, Instr::stl, Instr::ldl});
      ldc(1);
      ws_.op_plus(Instr::shr_base, 1);
      ws_.op(Instr::stl);
      const Two t = shift_left(0, *w << 1, kRealShift);
      (w == &X ? Xexp : Yexp) = t.first;
      (w == &X ? Xfrac : Yfrac) = t.second >> 1;
    }
    ldc(0);  // Carry := 0
    ws_.op(Instr::stl);
    ldc(0);  // Error := FALSE
    ws_.op(Instr::stl);
    Carry = 0;
    Error = false;
  }

  // ie32op.occ:100-229
  void special_cases() {
    // IF (Xexp <> RealExp) AND (Yexp <> RealExp): ldc 255; ldl Xexp; diff; cj (twice)
    ldc(kRealExp);
    seq(ws_, {Instr::ldl, Instr::diff});
    cj(Xexp == kRealExp);
    if (Xexp != kRealExp) {
      ldc(kRealExp);
      seq(ws_, {Instr::ldl, Instr::diff});
      cj(Yexp == kRealExp);
    }
    if (Xexp != kRealExp && Yexp != kRealExp) {
      normal_or_zeros();
    } else {
      infinities_and_nans();
    }
  }

  void normal_or_zeros() {
    // IF (Xexp <> 0) AND (Yexp <> 0): ldl Xexp; cj; ldl Yexp; cj
    ws_.op(Instr::ldl);
    cj(Xexp == 0);
    if (Xexp != 0) {
      ws_.op(Instr::ldl);
      cj(Yexp == 0);
    }
    if (Xexp != 0 && Yexp != 0) {
      // Carry := 1; Xfrac := Xfrac \/ Sign; Yfrac := Yfrac \/ Sign
      ldc(1);
      ws_.op(Instr::stl);
      for (int i = 0; i < 2; ++i) {
        mint();
        seq(ws_, {Instr::ldl, Instr::or_, Instr::stl});
      }
      j();  // j L11
      Carry = 1;
      Xfrac |= kSign;
      Yfrac |= kSign;
      j();  // L11: j L9
      return;
    }
    // (Xexp \/ Xfrac) = 0: X is zero
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});
    ws_.op(Instr::eqc, 0);
    const bool x_zero = (Xexp | Xfrac) == 0;
    cj(!x_zero);
    if (x_zero) {
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Yexp \/ Yfrac) = 0
      ws_.op(Instr::eqc, 0);
      const bool y_zero = (Yexp | Yfrac) == 0;
      cj(!y_zero);
      if (y_zero) {
        const bool addsub = op_below_mul();
        cj(!addsub);
        if (addsub) {
          ws_.op(Instr::ldl);  // IF RoundMode = RM
          ws_.op(Instr::eqc, 3);
          const bool rm = RoundMode == 3;
          cj(!rm);
          seq(ws_, {Instr::ldl, Instr::ldl, rm ? Instr::or_ : Instr::and_, Instr::stl, Instr::j});
          Ans = rm ? (X | Y) : (X & Y);
          j();  // L18: j L16
        } else {
          const bool mul = op_is(2);
          cj(!mul);
          if (mul) {
            seq(ws_, {Instr::ldl, Instr::ldl, Instr::xor_, Instr::stl, Instr::j});  // Ans := X >< Y
            Ans = X ^ Y;
          } else {
            ans_from_table(kZeroZeroDivNaN);  // Ans := ZeroZeroDivNaN.32; Error := TRUE
            ldc(1);
            seq(ws_, {Instr::stl, Instr::j});
            Error = true;
          }
        }
        j();  // L16: j L14
      } else {
        const bool addsub = op_below_mul();
        cj(!addsub);
        if (addsub) {
          seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := Y
          Ans = Y;
        } else {
          load_sign_of_product();  // Ans := (X >< Y) /\ Sign
          seq(ws_, {Instr::stl, Instr::j});
          Ans = sign_of_product();
        }
      }
      j();  // L14: j L11
      j();  // L11: j L9
      return;
    }
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Yexp \/ Yfrac) = 0: Y is zero
    ws_.op(Instr::eqc, 0);
    const bool y_zero = (Yexp | Yfrac) == 0;
    cj(!y_zero);
    if (y_zero) {
      const bool addsub = op_below_mul();
      cj(!addsub);
      if (addsub) {
        seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := X
        Ans = X;
      } else {
        const bool mul = op_is(2);
        cj(!mul);
        if (mul) {
          load_sign_of_product();
          seq(ws_, {Instr::stl, Instr::j});
          Ans = sign_of_product();
        } else {
          load_signed_infinity();  // Ans := ((X >< Y) /\ Sign) \/ RealInf; Error := TRUE
          ws_.op(Instr::stl);
          ldc(1);
          seq(ws_, {Instr::stl, Instr::j});
          Ans = sign_of_product() | kRealInf;
          Error = true;
        }
      }
      j();  // L23: j L11
      j();  // L11: j L9
      return;
    }
    // TRUE: one or other denormalised. Carry := 1; each operand: leading bit or exponent 1.
    ldc(1);
    ws_.op(Instr::stl);
    Carry = 1;
    for (int i = 0; i < 2; ++i) {
      Word& exp = i == 0 ? Xexp : Yexp;
      Word& frac = i == 0 ? Xfrac : Yfrac;
      ws_.op(Instr::ldl);  // IF exp <> 0
      cj(exp == 0);
      if (exp != 0) {
        mint();
        seq(ws_, {Instr::ldl, Instr::or_, Instr::stl, Instr::j});
        frac |= kSign;
      } else {
        ldc(1);
        seq(ws_, {Instr::stl, Instr::j});
        exp = 1;
      }
    }
    j();  // L28: j L11
    j();  // L11: j L9
  }

  void infinities_and_nans() {
    ldc(1);  // Error := TRUE
    ws_.op(Instr::stl);
    Error = true;
    // IF (Xexp = RealExp) AND (Yexp = RealExp): ldl; eqc 255; cj (twice)
    ws_.op(Instr::ldl);
    ws_.op(Instr::eqc, kRealExp);
    cj(Xexp != kRealExp);
    if (Xexp == kRealExp) {
      ws_.op(Instr::ldl);
      ws_.op(Instr::eqc, kRealExp);
      cj(Yexp != kRealExp);
    }
    if (Xexp == kRealExp && Yexp == kRealExp) {
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Xfrac \/ Yfrac) <> 0
      cj((Xfrac | Yfrac) == 0);
      if ((Xfrac | Yfrac) != 0) {
        seq(ws_, {Instr::ldl, Instr::ldl, Instr::gt});  // Yfrac > Xfrac: the larger NaN
        const bool y_larger = sgt(Yfrac, Xfrac);
        cj(!y_larger);
        seq(ws_, {Instr::ldl, Instr::stl, Instr::j});
        Ans = y_larger ? Y : X;
        // IF Op < Mul SKIP TRUE fix sign: the test inverted (eqc 0), cj past the fix
        const bool addsub = op_below_mul();
        ws_.op(Instr::eqc, 0);
        cj(addsub);
        if (!addsub) {
          // Ans := (Ans /\ (~Sign)) \/ ((X >< Y) /\ Sign): mint; not; ldl Ans; and; ...; or; stl
          mint();
          ws_.op(Instr::not_);
          seq(ws_, {Instr::ldl, Instr::and_});
          load_sign_of_product();
          seq(ws_, {Instr::or_, Instr::stl, Instr::j});
          Ans = (Ans & ~kSign) | sign_of_product();
        }
        j();  // L36: j L32
      } else {
        // (Op < Mul) AND (((X >< Y) /\ Sign) = 0): add/sub of the same infinity
        const bool addsub = op_below_mul();
        cj(!addsub);
        bool same = false;
        if (addsub) {
          load_sign_of_product();
          ws_.op(Instr::eqc, 0);
          same = sign_of_product() == 0;
          cj(!same);
        }
        if (addsub && same) {
          seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := X
          Ans = X;
        } else {
          const bool mul = op_is(2);
          cj(!mul);
          if (mul) {
            load_signed_infinity();
            seq(ws_, {Instr::stl, Instr::j});
            Ans = sign_of_product() | kRealInf;
          } else {
            const bool div = op_is(3);
            cj(!div);
            ans_from_table(div ? kInfInfDivNaN : kAddSubInfInfNaN);
            ws_.op(Instr::j);
            j();  // L39: j L32
          }
        }
      }
      j();  // L32: j L30
      j();  // L30: j L9
      return;
    }
    ws_.op(Instr::ldl);  // Xexp = RealExp
    ws_.op(Instr::eqc, kRealExp);
    cj(Xexp != kRealExp);
    if (Xexp == kRealExp) {
      const bool addsub = op_below_mul();
      cj(!addsub);
      if (addsub) {
        seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := X
        Ans = X;
      } else {
        ws_.op(Instr::ldl);  // Xfrac <> 0: NaN */ finite
        cj(Xfrac == 0);
        if (Xfrac != 0) {
          mint();  // Ans := X >< (Y /\ Sign): mint; ldl Y; and; ldl X; xor; stl
          seq(ws_, {Instr::ldl, Instr::and_, Instr::ldl, Instr::xor_, Instr::stl, Instr::j});
          Ans = X ^ (Y & kSign);
        } else {
          const bool mul = op_is(2);
          cj(!mul);
          if (mul) {
            seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Yexp \/ Yfrac) = 0
            ws_.op(Instr::eqc, 0);
            const bool y_zero = (Yexp | Yfrac) == 0;
            cj(!y_zero);
            if (y_zero) {
              ans_from_table(kZeroInfMulNaN);
              ws_.op(Instr::j);
            } else {
              load_signed_infinity();
              seq(ws_, {Instr::stl, Instr::j});
              Ans = sign_of_product() | kRealInf;
            }
            j();  // L46: j L42
          } else {
            load_signed_infinity();  // div: infinity
            seq(ws_, {Instr::stl, Instr::j});
            Ans = sign_of_product() | kRealInf;
          }
        }
      }
      j();  // L42: j L30
      j();  // L30: j L9
      return;
    }
    ws_.op(Instr::ldl);  // Yfrac <> 0: Y is NaN
    cj(Yfrac == 0);
    if (Yfrac != 0) {
      const bool addsub = op_below_mul();
      cj(!addsub);
      if (addsub) {
        seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := Y
        Ans = Y;
      } else {
        mint();  // Ans := Y >< (X /\ Sign)
        seq(ws_, {Instr::ldl, Instr::and_, Instr::ldl, Instr::xor_, Instr::stl, Instr::j});
        Ans = Y ^ (X & kSign);
      }
      j();  // L49: j L30
      j();  // L30: j L9
      return;
    }
    // TRUE: Y is infinity
    const bool addsub = op_below_mul();
    cj(!addsub);
    if (addsub) {
      seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Ans := Y
      Ans = Y;
    } else {
      const bool mul = op_is(2);
      cj(!mul);
      if (mul) {
        seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Xexp \/ Xfrac) = 0
        ws_.op(Instr::eqc, 0);
        const bool x_zero = (Xexp | Xfrac) == 0;
        cj(!x_zero);
        if (x_zero) {
          ans_from_table(kZeroInfMulNaN);
          ws_.op(Instr::j);
        } else {
          load_signed_infinity();
          seq(ws_, {Instr::stl, Instr::j});
          Ans = sign_of_product() | kRealInf;
        }
        j();  // L54: j L51
      } else {
        load_sign_of_product();  // div: zero
        seq(ws_, {Instr::stl, Instr::j});
        Ans = sign_of_product();
      }
    }
    j();  // L51: j L30
    j();  // L30: j L9
  }

  // ie32op.occ:233-421
  void evaluate() {
    ws_.op(Instr::ldl);  // IF Carry = 0
    ws_.op(Instr::eqc, 0);
    cj(Carry != 0);
    if (Carry == 0) {
      seq(ws_, {Instr::ldl, Instr::stl, Instr::j});  // Result := Ans
      Result = Ans;
      return;
    }
    const bool addsub = op_below_mul();
    cj(!addsub);
    if (addsub) add_sub();
    else mul_div();
    j();  // L58 (from L65 or L85)
    round_and_pack();
    j();  // L88: j L56
  }

  void add_sub() {
    // Places := Xexp - Yexp
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
    Places = Xexp - Yexp;
    const auto places = static_cast<std::int32_t>(Places);
    // Align fractions: IF Places = 0 / > BitsPerWord / > 0 / < -BitsPerWord / TRUE
    ws_.op(Instr::ldl);
    ws_.op(Instr::eqc, 0);
    cj(places != 0);
    if (places == 0) {
      ldc(0);
      seq(ws_, {Instr::stl, Instr::j});  // Guard := 0
      Guard = 0;
    } else {
      ws_.op(Instr::ldl);
      ldc(kBitsPerWord);
      ws_.op(Instr::gt);
      cj(!(places > 32));
      if (places > 32) {
        ldc(0);  // Yfrac := 0; Guard := 1
        ws_.op(Instr::stl);
        ldc(1);
        seq(ws_, {Instr::stl, Instr::j});
        Yfrac = 0;
        Guard = 1;
      } else {
        ws_.op(Instr::ldl);
        ldc(0);
        ws_.op(Instr::gt);
        cj(!(places > 0));
        if (places > 0) {
          // Yfrac, Guard := SHIFTRIGHT (Yfrac, 0, Places): ldl Yfrac; ldc 0; ldl Places; lshr
          ws_.op(Instr::ldl);
          ldc(0);
          ws_.op(Instr::ldl);
          lshr(Places);
          seq(ws_, {Instr::stl, Instr::stl, Instr::j});
          const Two t = shift_right(Yfrac, 0, Places);
          Yfrac = t.first;
          Guard = t.second;
        } else {
          ldc(-static_cast<std::int64_t>(kBitsPerWord));  // Places < (-BitsPerWord): ldc -32; ldl; gt
          seq(ws_, {Instr::ldl, Instr::gt});
          cj(!(places < -32));
          if (places < -32) {
            ldc(0);  // Xfrac := 0; Guard := 1; Xexp := Yexp
            ws_.op(Instr::stl);
            ldc(1);
            seq(ws_, {Instr::stl, Instr::ldl, Instr::stl, Instr::j});
            Xfrac = 0;
            Guard = 1;
            Xexp = Yexp;
          } else {
            // Xfrac, Guard := SHIFTRIGHT (Xfrac, 0, -Places): ldl; ldc 0; ldl; not; adc 1; lshr
            ws_.op(Instr::ldl);
            ldc(0);
            seq(ws_, {Instr::ldl, Instr::not_});
            ws_.op(Instr::adc, 1);
            const auto n = static_cast<Word>(-places);
            lshr(n);
            seq(ws_, {Instr::stl, Instr::stl, Instr::ldl, Instr::stl, Instr::j});  // ...; Xexp := Yexp
            const Two t = shift_right(Xfrac, 0, n);
            Xfrac = t.first;
            Guard = t.second;
            Xexp = Yexp;
          }
        }
      }
    }
    // IF ((X >< Y) /\ Sign) = 0: add magnitudes
    load_sign_of_product();
    ws_.op(Instr::eqc, 0);
    const bool same_sign = sign_of_product() == 0;
    cj(!same_sign);
    if (same_sign) {
      mint();  // Ans := X /\ Sign
      seq(ws_, {Instr::ldl, Instr::and_, Instr::stl});
      Ans = X & kSign;
      ldc(0);  // Carry, Xfrac := LONGSUM (Xfrac, Yfrac, 0)
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::lsum, Instr::stl, Instr::stl});
      Two s = long_sum(Xfrac, Yfrac, 0);
      Carry = s.first;
      Xfrac = s.second;
      ws_.op(Instr::ldl);  // IF Carry <> 0
      cj(Carry == 0);
      if (Carry != 0) {
        ws_.op(Instr::ldl);  // Xexp := Xexp + 1
        ws_.op(Instr::adc, 1);
        ws_.op(Instr::stl);
        Xexp += 1;
        ldc(kRealExp);  // IF Xexp = RealExp SKIP: inverted, ldc 255; ldl Xexp; diff; cj
        seq(ws_, {Instr::ldl, Instr::diff});
        cj(Xexp == kRealExp);
        if (Xexp != kRealExp) {
          // Xfrac, Guard := SHIFTRIGHT (Xfrac, Guard, 1); Xfrac := Xfrac \/ Sign
          seq(ws_, {Instr::ldl, Instr::ldl});
          ldc(1);
          lshr(1);
          seq(ws_, {Instr::stl, Instr::stl});
          mint();
          seq(ws_, {Instr::ldl, Instr::or_, Instr::stl, Instr::j});
          s = shift_right(Xfrac, Guard, 1);
          Xfrac = s.first | kSign;
          Guard = s.second;
        }
        j();  // L69: j L67
      } else {
        ws_.op(Instr::ldl);  // Xexp = 1
        ws_.op(Instr::eqc, 1);
        cj(Xexp != 1);
        if (Xexp == 1) {
          mint();  // IF (Xfrac /\ Sign) = 0
          seq(ws_, {Instr::ldl, Instr::and_});
          ws_.op(Instr::eqc, 0);
          const bool still = (Xfrac & kSign) == 0;
          cj(!still);
          if (still) {
            ldc(0);  // Xexp := 0
            seq(ws_, {Instr::stl, Instr::j});
            Xexp = 0;
          }
          j();  // L71: j L67
        }
      }
      j();  // L67: j L65
      return;
    }
    // Subtract magnitudes. Carry, Guard := LONGDIFF (0, Guard, 0)
    ldc(0);
    ldc(0);
    seq(ws_, {Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
    Two d = long_diff(0, Guard, 0);
    Carry = d.first;
    Guard = d.second;
    // Places, Ans := LONGDIFF (Xfrac, Yfrac, Carry)
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
    d = long_diff(Xfrac, Yfrac, Carry);
    Places = d.first;
    Ans = d.second;
    ws_.op(Instr::ldl);  // IF Places = 0
    ws_.op(Instr::eqc, 0);
    cj(Places != 0);
    if (Places == 0) {
      seq(ws_, {Instr::ldl, Instr::stl});  // Xfrac := Ans; Ans := X /\ Sign
      mint();
      seq(ws_, {Instr::ldl, Instr::and_, Instr::stl, Instr::j});
      Xfrac = Ans;
      Ans = X & kSign;
    } else {
      // Carry, Xfrac := LONGDIFF (Yfrac, Xfrac, Carry); Ans := Y /\ Sign
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::ldl, Instr::ldiff, Instr::stl, Instr::stl});
      mint();
      seq(ws_, {Instr::ldl, Instr::and_, Instr::stl, Instr::j});
      d = long_diff(Yfrac, Xfrac, Carry);
      Carry = d.first;
      Xfrac = d.second;
      Ans = Y & kSign;
    }
    // IF (Xfrac /\ Sign) <> 0 SKIP: inverted, mint; ldl; and; eqc 0; cj to the end
    mint();
    seq(ws_, {Instr::ldl, Instr::and_});
    ws_.op(Instr::eqc, 0);
    const bool normalised = (Xfrac & kSign) != 0;
    cj(normalised);
    if (!normalised) {
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Xfrac \/ Guard) = 0
      ws_.op(Instr::eqc, 0);
      const bool zero = (Xfrac | Guard) == 0;
      cj(!zero);
      if (zero) {
        ws_.op(Instr::ldl);  // IF RoundMode = RM: Ans := Sign, TRUE Ans := 0
        ws_.op(Instr::eqc, 3);
        const bool rm = RoundMode == 3;
        cj(!rm);
        if (rm) mint();
        else ldc(0);
        seq(ws_, {Instr::stl, Instr::j});
        Ans = rm ? kSign : 0;
        ldc(0);  // Xexp := 0
        seq(ws_, {Instr::stl, Instr::j});
        Xexp = 0;
      } else {
        ws_.op(Instr::ldl);  // Xexp > 1
        ldc(1);
        ws_.op(Instr::gt);
        const bool above = sgt(Xexp, 1);
        cj(!above);
        if (above) {
          seq(ws_, {Instr::ldl, Instr::ldl});  // Places, Xfrac, Guard := NORMALISE (Xfrac, Guard)
          Places = normalise(Xfrac, Guard);
          seq(ws_, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});  // Xexp := Xexp - Places
          Xexp -= Places;
          ws_.op(Instr::ldl);  // IF Xexp > 0 SKIP: inverted
          ldc(0);
          ws_.op(Instr::gt);
          ws_.op(Instr::eqc, 0);
          const bool normal = sgt(Xexp, 0);
          cj(normal);
          if (!normal) {
            // Xfrac, Guard := SHIFTRIGHT (Xfrac, Guard, 1 - Xexp): ldl Xfrac; ldc 1; ldl Xexp;
            // sub; ldl Guard; rev; lshr; stl; stl. Xexp := 0
            ws_.op(Instr::ldl);
            ldc(1);
            seq(ws_, {Instr::ldl, Instr::sub, Instr::ldl, Instr::rev});
            const Word n = 1 - Xexp;
            lshr(n);
            seq(ws_, {Instr::stl, Instr::stl});
            ldc(0);
            seq(ws_, {Instr::stl, Instr::j});
            const Two t = shift_right(Xfrac, Guard, n);
            Xfrac = t.first;
            Guard = t.second;
            Xexp = 0;
          }
          j();  // L80: j L75
        } else {
          ldc(0);  // already denormalised: Xexp := 0
          seq(ws_, {Instr::stl, Instr::j});
          Xexp = 0;
        }
      }
    }
    j();  // L75: j L65
  }

  void mul_div() {
    load_sign_of_product();  // Ans := (X >< Y) /\ Sign
    ws_.op(Instr::stl);
    Ans = sign_of_product();
    const bool mul = op_is(2);
    cj(!mul);
    if (mul) {
      // Xfrac, Guard := LONGPROD (Xfrac, Yfrac, 0): ldc 0; ldl Yfrac; ldl Xfrac; lmul; stl; stl
      ldc(0);
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::lmul, Instr::stl, Instr::stl});
      const Two p = split(std::uint64_t{Xfrac} * Yfrac);
      Xfrac = p.first;
      Guard = p.second;
      // Xexp := (Xexp + Yexp) + (1 - RealXcess): ldl; ldl; add; adc -126; stl
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::add});
      ws_.op(Instr::adc, 1 - static_cast<std::int64_t>(kRealXcess));
      seq(ws_, {Instr::stl, Instr::j});
      Xexp = Xexp + Yexp + (1 - kRealXcess);
    } else {
      // Places, Yfrac, Carry := NORMALISE (Yfrac, 0); Yexp := Yexp - Places
      ws_.op(Instr::ldl);
      ldc(0);
      Word zero = 0;
      Places = normalise(Yfrac, zero);
      Carry = zero;
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
      Yexp -= Places;
      // Places, Xfrac, Carry := NORMALISE (Xfrac, 0)
      ws_.op(Instr::ldl);
      ldc(0);
      zero = 0;
      Places = normalise(Xfrac, zero);
      Carry = zero;
      // Xfrac, Carry := LONGDIV (Xfrac >> 1, 0, Yfrac): ldl; ldc 1; shr; ldc 0; ldl; ldiv
      ws_.op(Instr::ldl);
      ldc(1);
      ws_.op_plus(Instr::shr_base, 1);
      ldc(0);
      seq(ws_, {Instr::ldl, Instr::ldiv, Instr::stl, Instr::stl});
      const std::uint64_t dividend = join(Xfrac >> 1, 0);
      Xfrac = static_cast<Word>(dividend / Yfrac);
      Carry = static_cast<Word>(dividend % Yfrac);
      ws_.op(Instr::ldl);  // IF Carry = 0 Guard := 0 TRUE Guard := 1
      ws_.op(Instr::eqc, 0);
      cj(Carry != 0);
      ldc(Carry == 0 ? 0 : 1);
      seq(ws_, {Instr::stl, Instr::j});
      Guard = Carry == 0 ? 0 : 1;
      // Xexp := (Xexp - Yexp) + (RealXcess - Places): ldl; ldl; sub; ldc 127; ldl; sub; add; stl
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::sub});
      ldc(kRealXcess);
      seq(ws_, {Instr::ldl, Instr::sub, Instr::add, Instr::stl, Instr::j});
      Xexp = (Xexp - Yexp) + (kRealXcess - Places);
    }
    // Places, Xfrac, Guard := NORMALISE (Xfrac, Guard); Xexp := Xexp - Places
    seq(ws_, {Instr::ldl, Instr::ldl});
    Places = normalise(Xfrac, Guard);
    seq(ws_, {Instr::ldl, Instr::ldl, Instr::sub, Instr::stl});
    Xexp -= Places;
    // IF Xexp >= RealExp SKIP; Xexp > 0 SKIP: ldc 255; ldl Xexp; gt; cj end; ldl Xexp; ldc 0;
    // gt; eqc 0; cj end; TRUE denormalised
    ldc(kRealExp);
    seq(ws_, {Instr::ldl, Instr::gt});
    const bool overflow = !sgt(kRealExp, Xexp);
    cj(overflow);
    if (overflow) return;  // L85: j L58
    ws_.op(Instr::ldl);
    ldc(0);
    ws_.op(Instr::gt);
    ws_.op(Instr::eqc, 0);
    const bool normal = sgt(Xexp, 0);
    cj(normal);
    if (normal) return;
    // Places := 1 - Xexp
    ldc(1);
    seq(ws_, {Instr::ldl, Instr::sub, Instr::stl});
    Places = 1 - Xexp;
    ws_.op(Instr::ldl);  // IF Places > BitsPerWord
    ldc(kBitsPerWord);
    ws_.op(Instr::gt);
    const bool far = sgt(Places, kBitsPerWord);
    cj(!far);
    if (far) {
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_, Instr::stl});  // Guard := Guard \/ Xfrac
      ldc(0);                                                      // Xfrac := 0
      seq(ws_, {Instr::stl, Instr::j});
      Guard |= Xfrac;
      Xfrac = 0;
    } else {
      seq(ws_, {Instr::ldl, Instr::stl});  // Carry := Guard
      Carry = Guard;
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::ldl});  // Xfrac, Guard := SHIFTRIGHT (Xfrac, Guard, Places)
      lshr(Places);
      seq(ws_, {Instr::stl, Instr::stl});
      const Two t = shift_right(Xfrac, Guard, Places);
      Xfrac = t.first;
      Guard = t.second;
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_, Instr::stl, Instr::j});  // Guard := Carry \/ Guard
      Guard |= Carry;
    }
    ldc(0);  // Xexp := 0
    seq(ws_, {Instr::stl, Instr::j});
    Xexp = 0;
  }

  // The RM/RP/RZ truncation test, ((RoundMode = RM) AND (Ans = 0)) OR (((RoundMode = RP) AND
  // (Ans <> 0)) OR (RoundMode = RZ)), as occ21 chains it: RM: ldl; eqc 3; cj; ldl Ans; cj,
  // RP: ldl; eqc 2; cj; ldl Ans; eqc 0; cj, RZ: ldl RoundMode; [eqc 0;] cj. `rz_eqc`: the RZ
  // test of line 412 has its eqc 0 (it jumps to the branch after), that of line 400 not.
  bool truncates(bool rz_eqc) {
    ws_.op(Instr::ldl);
    ws_.op(Instr::eqc, 3);
    cj(RoundMode != 3);
    if (RoundMode == 3) {
      ws_.op(Instr::ldl);
      cj(Ans == 0);
      if (Ans == 0) return true;
    }
    ws_.op(Instr::ldl);
    ws_.op(Instr::eqc, 2);
    cj(RoundMode != 2);
    if (RoundMode == 2) {
      ws_.op(Instr::ldl);
      ws_.op(Instr::eqc, 0);
      cj(Ans != 0);
      if (Ans != 0) return true;
    }
    ws_.op(Instr::ldl);
    if (rz_eqc) {
      ws_.op(Instr::eqc, 0);
      cj(RoundMode != 0);
    } else {
      cj(RoundMode == 0);
    }
    return RoundMode == 0;
  }

  // ie32op.occ:382-420
  void round_and_pack() {
    ldc(kRealExp);  // IF Xexp < RealExp: ldc 255; ldl Xexp; gt
    seq(ws_, {Instr::ldl, Instr::gt});
    const bool in_range = sgt(kRealExp, Xexp);
    cj(!in_range);
    if (in_range) {
      ldc(kRealExp);  // Places := Xfrac /\ RealExp
      seq(ws_, {Instr::ldl, Instr::and_, Instr::stl});
      Places = Xfrac & kRealExp;
      // Xexp, Xfrac := SHIFTRIGHT (Xexp, Xfrac << 1, RealShift + 1): ldl Xexp; ldl Xfrac; dup;
      // bsub; ldc 9; lshr; stl Xfrac; stl Xexp
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::dup, Instr::bsub});
      ldc(kRealShift + 1);
      lshr(kRealShift + 1);
      seq(ws_, {Instr::stl, Instr::stl});
      const Two t = shift_right(Xexp, Xfrac << 1, kRealShift + 1);
      Xexp = t.first;
      Xfrac = t.second;
      ws_.op(Instr::ldl);  // IF RoundMode = RN
      ws_.op(Instr::eqc, 1);
      cj(RoundMode != 1);
      if (RoundMode == 1) {
        ldc(kRealRBit);  // (Places /\ RealRBit) = 0: SKIP, inverted (ldc 128; ldl; and; cj)
        seq(ws_, {Instr::ldl, Instr::and_});
        const bool round_bit = (Places & kRealRBit) != 0;
        cj(!round_bit);
        if (round_bit) {
          // ((Guard \/ (Places /\ RealXcess)) \/ (Xfrac /\ 1)) = 0: SKIP
          ldc(kRealXcess);
          seq(ws_, {Instr::ldl, Instr::and_, Instr::ldl, Instr::or_});
          ldc(1);
          seq(ws_, {Instr::ldl, Instr::and_, Instr::or_});
          const bool up = ((Guard | (Places & kRealXcess)) | (Xfrac & 1)) != 0;
          cj(!up);
          if (up) {
            ws_.op(Instr::ldl);  // Xfrac := Xfrac + 1
            ws_.op(Instr::adc, 1);
            seq(ws_, {Instr::stl, Instr::j});
            Xfrac += 1;
          }
        }
        j();  // L92: j L90
      } else if (!truncates(false)) {
        seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_});  // (Places \/ Guard) = 0: SKIP
        const bool up = (Places | Guard) != 0;
        cj(!up);
        if (up) {
          ws_.op(Instr::ldl);
          ws_.op(Instr::adc, 1);
          seq(ws_, {Instr::stl, Instr::j});
          Xfrac += 1;
        }
        j();  // L95: j L90
      }
      // Error := (Xfrac = RealInf): ldl cp; ldnl 0; ldl Xfrac; diff; eqc 0; stl Error
      seq(ws_, {Instr::ldl, Instr::ldnl, Instr::ldl, Instr::diff});
      ws_.op(Instr::eqc, 0);
      ws_.op(Instr::stl);
      Error = Xfrac == kRealInf;
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::or_, Instr::stl, Instr::j});  // Result := Ans \/ Xfrac
      Result = Ans | Xfrac;
      return;
    }
    if (truncates(true)) {
      // Result := Ans \/ BiggestFinite; Error := TRUE
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::ldnl, Instr::or_, Instr::stl});
      Result = Ans | kBiggestFinite;
    } else {
      // Result := Ans \/ RealInf; Error := TRUE
      seq(ws_, {Instr::ldl, Instr::ldl, Instr::ldnl, Instr::or_, Instr::stl});
      Result = Ans | kRealInf;
    }
    ldc(1);
    seq(ws_, {Instr::stl, Instr::j});
    Error = true;
  }

  Workspace& ws_;
  Word X, RoundMode, Op, Yp;
  Word Y = 0, Xexp = 0, Xfrac = 0, Yexp = 0, Yfrac = 0, Carry = 0, Guard = 0, Places = 0, Ans = 0, Result = 0;
  bool Error = false;
};

}  // namespace

Ieee32Result ieee32_op(Workspace& ws, std::uint32_t x, RoundMode mode, Ieee32Operation op, std::uint32_t y) {
  return Ieee32Op(ws, x, static_cast<Word>(mode), static_cast<Word>(op), y).run();
}

t800::Fp<float> real32_op_body(Workspace& caller, float x, Ieee32Operation op, float y) {
  // REAL32OP (r32op.occ:52-62), occ21-asm: ajw -3; ldl Y; stl 0 (IEEE32OP's fourth
  // parameter); ldl Op; ldc RN; ldl X; call IEEE32OP; stl dummy; stl answer; ldlp answer;
  // fpldnlsn; ajw 3; ret.
  caller.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(caller, "REAL32OP");
  caller.op(Instr::ajw, -3);
  seq(caller, {Instr::ldl, Instr::stl, Instr::ldl});
  caller.op(Instr::ldc, static_cast<std::int64_t>(RoundMode::nearest));
  caller.op(Instr::ldl);
  const Ieee32Result r = ieee32_op(caller, std::bit_cast<Word>(x), RoundMode::nearest, op, std::bit_cast<Word>(y));
  seq(caller, {Instr::stl, Instr::stl, Instr::ldlp, Instr::fpldnlsn});
  caller.op(Instr::ajw, 3);
  caller.op(Instr::ret);
  return t800::Fp<float>(caller, std::bit_cast<float>(r.result), 1);
}

t800::Fp<float> real32_op(Workspace& caller, const t800::Real32& x, Ieee32Operation op, const t800::Real32& y) {
  caller.op(Instr::ldl, y.slot());
  caller.op(Instr::ldc, static_cast<std::int64_t>(op));
  caller.op(Instr::ldl, x.slot());
  return real32_op_body(caller, x.value(), op, y.value());
}

}  // namespace t800emu::kernels::inmos_library
