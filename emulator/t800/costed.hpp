#pragma once
// Costed REAL32/REAL64 arithmetic: C++ values that charge, as they compute, the cycles of the
// instruction sequence an INMOS occam 2 compiler emits for the same expression on a T800
// (docs/cost-model.md has the rules and their sources):
//  - a variable is a workspace slot: loading it is `ldlp n; fpldnlsn` (db for REAL64), with a
//    pfix when n > 15; a constant (VAL) lives in the code's constant table: `ldc k; ldpi; fpldnl`
//    (0.0 is fpldzero);
//  - + and * with a variable or constant operand use the fused load-and-operate instructions
//    (fpldnladd, fpldnlmul); - and / load both operands and use fpsub/fpdiv; x * 2.0, 2.0 * x
//    and x / 2.0 are fpumulby2 / fpudivby2;
//  - intermediate results stay on the 3-deep FPU stack and cost no load; operands are evaluated
//    deepest first (Sethi–Ullman), with fprev when that puts a - or / the wrong way round, and a
//    spill to a temporary if an expression needs more than three registers;
//  - an assignment is `ldlp n; fpstnl` followed by fpchkerr in the default error mode.
// Expressions (Fp) are single-use values on the FPU stack, like the registers they model.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "emulator/t800/costed_int.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::t800 {

template <class F>
struct FpTraits;
template <>
struct FpTraits<float> {
  static constexpr std::uint16_t words = 1;
  static constexpr Instr load = Instr::fpldnlsn, load_add = Instr::fpldnladdsn, load_mul = Instr::fpldnlmulsn;
  static constexpr Instr store = Instr::fpstnlsn, zero = Instr::fpldzerosn;
  static constexpr Instr mul = Instr::fpmulsn, div = Instr::fpdivsn;
};
template <>
struct FpTraits<double> {
  static constexpr std::uint16_t words = 2;
  static constexpr Instr load = Instr::fpldnldb, load_add = Instr::fpldnladddb, load_mul = Instr::fpldnlmuldb;
  static constexpr Instr store = Instr::fpstnldb, zero = Instr::fpldzerodb;
  static constexpr Instr mul = Instr::fpmuldb, div = Instr::fpdivdb;
};

// The constant table is addressed relative to the instruction pointer; with a small program the
// offset needs one pfix (docs/cost-model.md, "constants").
inline constexpr std::int64_t kConstantTableOffset = 0x40;

enum class BinOp { add, sub, mul, div, rem };

// The fpremstep instructions x REM y takes after fpremfirst: each of them finds 32 more bits of
// the quotient (cost_table.hpp, facts::fprem_quotient_bits; t800-timing.md §4a, L).
template <class F>
int remainder_steps(F x, F y) {
  if (!std::isfinite(x) || !std::isfinite(y) || x == 0 || y == 0) return 0;
  const int d = std::ilogb(x) - std::ilogb(y);
  return d > 0 ? d / static_cast<int>(facts::fprem_quotient_bits) : 0;
}

// x REM y after its operands, as occ21 emits it (be/gen12.c; checked with occ21-asm):
//   fpremfirst; eqc 0; fpchkerr; cj done; loop: fpremstep; cj loop; done:
// (fpremfirst and each fpremstep leave A nonzero when the remainder is complete).
template <class F>
Cost remainder_cost(const Workspace& ws, F x, F y) {
  const int steps = remainder_steps(x, y);
  Cost c = Cost::of(Instr::fpremfirst) + Cost::of(Instr::eqc, 0);
  if (ws.error_checks()) c += Cost::of(Instr::fpchkerr);
  if (steps == 0) return c + Cost::of(Instr::cj_taken);
  c += Cost::of(Instr::cj_not_taken);
  for (int i = 0; i < steps; ++i) c += Cost::of(Instr::fpremstep) + Cost::of(i + 1 < steps ? Instr::cj_taken : Instr::cj_not_taken);
  return c;
}

// Where an operand is before the operator uses it, and what the two ways of using it cost
// (computed once, when the operand is made: a Real's slot never changes).
template <class F>
struct Operand {
  enum class Kind : std::uint8_t { local, by_reference, constant, stack };
  F value;
  Kind kind;
  std::uint8_t depth = 1;  // stack registers needed to compute it
  Cost address{};          // what precedes fpldnl / fpldnladd / fpldnlmul (nothing on the stack)
  Cost push{};             // loading it onto the FPU stack (nothing if it is already there)
  bool leaf() const { return kind != Kind::stack; }
};

namespace detail {

// ldc #40; ldpi: a constant's address in the constant table.
inline constexpr Cost kConstantAddress = Cost::of(Instr::ldc, kConstantTableOffset) + Cost::of(Instr::ldpi);

template <class F>
[[gnu::always_inline]] inline Operand<F> local_operand(F value, std::uint16_t slot) {
  const Cost address = Cost::of(Instr::ldlp, slot);
  return {value, Operand<F>::Kind::local, 1, address, address + Cost::of(FpTraits<F>::load)};
}
template <class F>
[[gnu::always_inline]] inline Operand<F> by_reference_operand(F value, std::uint16_t slot) {
  const Cost address = Cost::of(Instr::ldl, slot);
  return {value, Operand<F>::Kind::by_reference, 1, address, address + Cost::of(FpTraits<F>::load)};
}
// 0.0 is not in the constant table: it is fpldzero.
template <class F>
[[gnu::always_inline]] inline Operand<F> constant_operand(F value) {
  constexpr Cost load = kConstantAddress + Cost::of(FpTraits<F>::load);
  constexpr Cost zero = Cost::of(FpTraits<F>::zero);
  return {value, Operand<F>::Kind::constant, 1, kConstantAddress, value == F{0} ? zero : load};
}
template <class F>
[[gnu::always_inline]] inline Operand<F> stack_operand(F value, std::uint8_t depth) {
  return {value, Operand<F>::Kind::stack, depth, {}, {}};
}

}  // namespace detail

template <class F>
class Fp;

// A REAL32/REAL64 variable in a workspace.
template <class F>
class Real {
 public:
  Real(Workspace& ws, F initial = F{})
      : ws_(&ws), slot_(ws.allocate(FpTraits<F>::words)), value_(initial),
        kind_(Operand<F>::Kind::local), store_(store_cost(ws, slot_)) {
    const Operand<F> o = detail::local_operand(value_, slot_);
    address_ = o.address;
    push_ = o.push;
  }
  // A VAL: a compile-time constant with a name. It takes no workspace; expressions of VALs
  // alone are folded by the compiler and cost nothing.
  static Real val(Workspace& ws, F value) {
    Real r(ws, value, 0, Operand<F>::Kind::constant);
    const Operand<F> o = detail::constant_operand(value);
    r.address_ = o.address;
    r.push_ = o.push;
    return r;
  }
  // A VAL REAL64 parameter passed by reference: its address is in `slot`.
  static Real by_reference(Workspace& ws, F value) {
    Real r(ws, value, ws.allocate(1), Operand<F>::Kind::by_reference);
    const Operand<F> o = detail::by_reference_operand(value, r.slot_);
    r.address_ = o.address;
    r.push_ = o.push;
    return r;
  }
  Real(const Real&) = delete;
  Real(Real&&) = default;

  F value() const { return value_; }
  std::uint16_t slot() const { return slot_; }
  Workspace& workspace() const { return *ws_; }
  bool is_constant() const { return kind_ == Operand<F>::Kind::constant; }
  Operand<F> operand() const { return {value_, kind_, 1, address_, push_}; }

  Real& operator=(Fp<F> e);
  Real& operator=(const Real& other);  // word copies with ldl/stl
  // Initialise without cost (off-line data present before the timed code runs).
  void preset(F v) {
    value_ = v;
    if (is_constant()) push_ = detail::constant_operand(v).push;  // 0.0 is fpldzero
  }

 private:
  Real(Workspace& ws, F v, std::uint16_t slot, typename Operand<F>::Kind kind)
      : ws_(&ws), slot_(slot), value_(v), kind_(kind), store_(store_cost(ws, slot)) {}
  // x := e: ldlp x; fpstnl, and fpchkerr in the default error mode.
  static Cost store_cost(const Workspace& ws, std::uint16_t slot) {
    const Cost store = Cost::of(Instr::ldlp, slot) + Cost::of(FpTraits<F>::store);
    return ws.error_checks() ? store + Cost::of(Instr::fpchkerr) : store;
  }
  Workspace* ws_;
  std::uint16_t slot_;
  F value_;
  typename Operand<F>::Kind kind_;
  Cost address_, push_, store_;
};

// A compile-time constant (occam VAL): folded by the compiler, loaded from the constant table.
template <class F>
class Const {
 public:
  constexpr explicit Const(F v) : value_(v) {}
  F value() const { return value_; }
  Operand<F> operand() const { return detail::constant_operand(value_); }

 private:
  F value_;
};

// A value on the FPU register stack, or a constant the compiler folded.
template <class F>
class Fp {
 public:
  Fp(Workspace& ws, F v, std::uint8_t depth) : ws_(&ws), value_(v), depth_(depth) {}
  static Fp folded(Workspace& ws, F v) {
    Fp e(ws, v, 1);
    e.folded_ = true;
    return e;
  }
  F value() const { return value_; }
  std::uint8_t depth() const { return depth_; }
  bool is_folded() const { return folded_; }
  Workspace& workspace() const { return *ws_; }
  Operand<F> operand() const {
    return folded_ ? detail::constant_operand(value_) : detail::stack_operand(value_, depth_);
  }

 private:
  Workspace* ws_;
  F value_;
  std::uint8_t depth_;
  bool folded_ = false;
};

namespace detail {

// Loading an operand onto the FPU stack: `address; fpldnl`, fpldzero for 0.0, nothing if it is
// already on the stack.
template <class F>
[[gnu::always_inline]] inline void push(Workspace& ws, const Operand<F>& o) {
  ws.charge(o.push);
}

// FPU/CPU overlap (Workspace::charge_after_fpu): the integer instructions that begin pushing
// `o`, its address before the fpldnl, and what follows them. 0.0 (fpldzero) and a value
// already on the stack begin with no integer instruction.
template <class F>
[[gnu::always_inline]] inline Cost integer_lead(const Operand<F>& o);
template <class F>
[[gnu::always_inline]] inline Cost after_lead(const Operand<F>& o);

// Charge `a` pushed, then `b` pushed, then `tail`; the integer lead is that of the first push
// with code (if `a` is on the stack already, `b`'s address is the first instruction).
template <class F>
[[gnu::always_inline]] inline void charge_pushes(Workspace& ws, const Operand<F>& a, const Operand<F>& b, Cost tail) {
  if (a.push != Cost{}) ws.charge_after_fpu(integer_lead(a), after_lead(a) + b.push + tail);
  else ws.charge_after_fpu(integer_lead(b), after_lead(b) + tail);
}

template <class F>
[[gnu::always_inline]] inline F apply(BinOp op, F a, F b) {
  switch (op) {
    case BinOp::add: return a + b;
    case BinOp::sub: return a - b;
    case BinOp::mul: return a * b;
    case BinOp::div: return a / b;
    case BinOp::rem: return std::remainder(a, b);  // IEEE 754's remainder, what fpremfirst/fpremstep compute
  }
  return F{};
}

template <class F>
[[gnu::always_inline]] inline bool is_constant(const Operand<F>& o, F v) {
  return o.kind == Operand<F>::Kind::constant && o.value == v;
}

// A leaf the fused load-and-operate instructions can take: a variable or a constant in the
// constant table. 0.0 is not in the table (it is fpldzero), so it is not addressable (occ21
// mapfpexp: "we can use FPLDZEROxx").
template <class F>
[[gnu::always_inline]] inline bool addressable(const Operand<F>& o) {
  return o.leaf() && !is_constant(o, F{0});
}

template <class F>
[[gnu::always_inline]] inline Cost integer_lead(const Operand<F>& o) {
  return addressable(o) ? o.address : Cost{};
}
template <class F>
[[gnu::always_inline]] inline Cost after_lead(const Operand<F>& o) {
  return addressable(o) ? Cost::of(FpTraits<F>::load) : o.push;
}

template <class F>
[[gnu::always_inline]] inline Fp<F> binary(Workspace& ws, Operand<F> a, Operand<F> b, BinOp op) {
  const F value = apply(op, a.value, b.value);
  if (a.kind == Operand<F>::Kind::constant && b.kind == Operand<F>::Kind::constant) {
    return Fp<F>::folded(ws, value);  // constant folding: no code
  }
  // x * 2.0 and x / 2.0: fpumulby2 / fpudivby2 (occ21 tfpexp, "look for some optimisations");
  // mapfpexp first swaps a 2.0 on the left of * to the right.
  if (op == BinOp::mul || op == BinOp::div) {
    if (op == BinOp::mul && is_constant(a, F{2})) std::swap(a, b);
    if (is_constant(b, F{2})) {
      const Instr by2 = op == BinOp::mul ? Instr::fpumulby2 : Instr::fpudivby2;
      // ldc n (integer) begins the selector sequence when a is on the stack already
      if (a.push != Cost{}) ws.charge_after_fpu(integer_lead(a), after_lead(a) + selector_cost(by2));
      else ws.charge_after_fpu(Cost::of(Instr::ldc, selector_code(by2)), Cost::of(Instr::fpentry) + Cost::of(by2));
      ws.fpu_started(by2);
      return Fp<F>(ws, value, a.depth);
    }
  }
  const bool fusable = op == BinOp::add || op == BinOp::mul;
  const Instr fused_op = op == BinOp::add ? FpTraits<F>::load_add : FpTraits<F>::load_mul;
  const Cost fused = Cost::of(fused_op);
  if (fusable && addressable(b)) {
    if (a.push != Cost{}) ws.charge_after_fpu(integer_lead(a), after_lead(a) + b.address + fused);
    else ws.charge_after_fpu(b.address, fused);
    ws.fpu_started(fused_op);
    return Fp<F>(ws, value, std::max<std::uint8_t>(a.depth, 2));
  }
  if (fusable && addressable(a)) {
    // b is on the stack already, or 0.0 (fpldzero); + and * commute
    if (b.push != Cost{}) ws.charge_after_fpu(integer_lead(b), after_lead(b) + a.address + fused);
    else ws.charge_after_fpu(a.address, fused);
    ws.fpu_started(fused_op);
    return Fp<F>(ws, value, std::max<std::uint8_t>(b.depth, 2));
  }
  // Both operands on the stack. Evaluate the deeper one first.
  const int a_first = std::max<int>(a.depth, b.depth + 1);
  const int b_first = std::max<int>(b.depth, a.depth + 1);
  int depth = a_first;
  Cost cost{};  // after the pushes
  if (a_first > 3 && b_first < a_first) {
    depth = b_first;
    if (!fusable) cost += Cost::of(Instr::fprev);
  }
  if (depth > 3) {
    // Spill the right operand to a workspace temporary and reload it onto the left (occ21
    // tfpexp: "right; ldlp temp; fpstnl; left; ldlp temp; fpldnlop"): + and * reload with the
    // fused instruction, - and / with fpldnl and the plain op.
    const Cost temp = Cost::of(Instr::ldlp, ws.size_words());
    cost += temp + Cost::of(FpTraits<F>::store) + temp;
    if (fusable) {
      charge_pushes(ws, a, b, cost + fused);
      ws.fpu_started(fused_op);
      return Fp<F>(ws, value, 3);
    }
    cost += Cost::of(FpTraits<F>::load);
    depth = 3;
  }
  Instr arith = Instr::fpadd;
  switch (op) {
    case BinOp::add: arith = Instr::fpadd; break;
    case BinOp::sub: arith = Instr::fpsub; break;
    case BinOp::mul: arith = FpTraits<F>::mul; break;
    case BinOp::div: arith = FpTraits<F>::div; break;
    case BinOp::rem:
      // its integer instructions wait for the FPU's answer in A: nothing overlaps
      charge_pushes(ws, a, b, cost + remainder_cost(ws, a.value, b.value));
      return Fp<F>(ws, value, static_cast<std::uint8_t>(depth));
  }
  charge_pushes(ws, a, b, cost + Cost::of(arith));
  ws.fpu_started(arith);
  return Fp<F>(ws, value, static_cast<std::uint8_t>(depth));
}

template <class T>
struct IsCosted : std::false_type {};
template <class F>
struct IsCosted<Real<F>> : std::true_type { using type = F; };
template <class F>
struct IsCosted<Const<F>> : std::true_type { using type = F; };
template <class F>
struct IsCosted<Fp<F>> : std::true_type { using type = F; };

template <class T>
concept CostedValue = IsCosted<std::remove_cvref_t<T>>::value;
template <class T>
using FloatOf = typename IsCosted<std::remove_cvref_t<T>>::type;

template <class A, class B>
[[gnu::always_inline]] inline Workspace& workspace_of(const A& a, const B& b) {
  if constexpr (requires { a.workspace(); }) return a.workspace();
  else return b.workspace();
}

}  // namespace detail

// Operators between any two costed values of the same precision (at least one not a Const).
#define T800EMU_COSTED_OPERATOR(sym, kind)                                                    \
  template <detail::CostedValue A, detail::CostedValue B>                                     \
    requires std::is_same_v<detail::FloatOf<A>, detail::FloatOf<B>>                           \
  [[gnu::always_inline]] inline Fp<detail::FloatOf<A>> operator sym(const A& a, const B& b) {  \
    return detail::binary(detail::workspace_of(a, b), a.operand(), b.operand(), BinOp::kind); \
  }
T800EMU_COSTED_OPERATOR(+, add)
T800EMU_COSTED_OPERATOR(-, sub)
T800EMU_COSTED_OPERATOR(*, mul)
T800EMU_COSTED_OPERATOR(/, div)
#undef T800EMU_COSTED_OPERATOR

// Loads a value onto the FPU stack (what a RESULT or a function argument evaluation does).
template <class F>
[[gnu::always_inline]] inline Fp<F> load(const Real<F>& r) {
  detail::push(r.workspace(), r.operand());
  return Fp<F>(r.workspace(), r.value(), 1);
}
template <class F>
[[gnu::always_inline]] inline Fp<F> load(Workspace& ws, Const<F> c) {
  detail::push(ws, c.operand());
  return Fp<F>(ws, c.value(), 1);
}
template <class F>
Fp<F> load(Fp<F> e) { return e; }

// Unary minus: the T800 has no negate; the compiler subtracts from zero.
template <detail::CostedValue A>
[[gnu::always_inline]] inline Fp<detail::FloatOf<A>> operator-(const A& a) {
  using F = detail::FloatOf<A>;
  Workspace& ws = a.workspace();
  if (a.operand().kind == Operand<F>::Kind::constant) return Fp<F>::folded(ws, -a.value());
  ws.charge(Cost::of(FpTraits<F>::zero) + a.operand().push + Cost::of(Instr::fpsub));
  ws.fpu_started(Instr::fpsub);
  return Fp<F>(ws, -a.value(), static_cast<std::uint8_t>(std::max<int>(2, a.operand().depth + 1)));
}

template <class F>
void assign_constant(Real<F>& x, F value);

template <class F>
[[gnu::always_inline]] inline Real<F>& Real<F>::operator=(Fp<F> e) {
  if (e.is_folded()) {
    assign_constant(*this, e.value());
    return *this;
  }
  // ldlp x may run while the FPU finishes; fpstnl waits for it (overlap model)
  ws_->charge_after_fpu(store_, kind_ == Operand<F>::Kind::local ? address_.cycles() : 0);
  value_ = e.value();
  return *this;
}

template <class F>
Real<F>& Real<F>::operator=(const Real<F>& other) {
  Cost cost{};
  for (std::uint16_t w = 0; w < FpTraits<F>::words; ++w) {
    cost += Cost::of(Instr::ldl, other.slot_ + w) + Cost::of(Instr::stl, slot_ + w);
  }
  ws_->charge(cost);
  value_ = other.value_;
  return *this;
}

using Real32 = Real<float>;
using Real64 = Real<double>;

}  // namespace t800emu::t800

namespace t800emu::t800 {

// ABS (x): fpuabs, a selector-sequence op.
template <detail::CostedValue A>
[[gnu::always_inline]] inline Fp<detail::FloatOf<A>> abs(const A& a) {
  using F = detail::FloatOf<A>;
  Workspace& ws = a.workspace();
  const Operand<F> o = a.operand();
  ws.charge(o.push + selector_cost(Instr::fpuabs));
  return Fp<F>(ws, o.value < 0 ? -o.value : o.value, o.depth);
}

// a > b, leaving the truth value in the integer A register for a following cj: fpgt.
template <detail::CostedValue A, detail::CostedValue B>
[[gnu::always_inline]] inline bool greater(Workspace& ws, const A& a, const B& b) {
  const auto oa = a.operand();
  const auto ob = b.operand();
  ws.charge(oa.push + ob.push + Cost::of(Instr::fpgt));
  return oa.value > ob.value;
}

// REAL64 x for a REAL32 x: fpur32tor64 (exact).
template <detail::CostedValue A>
  requires std::is_same_v<detail::FloatOf<A>, float>
[[gnu::always_inline]] inline Fp<double> to_real64(const A& a) {
  Workspace& ws = a.workspace();
  const Operand<float> o = a.operand();
  ws.charge(o.push + selector_cost(Instr::fpur32tor64));
  return Fp<double>(ws, static_cast<double>(o.value), o.depth);
}

// REAL32 ROUND x for a REAL64 x: fpur64tor32.
[[gnu::always_inline]] inline Fp<float> round_to_real32(Fp<double> e) {
  Workspace& ws = e.workspace();
  ws.fpu_selector(Instr::fpur64tor32);
  return Fp<float>(ws, static_cast<float>(e.value()), e.depth());
}

// N := INT32 ROUND x: fprtoi32 (round to nearest, check range), then ldlp N; fpstnli32.
template <class F>
[[gnu::always_inline]] inline void round_to_int32(Fp<F> e, Int32& n) {
  Workspace& ws = e.workspace();
  ws.charge(Cost::of(Instr::fprtoi32) + Cost::of(Instr::ldlp, n.slot()) + Cost::of(Instr::fpstnli32));
  n.set(static_cast<std::int32_t>(std::nearbyint(e.value())));
}

// REAL64 ROUND n / REAL32 ROUND n for an INT32 variable: ldlp n; fpi32tor64 (or tor32).
template <class F>
[[gnu::always_inline]] inline Fp<F> round_from_int32(Workspace& ws, const Int32& n) {
  ws.charge(Cost::of(Instr::ldlp, n.slot()) +
            Cost::of(std::is_same_v<F, double> ? Instr::fpi32tor64 : Instr::fpi32tor32));
  return Fp<F>(ws, static_cast<F>(n.value()), 1);
}

// DDIVBY2 x: fpudivby2.
template <class F>
[[gnu::always_inline]] inline Fp<F> divide_by_2(Fp<F> e) {
  e.workspace().fpu_selector(Instr::fpudivby2);
  return Fp<F>(e.workspace(), e.value() / 2, e.depth());
}

// NOTFINITE (x): fpnotfinite; ISNAN (x): fpnan.
template <detail::CostedValue A>
[[gnu::always_inline]] inline bool not_finite(const A& a) {
  Workspace& ws = a.workspace();
  ws.charge(a.operand().push + Cost::of(Instr::fpnotfinite));
  return !std::isfinite(a.value());
}

// x := constant, as the compiler does it: the bit pattern through the integer registers
// (ldc with its prefixes; stl) per word.
template <class F>
void assign_constant(Real<F>& x, F value) {
  Workspace& ws = x.workspace();
  if constexpr (std::is_same_v<F, float>) {
    ws.charge(Cost::of(Instr::ldc, std::bit_cast<std::int32_t>(value)) + Cost::of(Instr::stl, x.slot()));
  } else {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    ws.charge(Cost::of(Instr::ldc, static_cast<std::int32_t>(bits & 0xffffffffu)) + Cost::of(Instr::stl, x.slot()) +
              Cost::of(Instr::ldc, static_cast<std::int32_t>(bits >> 32)) + Cost::of(Instr::stl, x.slot() + 1));
  }
  x.preset(value);
}

}  // namespace t800emu::t800
