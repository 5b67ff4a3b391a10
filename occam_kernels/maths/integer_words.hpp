#pragma once
// The double-length word arithmetic of occam's integer intrinsics (LONGSUM, LONGDIFF, LONGPROD,
// SHIFTLEFT, SHIFTRIGHT), as values: the compiler-library routines transliterated in
// ieee64_quotrem.cpp, real_idiv.cpp and real64_op.cpp compute their words with these and charge
// the instructions separately.
#include <cstdint>
#include <initializer_list>

#include "emulator/t800/workspace.hpp"

namespace t800emu::kernels::inmos_library {

using Word = std::uint32_t;

// realvals.inc: SignBit.
inline constexpr Word kSign = 0x8000'0000u;

// The two results of an occam double-length intrinsic, in the order of its assignment's left side.
struct Two {
  Word first, second;
};
constexpr std::uint64_t join(Word hi, Word lo) { return std::uint64_t{hi} << 32 | lo; }
constexpr Two split(std::uint64_t v) { return {static_cast<Word>(v >> 32), static_cast<Word>(v)}; }
// hi, lo := SHIFTLEFT (hi, lo, n) / SHIFTRIGHT (hi, lo, n)
constexpr Two shift_left(Word hi, Word lo, Word n) { return n >= 64 ? Two{0, 0} : split(join(hi, lo) << n); }
constexpr Two shift_right(Word hi, Word lo, Word n) { return n >= 64 ? Two{0, 0} : split(join(hi, lo) >> n); }
// borrow, diff := LONGDIFF (x, y, borrow) / carry, sum := LONGSUM (x, y, carry)
constexpr Two long_diff(Word x, Word y, Word borrow) {
  const std::uint64_t d = std::uint64_t{x} - y - (borrow & 1);
  return {static_cast<Word>((d >> 32) & 1), static_cast<Word>(d)};
}
constexpr Two long_sum(Word x, Word y, Word carry) {
  const std::uint64_t s = std::uint64_t{x} + y + (carry & 1);
  return {static_cast<Word>(s >> 32), static_cast<Word>(s)};
}
// hi, lo := LONGPROD (a, b, c): a * b + c
constexpr Two long_prod(Word a, Word b, Word c) { return split(std::uint64_t{a} * b + c); }

inline void seq(t800::Workspace& ws, std::initializer_list<t800::Instr> instrs) {
  for (t800::Instr i : instrs) ws.op(i);
}

}  // namespace t800emu::kernels::inmos_library
