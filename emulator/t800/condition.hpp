#pragma once
// Costed BOOL: conditions (comparisons, AND, OR, NOT) and BOOL variables, charging the code
// `occ21 -t800` emits for them (docs/cost-model.md, "The kernel SDK: integers and control flow").
//
// The compiler emits a condition in one of three ways, depending on what uses it:
//  - to jump when it is false (IF, WHILE): the code leaving a non-zero A exactly when the
//    condition holds, then `cj` to the next branch (taken, 4 cycles, when the condition fails;
//    not taken, 2, when it holds);
//  - to jump when it is true (the left side of OR): the code leaving a non-zero A when it fails;
//  - as a value 0 or 1 (b := a < c).
// So `a <> b` costs `a; b; diff` before a cj, but `a; b; diff; eqc 0; eqc 0` as a value. What occ21
// emits for each leaf:
//   a > b   gt                     a < b   b; a; gt
//   a <= b  a; b; gt; eqc 0        a >= b  b; a; gt; eqc 0
//   a = b   diff; eqc 0            a = k   a; eqc k
//   a <> b  diff (jump) · diff; eqc 0; eqc 0 (value)
//   a <> k  ldc k; a; diff (jump) · a; eqc k; eqc 0 (value); a <> 0 is `a` before a cj
//   f       ldl f                  NOT c   c's code for the other sense (NOT f: ldl f; eqc 0)
// AND and OR short-circuit with a cj after the left operand: `l AND r` jumps to the false label
// when l fails and then tests r; `l OR r` jumps to the true label when l holds. The right
// operand's code runs, and is charged, only when the left does not decide. As a value,
// `l AND r` is `l; cj L; r; L:` and `l OR r` is `l (inverted); cj L; r (inverted); L: eqc 0`.
// A Cond is, like a Word, a value whose code its user charges (control_flow.hpp: when, While).
#include <cstdint>

#include "emulator/t800/costed_int.hpp"

namespace t800emu::t800 {

class Cond {
 public:
  // TRUE or FALSE: no code (occ21 drops a FALSE branch and does not test a TRUE one).
  static Cond constant(bool v) {
    Cond c;
    c.value_ = v;
    c.constant_ = true;
    return c;
  }
  // A leaf: `if_true` leaves a non-zero A exactly when the condition holds, `if_false` exactly
  // when it fails; `*_01` says the code leaves 0 or 1 (so it is a BOOL value as it stands).
  static Cond leaf(bool v, Cost if_true, bool true_01, Cost if_false, bool false_01, const char* error) {
    Cond c;
    c.value_ = v;
    c.error_ = error;
    c.leaf_ = true;
    c.if_true_ = if_true;
    c.if_false_ = if_false;
    c.true_01_ = true_01;
    c.false_01_ = false_01;
    c.derive_leaf_costs();
    return c;
  }

  bool value() const { return value_; }
  bool is_constant() const { return constant_; }
  const char* error() const { return error_; }
  // Evaluate and jump to the false label when false (fall through when true), the cj included.
  Cost jump_if_false() const { return jump_false_; }
  // Evaluate and jump to the true label when true (fall through when false), the cj included.
  Cost jump_if_true() const { return jump_true_; }
  // Leave 0 or 1 in A.
  Cost as_value() const { return value_cost_; }
  // Leave a non-zero A when false (the right operand of OR as a value), code only.
  Cost false_code() const { return false_code_; }

  friend Cond operator!(const Cond& c) {
    if (c.constant_) return constant(!c.value_);
    if (c.leaf_) return leaf(!c.value_, c.if_false_, c.false_01_, c.if_true_, c.true_01_, c.error_);
    Cond n = c;
    n.value_ = !c.value_;
    n.jump_false_ = c.jump_true_;
    n.jump_true_ = c.jump_false_;
    n.value_cost_ = c.value_cost_ + Cost::of(Instr::eqc, 0);
    n.false_code_ = c.value_cost_;
    return n;
  }

  // l AND r: `l; cj F; r; cj F` before a branch; `l; cj L; r; L:` as a value.
  friend Cond operator&&(const Cond& l, const Cond& r) {
    // Constants fold (occam expressions have no side effects): TRUE AND r is r, l AND FALSE is FALSE.
    if (l.constant_) return l.value_ ? r : l;
    if (r.constant_) return r.value_ ? l : r;
    Cond c;
    c.value_ = l.value_ && r.value_;
    c.error_ = l.error_ != nullptr ? l.error_ : (l.value_ ? r.error_ : nullptr);
    const Cost right_false = l.value_ ? r.jump_false_ : Cost{};
    const Cost right_true = l.value_ ? r.jump_true_ : Cost{};
    const Cost right_value = l.value_ ? r.value_cost_ : Cost{};
    c.jump_false_ = l.jump_false_ + right_false;
    c.jump_true_ = l.jump_false_ + right_true;
    c.value_cost_ = l.jump_false_ + right_value;
    c.false_code_ = c.value_cost_ + Cost::of(Instr::eqc, 0);
    return c;
  }

  // l OR r: `l (inverted); cj T; r; cj F; T:` before a branch; `l (inverted); cj L;
  // r (inverted); L: eqc 0` as a value.
  friend Cond operator||(const Cond& l, const Cond& r) {
    if (l.constant_) return l.value_ ? l : r;
    if (r.constant_) return r.value_ ? r : l;
    Cond c;
    c.value_ = l.value_ || r.value_;
    c.error_ = l.error_ != nullptr ? l.error_ : (l.value_ ? nullptr : r.error_);
    const Cost right_false = l.value_ ? Cost{} : r.jump_false_;
    const Cost right_true = l.value_ ? Cost{} : r.jump_true_;
    const Cost right_code = l.value_ ? Cost{} : r.false_code_;
    c.jump_false_ = l.jump_true_ + right_false;
    c.jump_true_ = l.jump_true_ + right_true;
    c.value_cost_ = l.jump_true_ + right_code + Cost::of(Instr::eqc, 0);
    c.false_code_ = c.value_cost_ + Cost::of(Instr::eqc, 0);
    return c;
  }

 private:
  static Cost cj(bool taken) { return Cost::of(taken ? Instr::cj_taken : Instr::cj_not_taken); }
  void derive_leaf_costs() {
    jump_false_ = if_true_ + cj(!value_);
    jump_true_ = if_false_ + cj(value_);
    const Cost eqc0 = Cost::of(Instr::eqc, 0);
    value_cost_ = true_01_ ? if_true_ : (false_01_ ? if_false_ + eqc0 : if_true_ + eqc0 + eqc0);
    false_code_ = if_false_;
  }

  bool value_ = false;
  bool constant_ = false;
  bool leaf_ = false;
  bool true_01_ = false, false_01_ = false;
  const char* error_ = nullptr;
  Cost if_true_, if_false_;
  Cost jump_false_, jump_true_, value_cost_, false_code_;
};

// Found by ordinary lookup too, so that a BOOL variable converts: !f, f && (a > b).
Cond operator!(const Cond& c);
Cond operator&&(const Cond& l, const Cond& r);
Cond operator||(const Cond& l, const Cond& r);

namespace detail {

inline void check(const Cond& c) {
  if (c.error() != nullptr) throw RunTimeError(c.error());
}

// a > b: `a; b; gt` (both operands as for an arithmetic operator, rev if they are swapped).
inline Cond greater(const Word& a, const Word& b, bool v) {
  const char* e = first_error(a, b);
  (void)result_type(a, b);
  if (a.is_constant() && b.is_constant()) return Cond::constant(v);
  const Operands o = both(workspace_of(a, b), a, b, false);
  const Cost gt = o.cost + Cost::of(Instr::gt);
  return Cond::leaf(v, gt, true, gt + Cost::of(Instr::eqc, 0), true, e);
}

// a = b: `a; eqc k` with a constant, else `a; b; diff; eqc 0`; its inverse drops the eqc 0
// (with a constant k, `ldc k; a; diff`, or `a` alone for k = 0).
inline Cond equal(const Word& a, const Word& b) {
  const bool v = a.value() == b.value();
  const char* e = first_error(a, b);
  (void)result_type(a, b);
  if (a.is_constant() && b.is_constant()) return Cond::constant(v);
  Workspace* ws = workspace_of(a, b);
  if (a.is_constant() || b.is_constant()) {
    const Word& x = a.is_constant() ? b : a;
    const Word& k = a.is_constant() ? a : b;
    const Cost if_true = x.load() + Cost::of(Instr::eqc, k.value());
    const Cost if_false = k.value() == 0 ? x.load() : both(ws, k, x, true).cost + Cost::of(Instr::diff);
    return Cond::leaf(v, if_true, true, if_false, false, e);
  }
  const Cost diff = both(ws, a, b, true).cost + Cost::of(Instr::diff);
  return Cond::leaf(v, diff + Cost::of(Instr::eqc, 0), true, diff, false, e);
}

}  // namespace detail

inline Cond operator>(const Word& a, const Word& b) { return detail::greater(a, b, a.value() > b.value()); }
inline Cond operator<(const Word& a, const Word& b) { return detail::greater(b, a, a.value() < b.value()); }
inline Cond operator<=(const Word& a, const Word& b) { return !(a > b); }
inline Cond operator>=(const Word& a, const Word& b) { return !(a < b); }
inline Cond operator==(const Word& a, const Word& b) { return detail::equal(a, b); }
inline Cond operator!=(const Word& a, const Word& b) { return !detail::equal(a, b); }

// A BOOL variable in a workspace slot (a word, as occ21 gives a BOOL local): `ldl f` as a
// condition, `ldl f; eqc 0` inverted; f := c stores c's value form (`stl f`).
class Bool {
 public:
  Bool(Workspace& ws, bool initial = false)
      : ws_(&ws), slot_(ws.allocate(1)), value_(initial), load_(Cost::of(Instr::ldl, slot_)),
        store_(Cost::of(Instr::stl, slot_)) {}
  Bool(const Bool&) = delete;

  bool value() const { return value_; }
  std::uint16_t slot() const { return slot_; }
  Workspace& workspace() const { return *ws_; }
  operator Cond() const {  // NOLINT: a BOOL variable is a condition
    return Cond::leaf(value_, load_, true, load_ + Cost::of(Instr::eqc, 0), true, nullptr);
  }

  // f := c; f := TRUE is `ldc 1; stl f`.
  Bool& operator=(const Cond& c) {
    detail::check(c);
    ws_->charge((c.is_constant() ? Cost::of(Instr::ldc, c.value() ? 1 : 0) : c.as_value()) + store_);
    value_ = c.value();
    return *this;
  }
  Bool& operator=(const Bool& g) { return *this = static_cast<Cond>(g); }  // ldl g; stl f
  Bool& operator=(bool v) { return *this = Cond::constant(v); }             // ldc 0/1; stl f
  void preset(bool v) { value_ = v; }

 private:
  Workspace* ws_;
  std::uint16_t slot_;
  bool value_;
  Cost load_, store_;
};

}  // namespace t800emu::t800
