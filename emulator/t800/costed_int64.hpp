#pragma once
// Costed INT64: a two-word variable (low word at its slot, high word above) and the one-operator
// expressions `occ21 -t800` compiles inline, word by word, with the T800's long arithmetic
// (docs/cost-model.md, "The kernel SDK: integers and control flow"). For c := a op b:
//   a + b      ldc 0; a.lo; b.lo; lsum; stl c.lo; a.hi; b.hi; ladd; stl c.hi   (lsub, ldiff for -)
//   a PLUS b   the same with lsum for both words (MINUS: ldiff for both)
//   a TIMES b  ldc 0; b.lo; a.lo; lmul; stl c.lo; b.lo; a.hi; lmul; b.hi; a.lo; lmul; stl c.hi
//   a /\ b     a.lo; b.lo; and; stl c.lo; a.hi; b.hi; and; stl c.hi  (\/ or, >< xor, ~ not)
//   a << k     a.hi; a.lo; ldc k; lshl; stl c.lo; stl c.hi            (>> lshr)
//   INT64 x    x; xdble; stl c.lo; stl c.hi              INT a   a.hi; a.lo; csngl
// where a word of a variable is `ldl` and of a constant `ldc`. The checked * and / of INT64 are
// calls to the compiler's support library (occ21 asks for forall.lib): not modelled, so they
// are not offered. A nested INT64 expression is not offered either: occ21 computes the inner
// one into the target first, so write it as two assignments (c := a + b; c := c + d), which is
// the code it emits.
// Comparisons (a Cond, condition.hpp): a = b is `a.lo; b.lo; diff; a.hi; b.hi; diff; or; eqc 0`
// (a <> b drops the eqc 0 before a cj); a > b compares the high words, then, only when they are
// equal, the low words unsigned with ldiff:
//   a.hi; b.hi; gt; eqc 0; cj L1; a.hi; b.hi; diff; eqc 0; cj L2; ldc 1; a.lo; b.lo; ldiff; rev;
//   L1: eqc 0; L2:
// and a <= b is laid out the other way round (its final eqc 0s after L2 and L1). What runs, and
// so what is charged, depends on the values.
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "emulator/t800/condition.hpp"
#include "emulator/t800/costed_int.hpp"

namespace t800emu::t800 {

class Int64;

// An operand of an INT64 operator: a variable or a constant.
class Int64Operand {
 public:
  Int64Operand(const Int64& v);  // NOLINT: a variable is an operand
  Int64Operand(std::int64_t k) : value_(k), constant_(true) {}  // NOLINT: so is a literal

  std::int64_t value() const { return value_; }
  bool is_constant() const { return constant_; }
  Workspace* workspace() const { return ws_; }
  // The code that loads word w (0 low, 1 high): `ldl slot+w` or `ldc`.
  Cost load(int w) const {
    if (constant_) return Cost::of(Instr::ldc, word(w));
    return Cost::of(Instr::ldl, slot_ + w);
  }
  std::int32_t word(int w) const {
    const auto u = static_cast<std::uint64_t>(value_);
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(w == 0 ? u : u >> 32));
  }

 private:
  std::int64_t value_;
  bool constant_ = false;
  std::uint16_t slot_ = 0;
  Workspace* ws_ = nullptr;
};

// An INT64 expression: one operator on operands, costed when it is assigned (its stores need
// the target's slots).
class Int64Expr {
 public:
  enum class Op : std::uint8_t { copy, add, sub, plus, minus, times, and_, or_, xor_, not_, shl, shr, from_word };

  Int64Expr(Op op, Int64Operand a, Int64Operand b, std::int64_t value, const char* error)
      : op_(op), a_(a), b_(b), value_(value), error_(error) {}
  static Int64Expr from_word(const Word& x) {
    Int64Expr e(Op::from_word, Int64Operand(0), Int64Operand(0), x.value(), x.error());
    e.word_ = x.load();
    e.ws_ = x.workspace();
    return e;
  }

  std::int64_t value() const { return value_; }
  const char* error() const { return error_; }
  Workspace* workspace() const { return a_.workspace() != nullptr ? a_.workspace() : (ws_ != nullptr ? ws_ : b_.workspace()); }
  int shift_places() const { return static_cast<int>(b_.value()); }

  // The code of c := this, with c at slot t.
  Cost cost(std::uint16_t t) const {
    const Cost st0 = Cost::of(Instr::stl, t), st1 = Cost::of(Instr::stl, t + 1);
    const auto word_op = [&](Instr i) {
      return a_.load(0) + b_.load(0) + Cost::of(i) + st0 + a_.load(1) + b_.load(1) + Cost::of(i) + st1;
    };
    const auto carry = [&](Instr lo, Instr hi) {
      return Cost::of(Instr::ldc, 0) + a_.load(0) + b_.load(0) + Cost::of(lo) + st0 + a_.load(1) + b_.load(1) +
             Cost::of(hi) + st1;
    };
    switch (op_) {
      case Op::copy: return a_.load(0) + st0 + a_.load(1) + st1;
      case Op::add: return carry(Instr::lsum, Instr::ladd);
      case Op::sub: return carry(Instr::ldiff, Instr::lsub);
      case Op::plus: return carry(Instr::lsum, Instr::lsum);
      case Op::minus: return carry(Instr::ldiff, Instr::ldiff);
      case Op::times:
        return Cost::of(Instr::ldc, 0) + b_.load(0) + a_.load(0) + Cost::of(Instr::lmul) + st0 + b_.load(0) +
               a_.load(1) + Cost::of(Instr::lmul) + b_.load(1) + a_.load(0) + Cost::of(Instr::lmul) + st1;
      case Op::and_: return word_op(Instr::and_);
      case Op::or_: return word_op(Instr::or_);
      case Op::xor_: return word_op(Instr::xor_);
      case Op::not_: return a_.load(0) + Cost::of(Instr::not_) + st0 + a_.load(1) + Cost::of(Instr::not_) + st1;
      case Op::shl:
      case Op::shr: {
        // lshl/lshr: n+3 for n < 32, n-28 from 32 (t800-timing.md §2b)
        const auto n = static_cast<std::uint32_t>(shift_places());
        const std::uint32_t extra = n < 32 ? n : n - 31;
        return a_.load(1) + a_.load(0) + Cost::of(Instr::ldc, n) +
               Cost::of(op_ == Op::shl ? Instr::lshl_base : Instr::lshr_base) + Cost::cycles_only(extra) + st0 + st1;
      }
      case Op::from_word: return word_ + Cost::of(Instr::xdble) + st0 + st1;
    }
    return {};
  }

 private:
  Op op_;
  Int64Operand a_, b_;
  std::int64_t value_;
  const char* error_;
  Cost word_{};
  Workspace* ws_ = nullptr;
};

// An INT64 variable: two workspace slots in declaration order, the low word first.
class Int64 {
 public:
  Int64(Workspace& ws, std::int64_t initial = 0) : ws_(&ws), slot_(ws.allocate(2)), value_(initial) {}
  Int64(const Int64&) = delete;

  std::int64_t value() const { return value_; }
  std::uint16_t slot() const { return slot_; }
  Workspace& workspace() const { return *ws_; }

  Int64& operator=(const Int64Expr& e) {
    if (e.error() != nullptr) throw RunTimeError(e.error());
    ws_->charge(e.cost(slot_));
    value_ = e.value();
    return *this;
  }
  // c := a: `ldl a.lo; stl c.lo; ldl a.hi; stl c.hi`; c := k: `ldc` for each word.
  Int64& operator=(const Int64& a) { return *this = Int64Expr(Int64Expr::Op::copy, a, 0, a.value(), nullptr); }
  Int64& operator=(std::int64_t k) { return *this = Int64Expr(Int64Expr::Op::copy, k, 0, k, nullptr); }
  void preset(std::int64_t v) { value_ = v; }

 private:
  Workspace* ws_;
  std::uint16_t slot_;
  std::int64_t value_;
};

inline Int64Operand::Int64Operand(const Int64& v) : value_(v.value()), slot_(v.slot()), ws_(&v.workspace()) {}

namespace detail {
inline std::int64_t wrap64(std::uint64_t v) { return static_cast<std::int64_t>(v); }
inline const char* overflow64(bool overflowed) { return overflowed ? "INT64 arithmetic overflow" : nullptr; }
}  // namespace detail

inline Int64Expr operator+(const Int64Operand& a, const Int64Operand& b) {
  std::int64_t v = 0;
  const bool o = __builtin_add_overflow(a.value(), b.value(), &v);
  return {Int64Expr::Op::add, a, b, v, detail::overflow64(o)};
}
inline Int64Expr operator-(const Int64Operand& a, const Int64Operand& b) {
  std::int64_t v = 0;
  const bool o = __builtin_sub_overflow(a.value(), b.value(), &v);
  return {Int64Expr::Op::sub, a, b, v, detail::overflow64(o)};
}
inline Int64Expr plus(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::plus, a, b,
          detail::wrap64(static_cast<std::uint64_t>(a.value()) + static_cast<std::uint64_t>(b.value())), nullptr};
}
inline Int64Expr minus(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::minus, a, b,
          detail::wrap64(static_cast<std::uint64_t>(a.value()) - static_cast<std::uint64_t>(b.value())), nullptr};
}
inline Int64Expr times(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::times, a, b,
          detail::wrap64(static_cast<std::uint64_t>(a.value()) * static_cast<std::uint64_t>(b.value())), nullptr};
}
inline Int64Expr operator&(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::and_, a, b, a.value() & b.value(), nullptr};
}
inline Int64Expr operator|(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::or_, a, b, a.value() | b.value(), nullptr};
}
inline Int64Expr operator^(const Int64Operand& a, const Int64Operand& b) {
  return {Int64Expr::Op::xor_, a, b, a.value() ^ b.value(), nullptr};
}
inline Int64Expr operator~(const Int64& a) { return {Int64Expr::Op::not_, a, 0, ~a.value(), nullptr}; }
// a << k, a >> k for a constant k (occam's shifts are logical; 0..64 places).
inline Int64Expr operator<<(const Int64& a, int k) {
  const auto u = static_cast<std::uint64_t>(a.value());
  const char* e = k < 0 || k > 64 ? "shift count out of range" : nullptr;
  return {Int64Expr::Op::shl, a, k, k < 0 || k >= 64 ? 0 : detail::wrap64(u << k), e};
}
inline Int64Expr operator>>(const Int64& a, int k) {
  const auto u = static_cast<std::uint64_t>(a.value());
  const char* e = k < 0 || k > 64 ? "shift count out of range" : nullptr;
  return {Int64Expr::Op::shr, a, k, k < 0 || k >= 64 ? 0 : detail::wrap64(u >> k), e};
}

// INT64 x: `x; xdble`.
inline Int64Expr to_int64(const Word& x) { return Int64Expr::from_word(x); }
// INT a: `ldl a.hi; ldl a.lo; csngl` (an error if a does not fit in 32 bits).
inline Word to_int(const Int64& a) {
  const Int64Operand o(a);
  const bool fits = a.value() >= std::numeric_limits<std::int32_t>::min() && a.value() <= std::numeric_limits<std::int32_t>::max();
  return Word::code(&a.workspace(), static_cast<std::int32_t>(a.value()), o.load(1) + o.load(0) + Cost::of(Instr::csngl),
                    2, WordType::int32, fits ? nullptr : "INT64 to INT conversion out of range");
}

namespace detail {

// a = b: both words' diffs, or; eqc 0 (01). Inverted: without the eqc 0.
inline Cond equal64(const Int64Operand& a, const Int64Operand& b) {
  const Cost either = a.load(0) + b.load(0) + Cost::of(Instr::diff) + a.load(1) + b.load(1) + Cost::of(Instr::diff) +
                      Cost::of(Instr::or_);
  return Cond::leaf(a.value() == b.value(), either + Cost::of(Instr::eqc, 0), true, either, false, nullptr);
}

// a > b (or, with `at_most`, a <= b) as occ21 lays it out (header comment), along the path the
// values take.
inline Cond greater64(const Int64Operand& a, const Int64Operand& b, bool at_most) {
  const Cost eqc0 = Cost::of(Instr::eqc, 0);
  const Cost taken = Cost::of(Instr::cj_taken), not_taken = Cost::of(Instr::cj_not_taken);
  const Cost high_gt = a.load(1) + b.load(1) + Cost::of(Instr::gt) + eqc0;
  const Cost high_eq = a.load(1) + b.load(1) + Cost::of(Instr::diff) + eqc0;
  const Cost low = Cost::of(Instr::ldc, 1) + a.load(0) + b.load(0) + Cost::of(Instr::ldiff) + Cost::of(Instr::rev);
  const std::int32_t ah = a.word(1), bh = b.word(1);
  Cost code;
  if (ah > bh) code = high_gt + taken + (at_most ? Cost{} : eqc0);
  else if (ah < bh) code = high_gt + not_taken + high_eq + taken + (at_most ? eqc0 : Cost{});
  else code = high_gt + not_taken + high_eq + not_taken + low + eqc0 + (at_most ? eqc0 : Cost{});
  const bool greater = a.value() > b.value();
  const bool v = at_most ? !greater : greater;
  return Cond::leaf(v, code, true, code + eqc0, true, nullptr);
}

}  // namespace detail

inline Cond operator==(const Int64Operand& a, const Int64Operand& b) { return detail::equal64(a, b); }
inline Cond operator!=(const Int64Operand& a, const Int64Operand& b) { return !detail::equal64(a, b); }
inline Cond operator>(const Int64Operand& a, const Int64Operand& b) { return detail::greater64(a, b, false); }
inline Cond operator<(const Int64Operand& a, const Int64Operand& b) { return detail::greater64(b, a, false); }
inline Cond operator<=(const Int64Operand& a, const Int64Operand& b) { return detail::greater64(a, b, true); }
inline Cond operator>=(const Int64Operand& a, const Int64Operand& b) { return detail::greater64(b, a, true); }

}  // namespace t800emu::t800
