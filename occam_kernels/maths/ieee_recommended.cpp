// COPYSIGN, LOGB, NEXTAFTER, SCALEB and their REAL64 twins: each routine's code as occ21-asm
// prints it for the library's own source file (forall/*.occ, compiled for the T8 in HALT mode),
// charged instruction by instruction along the branch the operands' bits take. Slot numbers
// are occ21's (all below 16); `cj L` jumps when A is 0. The REAL arguments are worked on through
// RETYPES as their bit patterns, with `gt` a signed comparison, as the library does.
#include "occam_kernels/maths/ieee_recommended.hpp"

#include <bit>
#include <cstdint>
#include <initializer_list>

#include "emulator/t800/cost_table.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels {

namespace {

using t800::Cost;
using t800::Instr;
using t800::Workspace;
using inmos_library::kLibraryCallOffset;
using U = std::uint32_t;

struct I {
  Instr op;
  std::int64_t operand = 0;
};
void seq(Workspace& ws, std::initializer_list<I> code) {
  for (const I& i : code) ws.op(i.op, i.operand);
}
// ldc 8; lshl (8 + 3 cycles beyond the base row: §2b)
void lshl(Workspace& ws, U places) {
  ws.op(Instr::ldc, places);
  ws.op_plus(Instr::lshl_base, t800::long_shift_extra(places));
}
// X := Y of a REAL64 by reference: ldl Y; ldlp X; ldc 8; move (2w + 8, w = 2)
void move_double(Workspace& ws, std::int64_t from, std::int64_t to) {
  seq(ws, {{Instr::ldl, from}, {Instr::ldlp, to}, {Instr::ldc, 8}});
  ws.charge(Cost::of(Instr::move_base) + Cost::copy(2));
}

// The routine's frame: the call, its code counted once, its ajw (none for a frame of no locals).
struct Routine {
  Workspace ws;
  t800::CodeOnce once;
  std::int64_t locals;
  Routine(Workspace& caller, std::string_view name, std::int64_t locals_words)
      : ws(Workspace::SameProcess{}, caller), once((caller.op(Instr::call, kLibraryCallOffset), ws), name), locals(locals_words) {
    if (locals != 0) ws.op(Instr::ajw, -locals);
  }
  // RESULT X: ldlp X; fpldnlsn/fpldnldb; ajw; ret, the result on the caller's FPU stack
  template <class F>
  t800::Fp<F> leave(Workspace& caller, std::int64_t x_slot, F value) {
    if (x_slot >= 0) seq(ws, {{Instr::ldlp, x_slot}, {std::is_same_v<F, float> ? Instr::fpldnlsn : Instr::fpldnldb}});
    if (locals != 0) ws.op(Instr::ajw, locals);
    ws.op(Instr::ret);
    return t800::Fp<F>(caller, value, 1);
  }
};

constexpr U kSign = 0x8000'0000u;
U bits(float v) { return std::bit_cast<U>(v); }
float real32(U v) { return std::bit_cast<float>(v); }
U hi(double v) { return static_cast<U>(std::bit_cast<std::uint64_t>(v) >> 32); }
U lo(double v) { return static_cast<U>(std::bit_cast<std::uint64_t>(v)); }
double real64(U h, U l) { return std::bit_cast<double>(std::uint64_t{h} << 32 | l); }
bool signed_gt(U b, U a) { return static_cast<std::int32_t>(b) > static_cast<std::int32_t>(a); }

}  // namespace

// rcpysign.occ: X := (Z /\ (MOSTNEG INT32)) \/ (Y /\ (~(MOSTNEG INT32))). No ajw: Y, Z are the
// call's saved A and B (slots 1, 2), X its saved C (slot 3).
t800::Fp<float> COPYSIGN_body(Workspace& caller, float y, float z) {
  Routine r(caller, "COPYSIGN", 0);
  seq(r.ws, {{Instr::mint}, {Instr::ldl, 2}, {Instr::and_}, {Instr::mint}, {Instr::not_}, {Instr::ldl, 1}, {Instr::and_},
             {Instr::or_}, {Instr::stl, 3}});
  return r.leave(caller, 3, real32((bits(z) & kSign) | (bits(y) & ~kSign)));
}

// dcpysign.occ: X[hi] := (Z[hi] /\ SignBit) \/ (Y[hi] /\ (~SignBit)); X[lo] := Y[lo].
t800::Fp<double> DCOPYSIGN_body(Workspace& caller, double y, double z) {
  Routine r(caller, "DCOPYSIGN", 2);
  seq(r.ws, {{Instr::mint}, {Instr::ldl, 4}, {Instr::ldnl, 1}, {Instr::and_}, {Instr::mint}, {Instr::not_}, {Instr::ldl, 3},
             {Instr::ldnl, 1}, {Instr::and_}, {Instr::or_}, {Instr::stl, 1}, {Instr::ldl, 3}, {Instr::ldnl, 0}, {Instr::stl, 0}});
  return r.leave(caller, 0, real64((hi(z) & kSign) | (hi(y) & ~kSign), lo(y)));
}

// rlogb.occ: exp, frac := SHIFTLEFT (0, Y << 1, RealShift); then the IF on zero, finite,
// infinity, NaN. Frame: X.int 0, $temp3 1, Iptr 2, Y 3, exp 4, frac 5.
t800::Fp<float> LOGB_body(Workspace& caller, float y) {
  Routine r(caller, "LOGB", 2);
  Workspace& ws = r.ws;
  const U Y = bits(y);
  const U exp = (Y << 1) >> 24, frac = Y << 9;
  seq(ws, {{Instr::ldc, 0}, {Instr::ldl, 3}, {Instr::dup}, {Instr::bsub}});
  lshl(ws, 8);
  seq(ws, {{Instr::stl, 5}, {Instr::stl, 4}, {Instr::ldl, 3}, {Instr::dup}, {Instr::bsub}, {Instr::eqc, 0}});  // (Y << 1) = 0
  float x = 0;
  ws.cj(Y << 1 != 0);
  if (Y << 1 == 0) {
    seq(ws, {{Instr::ldc, -8388608}, {Instr::stl, 0}, {Instr::j}});  // X.int := RealInf \/ (MOSTNEG INT): -inf
    x = real32(0xFF80'0000u);
  } else {
    seq(ws, {{Instr::ldc, 255}, {Instr::ldl, 4}, {Instr::diff}});  // exp <> RealExp
    ws.cj(exp == 255);
    if (exp != 255) {
      // X := REAL32 ROUND (exp - Bias): ldl exp; adc -127; stl $temp3; ldlp $temp3; fpi32tor32; ldlp X; fpstnlsn
      seq(ws, {{Instr::ldl, 4}, {Instr::adc, -127}, {Instr::stl, 1}, {Instr::ldlp, 1}, {Instr::fpi32tor32}, {Instr::ldlp, 0},
               {Instr::fpstnlsn}, {Instr::j}});
      x = static_cast<float>(static_cast<std::int32_t>(exp) - 127);
    } else {
      seq(ws, {{Instr::ldl, 5}, {Instr::eqc, 0}});  // frac = 0
      ws.cj(frac != 0);
      if (frac == 0) {
        ws.charge(t800::detail::kConstantAddress);  // X.int := RealInf, from the constant table
        seq(ws, {{Instr::ldnl, 0}, {Instr::stl, 0}, {Instr::j}});
        x = real32(0x7F80'0000u);
      } else {
        seq(ws, {{Instr::ldl, 3}, {Instr::stl, 0}, {Instr::j}});  // NaN: X.int := Y
        x = y;
      }
    }
  }
  return r.leave(caller, 0, x);
}

// dlogb.occ, the same on Y[hi] and Y[lo]. Frame: X.int 0-1, $temp3 2, Iptr 3, Y 4 (a pointer),
// exp 5, frac 6.
t800::Fp<double> DLOGB_body(Workspace& caller, double y) {
  Routine r(caller, "DLOGB", 3);
  Workspace& ws = r.ws;
  const U H = hi(y), L = lo(y);
  const U exp = (H << 1) >> 21, frac = H << 12;
  seq(ws, {{Instr::ldc, 0}, {Instr::ldl, 4}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}});
  lshl(ws, 11);
  seq(ws, {{Instr::stl, 6}, {Instr::stl, 5}});
  // ((Y[hi] << 1) \/ Y[lo]) = 0
  seq(ws, {{Instr::ldl, 4}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}, {Instr::ldl, 4}, {Instr::ldnl, 0}, {Instr::or_}, {Instr::eqc, 0}});
  const bool zero = ((H << 1) | L) == 0;
  double x = 0;
  ws.cj(!zero);
  if (zero) {
    seq(ws, {{Instr::ldc, -1048576}, {Instr::stl, 1}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j}});  // -inf
    x = real64(0xFFF0'0000u, 0);
  } else {
    seq(ws, {{Instr::ldc, 2047}, {Instr::ldl, 5}, {Instr::diff}});  // exp <> DRealExp
    ws.cj(exp == 2047);
    if (exp != 2047) {
      seq(ws, {{Instr::ldl, 5}, {Instr::adc, -1023}, {Instr::stl, 2}, {Instr::ldlp, 2}, {Instr::fpi32tor64}, {Instr::ldlp, 0},
               {Instr::fpstnldb}, {Instr::j}});
      x = static_cast<double>(static_cast<std::int32_t>(exp) - 1023);
    } else {
      seq(ws, {{Instr::ldl, 6}, {Instr::eqc, 0}});  // (frac = 0) AND (Y[lo] = 0)
      ws.cj(frac != 0);
      bool infinite = false;
      if (frac == 0) {
        seq(ws, {{Instr::ldl, 4}, {Instr::ldnl, 0}, {Instr::eqc, 0}});
        ws.cj(L != 0);
        infinite = L == 0;
      }
      if (infinite) {
        ws.charge(t800::detail::kConstantAddress);  // X.int[hi] := DRealInf; X.int[lo] := 0
        seq(ws, {{Instr::ldnl, 0}, {Instr::stl, 1}, {Instr::ldc, 0}, {Instr::stl, 0}, {Instr::j}});
        x = real64(0x7FF0'0000u, 0);
      } else {
        move_double(ws, 4, 0);  // NaN: X.int := Y
        ws.op(Instr::j);
        x = y;
      }
    }
  }
  return r.leave(caller, 0, x);
}

// rnxtaftr.occ V1.4. Frame: X 0, frac2 1, exp2 2, frac1 3, Iptr 4, Y 5, Z 6, exp1 7.
t800::Fp<float> NEXTAFTER_body(Workspace& caller, float y, float z) {
  Routine r(caller, "NEXTAFTER", 4);
  Workspace& ws = r.ws;
  const U Y = bits(y), Z = bits(z);
  const U exp1 = (Y << 1) >> 24, frac1 = Y << 9, exp2 = (Z << 1) >> 24, frac2 = Z << 9;
  for (const std::int64_t slot : {5, 6}) {  // expN, fracN := SHIFTLEFT (0, (Y << 1), RealShift)
    seq(ws, {{Instr::ldc, 0}, {Instr::ldl, slot}, {Instr::dup}, {Instr::bsub}});
    lshl(ws, 8);
    seq(ws, {{Instr::stl, slot == 5 ? 3 : 1}, {Instr::stl, slot == 5 ? 7 : 2}});
  }
  // (exp = RealExp) AND (frac <> 0): ldl exp; eqc 255; cj; ldl frac; cj
  const auto is_nan = [&ws](std::int64_t exp_slot, U e, std::int64_t frac_slot, U f) {
    seq(ws, {{Instr::ldl, exp_slot}, {Instr::eqc, 255}});
    ws.cj(e != 255);
    if (e != 255) return false;
    ws.op(Instr::ldl, frac_slot);
    ws.cj(f == 0);
    return f != 0;
  };
  const auto result = [&ws](std::initializer_list<I> code, int jumps) {  // X := ...; j to each enclosing IF's end
    seq(ws, code);
    for (int i = 0; i < jumps; ++i) ws.op(Instr::j);
  };
  U x = 0;
  if (is_nan(7, exp1, 3, frac1)) {
    if (is_nan(2, exp2, 1, frac2)) {
      seq(ws, {{Instr::ldl, 3}, {Instr::ldl, 1}, {Instr::gt}});  // frac1 > frac2
      const bool larger = signed_gt(frac1, frac2);
      ws.cj(!larger);
      result({{Instr::ldl, larger ? 5 : 6}, {Instr::stl, 0}}, 3);
      x = larger ? Y : Z;
    } else {
      result({{Instr::ldl, 5}, {Instr::stl, 0}}, 2);
      x = Y;
    }
  } else if (is_nan(2, exp2, 1, frac2)) {
    result({{Instr::ldl, 6}, {Instr::stl, 0}}, 1);
    x = Z;
  } else {
    seq(ws, {{Instr::ldl, 5}, {Instr::dup}, {Instr::bsub}, {Instr::eqc, 0}});  // (Y << 1) = 0
    ws.cj(Y << 1 != 0);
    if (Y << 1 == 0) {
      seq(ws, {{Instr::ldl, 6}, {Instr::dup}, {Instr::bsub}, {Instr::eqc, 0}});  // (Z << 1) = 0
      ws.cj(Z << 1 != 0);
      if (Z << 1 == 0) {
        result({{Instr::ldl, 5}, {Instr::stl, 0}}, 2);
        x = Y;
      } else {
        seq(ws, {{Instr::mint}, {Instr::ldl, 6}, {Instr::and_}, {Instr::eqc, 0}});  // (Z /\ (MOSTNEG INT)) = 0
        const bool positive = (Z & kSign) == 0;
        ws.cj(!positive);
        if (positive) result({{Instr::ldc, 1}, {Instr::stl, 0}}, 2);
        else result({{Instr::mint}, {Instr::adc, 1}, {Instr::stl, 0}}, 2);
        x = positive ? 1u : kSign + 1;
      }
    } else {
      seq(ws, {{Instr::mint}, {Instr::ldl, 5}, {Instr::and_}, {Instr::eqc, 0}});  // (Y /\ (MOSTNEG INT)) = 0
      const bool positive = (Y & kSign) == 0;
      ws.cj(!positive);
      if (positive) {
        seq(ws, {{Instr::ldl, 6}, {Instr::ldl, 5}, {Instr::gt}});  // Z > Y
        ws.cj(!signed_gt(Z, Y));
        if (signed_gt(Z, Y)) {
          result({{Instr::ldl, 5}, {Instr::adc, 1}, {Instr::stl, 0}}, 2);
          x = Y + 1;
        } else {
          seq(ws, {{Instr::ldl, 5}, {Instr::ldl, 6}, {Instr::gt}});  // Z < Y
          ws.cj(!signed_gt(Y, Z));
          if (signed_gt(Y, Z)) result({{Instr::ldl, 5}, {Instr::adc, -1}, {Instr::stl, 0}}, 2);
          else result({{Instr::ldl, 5}, {Instr::stl, 0}}, 2);
          x = signed_gt(Y, Z) ? Y - 1 : Y;
        }
      } else {
        seq(ws, {{Instr::ldl, 6}, {Instr::ldl, 5}, {Instr::diff}, {Instr::eqc, 0}});  // Z = Y
        ws.cj(Z != Y);
        if (Z == Y) {
          result({{Instr::ldl, 5}, {Instr::stl, 0}}, 2);
          x = Y;
        } else {
          // (Z >< (MOSTNEG INT)) < (Y >< (MOSTNEG INT)): Z > Y as reals, Y negative
          seq(ws, {{Instr::mint}, {Instr::ldl, 5}, {Instr::xor_}, {Instr::mint}, {Instr::ldl, 6}, {Instr::xor_}, {Instr::gt}});
          const bool up = signed_gt(Y ^ kSign, Z ^ kSign);
          ws.cj(!up);
          result({{Instr::ldl, 5}, {Instr::adc, up ? -1 : 1}, {Instr::stl, 0}}, 2);
          x = up ? Y - 1 : Y + 1;
        }
      }
    }
  }
  return r.leave(caller, 0, real32(x));
}

// dnxtaftr.occ V1.4. Frame: X 0-1, Carry 2, frac2 3, frac1 4, exp2 5, Iptr 6, Y 7, Z 8 (pointers),
// exp1 9.
t800::Fp<double> DNEXTAFTER_body(Workspace& caller, double y, double z) {
  Routine r(caller, "DNEXTAFTER", 6);
  Workspace& ws = r.ws;
  const U yh = hi(y), yl = lo(y), zh = hi(z), zl = lo(z);
  const U exp1 = (yh << 1) >> 21, frac1 = yh << 12, exp2 = (zh << 1) >> 21, frac2 = zh << 12;
  for (const std::int64_t slot : {7, 8}) {  // expN, fracN := SHIFTLEFT (0, (Y[hi] << 1), DRealShift)
    seq(ws, {{Instr::ldc, 0}, {Instr::ldl, slot}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}});
    lshl(ws, 11);
    seq(ws, {{Instr::stl, slot == 7 ? 4 : 3}, {Instr::stl, slot == 7 ? 9 : 5}});
  }
  // (exp = DRealExp) AND ((frac \/ Y[lo]) <> 0)
  const auto is_nan = [&ws](std::int64_t exp_slot, U e, std::int64_t frac_slot, std::int64_t pointer, U f, U l) {
    seq(ws, {{Instr::ldl, exp_slot}, {Instr::eqc, 2047}});
    ws.cj(e != 2047);
    if (e != 2047) return false;
    seq(ws, {{Instr::ldl, frac_slot}, {Instr::ldl, pointer}, {Instr::ldnl, 0}, {Instr::or_}});
    ws.cj((f | l) == 0);
    return (f | l) != 0;
  };
  const auto jumps = [&ws](int n) {
    for (int i = 0; i < n; ++i) ws.op(Instr::j);
  };
  // (Z[hi] = Y[hi]) AND (Z[lo] = Y[lo]), or with Z[hi] << 1 and Y[hi] << 1: diff; eqc 0; cj, twice
  const auto equal = [&ws](bool shifted, bool high_equal, bool low_equal) {
    if (shifted) seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}});
    else seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 1}, {Instr::ldl, 7}, {Instr::ldnl, 1}});
    seq(ws, {{Instr::diff}, {Instr::eqc, 0}});
    ws.cj(!high_equal);
    if (!high_equal) return false;
    seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 0}, {Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::diff}, {Instr::eqc, 0}});
    ws.cj(!low_equal);
    return low_equal;
  };
  // Carry, X[lo] := LONGSUM (Y[lo], 1, 0); Carry, X[hi] := LONGSUM (Y[hi], 0, Carry), or LONGDIFF
  const auto step = [&ws](bool up) {
    if (up) seq(ws, {{Instr::ldc, 0}, {Instr::ldc, 1}, {Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::lsum}, {Instr::stl, 0}, {Instr::stl, 2},
                     {Instr::ldl, 2}, {Instr::ldc, 0}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::lsum}, {Instr::stl, 1}, {Instr::stl, 2}});
    else seq(ws, {{Instr::ldc, 0}, {Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::ldc, 1}, {Instr::ldiff}, {Instr::stl, 0}, {Instr::stl, 2},
                  {Instr::ldl, 2}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::ldc, 0}, {Instr::ldiff}, {Instr::stl, 1}, {Instr::stl, 2}});
    ws.op(Instr::j);
  };
  const std::uint64_t Y = std::uint64_t{yh} << 32 | yl;
  std::uint64_t x = 0;
  if (is_nan(9, exp1, 4, 7, frac1, yl)) {
    if (is_nan(5, exp2, 3, 8, frac2, zl)) {
      // frac1 > frac2; frac1 < frac2; Y[lo] > Z[lo]; TRUE
      bool take_y = false;
      seq(ws, {{Instr::ldl, 4}, {Instr::ldl, 3}, {Instr::gt}});
      ws.cj(!signed_gt(frac1, frac2));
      if (signed_gt(frac1, frac2)) take_y = true;
      else {
        seq(ws, {{Instr::ldl, 3}, {Instr::ldl, 4}, {Instr::gt}});
        ws.cj(!signed_gt(frac2, frac1));
        if (!signed_gt(frac2, frac1)) {
          seq(ws, {{Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::ldl, 8}, {Instr::ldnl, 0}, {Instr::gt}});
          ws.cj(!signed_gt(yl, zl));
          take_y = signed_gt(yl, zl);
        }
      }
      move_double(ws, take_y ? 7 : 8, 0);
      jumps(3);
      x = take_y ? Y : std::uint64_t{zh} << 32 | zl;
    } else {
      move_double(ws, 7, 0);
      jumps(2);
      x = Y;
    }
  } else if (is_nan(5, exp2, 3, 8, frac2, zl)) {
    move_double(ws, 8, 0);
    jumps(1);
    x = std::uint64_t{zh} << 32 | zl;
  } else {
    // ((Y[hi] << 1) \/ Y[lo]) = 0
    seq(ws, {{Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::dup}, {Instr::bsub}, {Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::or_}, {Instr::eqc, 0}});
    const bool y_zero = ((yh << 1) | yl) == 0;
    ws.cj(!y_zero);
    if (y_zero) {
      if (equal(true, zh << 1 == yh << 1, zl == yl)) {  // Z is +/- zero
        move_double(ws, 7, 0);
        jumps(2);
        x = Y;
      } else {
        seq(ws, {{Instr::mint}, {Instr::ldl, 8}, {Instr::ldnl, 1}, {Instr::and_}, {Instr::eqc, 0}});  // Z positive
        const bool positive = (zh & kSign) == 0;
        ws.cj(!positive);
        if (positive) seq(ws, {{Instr::ldc, 1}, {Instr::stl, 0}, {Instr::ldc, 0}, {Instr::stl, 1}});
        else seq(ws, {{Instr::ldc, 1}, {Instr::stl, 0}, {Instr::mint}, {Instr::stl, 1}});
        jumps(2);
        x = positive ? 1u : std::uint64_t{kSign} << 32 | 1u;
      }
    } else {
      seq(ws, {{Instr::mint}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::and_}, {Instr::eqc, 0}});  // Y positive
      const bool positive = (yh & kSign) == 0;
      ws.cj(!positive);
      if (equal(false, zh == yh, zl == yl)) {
        move_double(ws, 7, 0);
        jumps(2);
        x = Y;
      } else {
        bool up = false;
        if (positive) {
          // (Z[hi] > Y[hi]) OR ((Z[hi] = Y[hi]) AND (Z[lo] > Y[lo])): gt; eqc 0; cj to the branch
          seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 1}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::gt}, {Instr::eqc, 0}});
          up = signed_gt(zh, yh);
          ws.cj(up);
        } else {
          // ((Z[hi] >< (MOSTNEG INT)) < (Y[hi] >< (MOSTNEG INT))) OR ((Z[hi] = Y[hi]) AND (Z[lo] < Y[lo]))
          seq(ws, {{Instr::mint}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::xor_}, {Instr::mint}, {Instr::ldl, 8}, {Instr::ldnl, 1},
                   {Instr::xor_}, {Instr::gt}, {Instr::eqc, 0}});
          up = signed_gt(yh ^ kSign, zh ^ kSign);
          ws.cj(up);
        }
        if (!up) {
          seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 1}, {Instr::ldl, 7}, {Instr::ldnl, 1}, {Instr::diff}, {Instr::eqc, 0}});
          ws.cj(zh != yh);
          if (zh == yh) {
            if (positive) seq(ws, {{Instr::ldl, 8}, {Instr::ldnl, 0}, {Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::gt}});
            else seq(ws, {{Instr::ldl, 7}, {Instr::ldnl, 0}, {Instr::ldl, 8}, {Instr::ldnl, 0}, {Instr::gt}});
            up = positive ? signed_gt(zl, yl) : signed_gt(yl, zl);
            ws.cj(!up);
          }
        }
        // the positive Y's first branch adds one to its bits, the negative Y's subtracts one
        const bool add = up == positive;
        step(add);
        jumps(1);
        x = add ? Y + 1 : Y - 1;
      }
    }
  }
  return r.leave(caller, 0, std::bit_cast<double>(x));
}

}  // namespace t800emu::kernels
