#include "emulator/occam2run/expression.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

#include "emulator/occam2run/predefined_run.hpp"
#include "emulator/occam2run/intrinsics.hpp"
#include "emulator/t800/costed_int.hpp"
#include "occam_kernels/maths/maths_routines.hpp"

namespace t800emu::occam2run {

using namespace occam2;
using t800::Cond;
using t800::Cost;
using t800::Instr;
using t800::Word;
using t800::WordType;
using types::Prim;

namespace {

[[noreturn]] void fail(const char* what) { throw t800::RunTimeError(what); }

std::int64_t literal_int(const Expr& e) {
  return e.constant ? *e.constant : static_cast<std::int64_t>(static_cast<std::int64_t>(e.value));
}

// The byte size of the part of an array below its first dimension.
std::size_t stride(const Loc& l) {
  std::size_t n = element_bytes(l.prim);
  for (std::size_t i = 1; i < l.dims.size(); ++i) n *= static_cast<std::size_t>(l.dims[i]);
  return n;
}

// The code that scales an index by an element of `bytes` and adds the base (A: index, B: base).
Cost scaled_subscript(std::size_t bytes) {
  if (bytes == 1) return Cost::of(Instr::bsub);
  if (bytes == 4) return Cost::of(Instr::wsub);
  if (bytes == 8) return Cost::of(Instr::wsubdb);
  // a row of a multi-dimensional array: index times its words (`ldc w; prod`), then wsub
  const auto words = static_cast<std::int32_t>(bytes / 4);
  return Cost::of(Instr::ldc, words) + Cost::of(Instr::prod_base) + Cost::cycles_only(t800::detail::prod_extra(words)) +
         Cost::of(Instr::wsub);
}

}  // namespace

Resolved resolve(Activation& a, const Decl& d) {
  Activation* act = &a;
  std::uint32_t distance = 0;
  bool through_link = false;
  while (act->depth() > d.unit_depth) {
    if (act->static_link()) through_link = true;
    else distance += act->outer_distance();
    act = act->outer();
  }
  Cell& c = act->cell(d.cell);
  Reach reach = c.reach;
  // A name of the PROC's definer is reached through the static link: a pointer's cost.
  if (through_link && reach == Reach::local) reach = Reach::pointer;
  return {&c, static_cast<std::uint16_t>(c.slot + distance), reach};
}

// ---------------------------------------------------------------------------------- locations

Loc locate(Ctx& cx, Activation& a, const Expr& e) {
  switch (e.kind) {
    case ExprKind::Name: {
      const Resolved r = resolve(a, *e.decl);
      Loc l;
      l.data = r.cell->data;
      l.prim = e.type.prim;
      l.dims.assign(r.cell->dims.begin(), r.cell->dims.end());
      l.slot = r.slot;
      l.offset = r.reach == Reach::pointer ? r.cell->offset : 0;
      l.in_workspace = r.cell->in_workspace;
      l.kind = r.reach == Reach::local ? Loc::Kind::local : r.reach == Reach::pointer ? Loc::Kind::pointer : Loc::Kind::constant;
      return l;
    }
    case ExprKind::Subscript: {
      Loc base = locate(cx, a, *e.operands[0]);
      const Word index = eval_word(cx, a, *e.operands[1]);
      t800::detail::check(index);
      const std::int64_t n = base.dims.front();
      const std::int64_t i = index.value();
      if (i < 0 || i >= n) fail("subscript out of range");
      const std::size_t elem = stride(base);
      Loc l;
      l.data = base.data + static_cast<std::size_t>(i) * elem;
      l.prim = base.prim;
      l.dims.assign(base.dims.begin() + 1, base.dims.end());
      if (base.kind == Loc::Kind::constant) {
        l.kind = Loc::Kind::constant;
        return l;
      }
      if (index.is_constant()) {
        // checked when compiling: addressed directly (occ21)
        if (base.kind == Loc::Kind::local && base.in_workspace && elem % 4 == 0) {
          l.kind = Loc::Kind::local;
          l.slot = static_cast<std::uint16_t>(base.slot + i * static_cast<std::int64_t>(elem / 4));
          l.in_workspace = true;
          return l;
        }
        l.kind = Loc::Kind::code;
        l.address = base.base();
        l.offset = i * static_cast<std::int64_t>(l.is_array() ? elem / std::max<std::size_t>(1, element_bytes(l.prim)) : 1);
        if ((base.kind == Loc::Kind::local && !base.in_workspace) || (base.kind == Loc::Kind::pointer && base.offset == 0)) {
          l.pointer_slot = base.slot;
        }
        if (l.is_array() || elem < 4) {
          // a sub-array or a byte: its address, computed
          const std::int64_t bytes = i * static_cast<std::int64_t>(elem);
          l.address = base.base() + (bytes == 0 ? Cost{} : bytes % 4 == 0 ? Cost::of(Instr::ldnlp, bytes / 4) : Cost::of(Instr::adc, bytes));
          l.offset = 0;
        }
        l.depth = base.depth;
        return l;
      }
      Cost address = index.load();
      if (cx.ws.error_checks()) address += Cost::of(Instr::ldc, n) + Cost::of(Instr::csub0);
      address += base.base() + scaled_subscript(elem);
      l.kind = Loc::Kind::code;
      l.address = address;
      l.depth = std::max(index.depth(), 2);
      return l;
    }
    case ExprKind::Slice: {
      Loc base = locate(cx, a, *e.operands[0]);
      const std::int64_t n = base.dims.front();
      Word from = e.operands[1] ? eval_word(cx, a, *e.operands[1]) : Word(0);
      Word count = e.operands[2] ? eval_word(cx, a, *e.operands[2]) : Word(static_cast<std::int32_t>(n - from.value()));
      t800::detail::check(from);
      t800::detail::check(count);
      if (from.value() < 0 || count.value() < 0 || from.value() + std::int64_t{count.value()} > n) fail("slice out of range");
      const std::size_t elem = stride(base);
      Loc l = base;
      l.data = base.data + static_cast<std::size_t>(from.value()) * elem;
      l.dims.front() = count.value();
      if (base.kind == Loc::Kind::constant) return l;
      Cost address = base.base();
      if (!from.is_constant() || from.value() != 0) {
        address = from.load() + base.base() + scaled_subscript(elem);
        // the bounds: from + count <= n (`ldc n; csub0` on each, as occ21 checks them)
        if (cx.ws.error_checks() && !(from.is_constant() && count.is_constant())) {
          address += Cost::of(Instr::ldc, n) + Cost::of(Instr::csub0);
        }
      }
      l.kind = Loc::Kind::code;
      l.address = address;
      l.offset = 0;
      l.depth = 2;
      return l;
    }
    default: {
      // a value that is not a variable (a table, a string, an expression): evaluated into a
      // temporary of the caller's workspace
      Loc l;
      l.prim = e.type.prim;
      for (std::int64_t d : e.type.dims) l.dims.push_back(d);
      auto& temp = a.temporaries.emplace_back(std::max<std::size_t>(8, l.bytes()));
      l.data = temp.data();
      eval_bytes(cx, a, e, l.data);
      l.kind = is_constant(e) ? Loc::Kind::constant : Loc::Kind::local;
      l.slot = cx.ws.size_words();
      l.in_workspace = false;
      return l;
    }
  }
}

// -------------------------------------------------------------------------------- word values

namespace {

Word load_word(Ctx& cx, const Loc& l) {
  const std::int32_t v = read_word(l.data, l.prim);
  const WordType t = word_type(l.prim);
  const bool byte = byte_sized(l.prim);
  switch (l.kind) {
    case Loc::Kind::constant: return Word::constant(v, t);
    case Loc::Kind::local: return Word::local(cx.ws, v, l.slot, t);
    case Loc::Kind::pointer:
      return Word::code(&cx.ws, v, Cost::of(Instr::ldl, l.slot) + (byte ? Cost::of(Instr::lb) : Cost::of(Instr::ldnl, l.offset)), 1, t);
    case Loc::Kind::code:
      if (byte) return Word::code(&cx.ws, v, l.address + Cost::of(Instr::lb), l.depth, t);
      return Word::code(&cx.ws, v, l.address + Cost::of(Instr::ldnl, l.offset), l.depth, t);
  }
  return Word(v);
}

Word int16_checked(const Word& w) {
  if (w.value() < -32768 || w.value() > 32767) return w.with_error("INT16 arithmetic overflow");
  return w;
}

Word dyadic_word(const Word& l, const Word& r, Op op) {
  switch (op) {
    case Op::Add: return l + r;
    case Op::Sub: return l - r;
    case Op::Mul: return l * r;
    case Op::Div:
      if (r.value() == 0) return Word::code(l.workspace(), 0, l.load() + r.load() + Cost::of(Instr::div), 2, l.type(), "division by zero");
      return l / r;
    case Op::Rem:
      if (r.value() == 0) return Word::code(l.workspace(), 0, l.load() + r.load() + Cost::of(Instr::rem), 2, l.type(), "division by zero");
      return l % r;
    case Op::Plus: return t800::plus(l, r);
    case Op::Minus: return t800::minus(l, r);
    case Op::Times: return t800::times(l, r);
    case Op::BitAnd: return l & r;
    case Op::BitOr: return l | r;
    case Op::Xor: return l ^ r;
    case Op::Shl: return l << r;
    case Op::Shr: return l >> r;
    default: break;
  }
  throw std::logic_error("occam2run: not a word operator");
}

// The code that converts a REAL on the FPU stack to an INT32 in A (ROUND or TRUNC): `fpint`
// for TRUNC (then round to nearest is exact), the range check and store through a temporary:
// `fprtoi32` (fpint + fpuchki32), `ldlp t; fpstnli32; ldl t` (docs/cost-model.md).
template <class F>
Word real_to_word(Ctx& cx, const t800::Operand<F>& o, ConversionMode mode, Prim target) {
  const F v = o.value;
  const F r = mode == ConversionMode::Trunc ? std::trunc(v) : std::nearbyint(v);
  const char* error = nullptr;
  if (!(r >= static_cast<F>(types::min_value(target)) && r <= static_cast<F>(types::max_value(target)))) error = "conversion out of range";
  const std::int32_t value = error ? 0 : static_cast<std::int32_t>(r);
  const std::uint16_t t = cx.ws.size_words();
  Cost c = o.push;
  if (mode == ConversionMode::Trunc) c += Cost::of(Instr::fpint);
  c += Cost::of(Instr::fprtoi32) + Cost::of(Instr::ldlp, t) + Cost::of(Instr::fpstnli32) + Cost::of(Instr::ldl, t);
  if (target == Prim::Byte && cx.ws.error_checks()) c += Cost::of(Instr::ldc, 256) + Cost::of(Instr::csub0);
  if (o.kind == t800::Operand<F>::Kind::constant && !error) return Word::constant(value, word_type(target));
  return Word::code(&cx.ws, value, c, 1, word_type(target), error);
}

}  // namespace

Word eval_word(Ctx& cx, Activation& a, const Expr& e) {
  const Prim prim = e.type.prim;
  switch (e.kind) {
    case ExprKind::Literal:
      return Word::constant(static_cast<std::int32_t>(literal_int(e)), word_type(prim));
    case ExprKind::Name:
    case ExprKind::Subscript: {
      if (e.constant && e.kind == ExprKind::Name && e.decl->kind != DeclKind::Variable) {
        return Word::constant(static_cast<std::int32_t>(*e.constant), word_type(prim));
      }
      return load_word(cx, locate(cx, a, e));
    }
    case ExprKind::MostPos: return Word::constant(static_cast<std::int32_t>(types::max_value(prim)), word_type(prim));
    case ExprKind::MostNeg: return Word::constant(static_cast<std::int32_t>(types::min_value(prim)), word_type(prim));
    case ExprKind::Size: {
      const Expr& x = *e.operands[0];
      if (!x.type.dims.empty() && x.type.dims[0] >= 0) return Word::constant(static_cast<std::int32_t>(x.type.dims[0]), WordType::int32);
      const Loc l = locate(cx, a, x);
      // an open array's size is a hidden parameter beside its pointer
      return Word::code(&cx.ws, static_cast<std::int32_t>(l.dims.front()), Cost::of(Instr::ldl, l.slot + 1), 1, WordType::int32);
    }
    case ExprKind::Monadic: {
      const Word x = eval_word(cx, a, *e.operands[0]);
      Word r = x;
      switch (e.op) {
        case Op::Neg: r = -x; break;
        case Op::ModNeg: r = t800::minus(Word(0).as(x.type()), x); break;
        case Op::BitNot: r = ~x; break;
        default: throw std::logic_error("occam2run: not a word monadic");
      }
      return prim == Prim::Int16 ? int16_checked(r) : r;
    }
    case ExprKind::Dyadic: {
      const Word l = eval_word(cx, a, *e.operands[0]);
      const Word r = eval_word(cx, a, *e.operands[1]);
      const Word v = dyadic_word(l, r, e.op);
      return prim == Prim::Int16 ? int16_checked(v) : v;
    }
    case ExprKind::Conversion: {
      const Expr& x = *e.operands[0];
      const Prim from = x.type.prim;
      if (from == Prim::Real32) return real_to_word(cx, eval_real<float>(cx, a, x), e.mode, prim);
      if (from == Prim::Real64) return real_to_word(cx, eval_real<double>(cx, a, x), e.mode, prim);
      if (from == Prim::Bool) {
        const Cond c = eval_cond(cx, a, x);
        t800::detail::check(c);
        if (c.is_constant()) return Word::constant(c.value() ? 1 : 0, word_type(prim));
        return Word::code(&cx.ws, c.value() ? 1 : 0, c.as_value(), 1, word_type(prim));
      }
      if (from == Prim::Int64) {
        const std::int64_t v = eval_int64(cx, a, x);
        const char* err = v < types::min_value(prim) || v > types::max_value(prim) ? "conversion out of range" : nullptr;
        // the low word, and the check that the high word is its sign (`csngl`)
        return Word::code(&cx.ws, static_cast<std::int32_t>(v), Cost::of(Instr::csngl), 2, word_type(prim), err);
      }
      const Word w = eval_word(cx, a, x);
      if (prim == Prim::Byte && from != Prim::Byte && from != Prim::Bool) return t800::to_byte(w);
      if (prim == Prim::Int16 && from != Prim::Int16) {
        if (w.value() < -32768 || w.value() > 32767) return w.with_error("conversion out of range");
        return w.as(WordType::int32);
      }
      return w.as(word_type(prim));
    }
    case ExprKind::Call: {
      if (e.decl->kind == DeclKind::Predefined) return intrinsic_word(cx, a, e);
      const auto results = call_function(cx, a, e);
      const std::int32_t v = read_word(results.front().data(), prim);
      return Word::code(&cx.ws, v, Cost{}, 1, word_type(prim));  // left in A by the call (charged)
    }
    default: break;
  }
  throw std::logic_error("occam2run: not a word expression");
}

// ------------------------------------------------------------------------------------- BOOL

namespace {

template <class F>
Cond real_comparison(Ctx& cx, Activation& a, const Expr& e) {
  const auto l = eval_real<F>(cx, a, *e.operands[0]);
  const auto r = eval_real<F>(cx, a, *e.operands[1]);
  bool v = false;
  // fpgt tests B > A; fpeq B = A: a < b is b > a (the operands loaded the other way)
  switch (e.op) {
    case Op::Eq: v = l.value == r.value; break;
    case Op::Ne: v = l.value != r.value; break;
    case Op::Lt: v = l.value < r.value; break;
    case Op::Gt: v = l.value > r.value; break;
    case Op::Le: v = l.value <= r.value; break;
    case Op::Ge: v = l.value >= r.value; break;
    default: break;
  }
  if (l.kind == t800::Operand<F>::Kind::constant && r.kind == t800::Operand<F>::Kind::constant) return Cond::constant(v);
  const bool eq = e.op == Op::Eq || e.op == Op::Ne;
  const Cost test = l.push + r.push + Cost::of(eq ? Instr::fpeq : Instr::fpgt);
  // <> and <= / >= are the test's negation: `eqc 0` to make a value of it
  const bool negated = e.op == Op::Ne || e.op == Op::Le || e.op == Op::Ge;
  const Cost positive = negated ? test + Cost::of(Instr::eqc, 0) : test;
  const Cost negative = negated ? test : test + Cost::of(Instr::eqc, 0);
  return Cond::leaf(v, positive, true, negative, true, nullptr);
}

Cond int64_comparison(Ctx& cx, Activation& a, const Expr& e) {
  const std::int64_t l = eval_int64(cx, a, *e.operands[0]);
  const std::int64_t r = eval_int64(cx, a, *e.operands[1]);
  bool v = false;
  switch (e.op) {
    case Op::Eq: v = l == r; break;
    case Op::Ne: v = l != r; break;
    case Op::Lt: v = l < r; break;
    case Op::Gt: v = l > r; break;
    case Op::Le: v = l <= r; break;
    case Op::Ge: v = l >= r; break;
    default: break;
  }
  // both words compared: `ldiff` on the low words, then the high words (docs/cost-model.md)
  const Cost c = Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldiff) + Cost::of(Instr::gt) + Cost::of(Instr::eqc, 0);
  return Cond::leaf(v, c, true, c + Cost::of(Instr::eqc, 0), true, nullptr);
}

}  // namespace

Cond eval_cond(Ctx& cx, Activation& a, const Expr& e) {
  switch (e.kind) {
    case ExprKind::Literal: return Cond::constant(e.value != 0);
    case ExprKind::Name:
    case ExprKind::Subscript: {
      if (e.constant && e.kind == ExprKind::Name && e.decl->kind != DeclKind::Variable) return Cond::constant(*e.constant != 0);
      const Word w = load_word(cx, locate(cx, a, e));
      if (w.is_constant()) return Cond::constant(w.value() != 0);
      return Cond::leaf(w.value() != 0, w.load(), true, w.load() + Cost::of(Instr::eqc, 0), true, w.error());
    }
    case ExprKind::Monadic: return !eval_cond(cx, a, *e.operands[0]);
    case ExprKind::Dyadic: {
      const Expr& l = *e.operands[0];
      if (e.op == Op::And) {
        const Cond lc = eval_cond(cx, a, l);
        return lc && eval_cond(cx, a, *e.operands[1]);  // the right side's code runs only if the left is TRUE
      }
      if (e.op == Op::Or) {
        const Cond lc = eval_cond(cx, a, l);
        return lc || eval_cond(cx, a, *e.operands[1]);
      }
      const Prim p = l.type.prim;
      if (p == Prim::Real32) return real_comparison<float>(cx, a, e);
      if (p == Prim::Real64) return real_comparison<double>(cx, a, e);
      if (p == Prim::Int64) return int64_comparison(cx, a, e);
      if (p == Prim::Bool) {
        const Cond lc = eval_cond(cx, a, l);
        const Cond rc = eval_cond(cx, a, *e.operands[1]);
        const bool v = e.op == Op::Eq ? lc.value() == rc.value() : lc.value() != rc.value();
        if (lc.is_constant() && rc.is_constant()) return Cond::constant(v);
        const Word lw = Word::code(&cx.ws, lc.value(), lc.is_constant() ? Cost::of(Instr::ldc, lc.value()) : lc.as_value(), 1, WordType::int32);
        const Word rw = Word::code(&cx.ws, rc.value(), rc.is_constant() ? Cost::of(Instr::ldc, rc.value()) : rc.as_value(), 1, WordType::int32);
        return e.op == Op::Eq ? (lw == rw) : (lw != rw);
      }
      const Word lw = eval_word(cx, a, l);
      const Word rw = eval_word(cx, a, *e.operands[1]);
      switch (e.op) {
        case Op::Eq: return lw == rw;
        case Op::Ne: return lw != rw;
        case Op::Lt: return lw < rw;
        case Op::Gt: return lw > rw;
        case Op::Le: return lw <= rw;
        case Op::Ge: return lw >= rw;
        case Op::After: return t800::minus(lw, rw) > Word(0);  // (a MINUS b) > 0: `diff; ldc 0; gt`
        default: break;
      }
      break;
    }
    case ExprKind::Conversion: {
      const Word w = eval_word(cx, a, *e.operands[0]);
      t800::detail::check(w);
      if (w.value() != 0 && w.value() != 1) return Cond::leaf(false, w.load(), true, w.load(), true, "conversion out of range");
      if (w.is_constant()) return Cond::constant(w.value() != 0);
      // BOOL x: x must be 0 or 1 (`ldc 2; csub0`)
      const Cost c = w.load() + (cx.ws.error_checks() ? Cost::of(Instr::ldc, 2) + Cost::of(Instr::csub0) : Cost{});
      return Cond::leaf(w.value() != 0, c, true, c + Cost::of(Instr::eqc, 0), true, nullptr);
    }
    case ExprKind::Call: {
      if (e.decl->kind == DeclKind::Predefined) return intrinsic_cond(cx, a, e);
      const auto results = call_function(cx, a, e);
      const bool v = read_word(results.front().data(), Prim::Bool) != 0;
      return Cond::leaf(v, Cost{}, true, Cost::of(Instr::eqc, 0), true, nullptr);
    }
    default: break;
  }
  throw std::logic_error("occam2run: not a BOOL expression");
}

// ------------------------------------------------------------------------------------- REAL

namespace {

template <class F>
constexpr Prim real_prim() {
  return std::is_same_v<F, float> ? Prim::Real32 : Prim::Real64;
}

template <class F>
t800::Operand<F> load_real(const Loc& l) {
  const F v = read_as<F>(l.data);
  switch (l.kind) {
    case Loc::Kind::constant: return t800::detail::constant_operand(v);
    case Loc::Kind::local: return t800::detail::local_operand(v, l.slot);
    case Loc::Kind::pointer:
      if (l.offset == 0) return t800::detail::by_reference_operand(v, l.slot);
      [[fallthrough]];
    case Loc::Kind::code: {
      const Cost address = l.base();
      return {v, t800::Operand<F>::Kind::by_reference, 1, address, address + Cost::of(t800::FpTraits<F>::load)};
    }
  }
  return t800::detail::constant_operand(v);
}

template <class F>
t800::Operand<F> stack(Ctx& cx, F v, int depth) {
  return t800::Fp<F>(cx.ws, v, static_cast<std::uint8_t>(depth)).operand();
}

// A word in A converted to a REAL: through a temporary (`stl t; ldlp t; fpi32tor`), or straight
// from a variable (`ldlp n; fpi32tor`).
template <class F>
t800::Operand<F> word_to_real(Ctx& cx, const Word& w, ConversionMode mode) {
  t800::detail::check(w);
  F v = static_cast<F>(w.value());  // to nearest (ROUND); REAL64 holds every INT32 exactly
  if (mode == ConversionMode::Trunc && std::abs(static_cast<double>(v)) > std::abs(static_cast<double>(w.value()))) {
    v = std::nextafter(v, F{0});  // TRUNC: toward zero
  }
  if (w.is_constant()) return t800::detail::constant_operand(v);
  const Instr conv = std::is_same_v<F, float> ? Instr::fpi32tor32 : Instr::fpi32tor64;
  Cost c;
  if (w.kind() == Word::Kind::local) c = Cost::of(Instr::ldlp, w.slot()) + Cost::of(conv);
  else c = w.load() + Cost::of(Instr::stl, cx.ws.size_words()) + Cost::of(Instr::ldlp, cx.ws.size_words()) + Cost::of(conv);
  cx.ws.charge(c);
  return stack<F>(cx, v, 1);
}

// An argument of a maths library routine, made ready as the C++ kernels pass it
// (inmos_maths.cpp): a VAL REAL32 by value in a word (`ldl n`; an expression stored first to a
// temporary: `ldlp t; fpstnlsn`, then `ldl t`), a VAL REAL64 by reference (`ldlp n`; `ldlp t;
// fpstnldb`, then `ldlp t`). The expression's code is charged here; `load` is left for the call,
// which loads its arguments last first (maths_routines.hpp).
template <class F>
struct Passed {
  F value;
  Cost load;
};

template <class F>
Passed<F> ready_argument(Ctx& cx, Activation& a, const Expr& x, std::uint16_t temp) {
  constexpr bool single = std::is_same_v<F, float>;
  if (x.kind == ExprKind::Name || x.kind == ExprKind::Subscript) {
    const Loc l = locate(cx, a, x);
    const F v = read_as<F>(l.data);
    switch (l.kind) {
      case Loc::Kind::local: return {v, Cost::of(single ? Instr::ldl : Instr::ldlp, l.slot)};
      case Loc::Kind::pointer: return {v, single ? Cost::of(Instr::ldl, l.slot) + Cost::of(Instr::ldnl, l.offset) : l.base()};
      case Loc::Kind::code: return {v, single ? l.base() + Cost::of(Instr::ldnl, 0) : l.base()};
      case Loc::Kind::constant: return {v, single ? Cost::of(Instr::ldc, std::bit_cast<std::int32_t>(static_cast<float>(v))) : l.base()};
    }
  }
  const t800::Operand<F> o = eval_real<F>(cx, a, x);
  if (o.kind == t800::Operand<F>::Kind::constant) {
    if constexpr (single) return {o.value, Cost::of(Instr::ldc, std::bit_cast<std::int32_t>(o.value))};
    else return {o.value, t800::detail::kConstantAddress};
  }
  cx.ws.charge(o.push + Cost::of(Instr::ldlp, temp) + Cost::of(t800::FpTraits<F>::store));
  return {o.value, Cost::of(single ? Instr::ldl : Instr::ldlp, temp)};
}

// A maths library routine's call (maths_routines.hpp): its arguments made ready in order, each
// expression in a temporary of its own, then loaded last first, then the library's code.
template <class F>
t800::Fp<F> call_maths_routine(Ctx& cx, Activation& a, const Expr& e, const kernels::MathsRoutine& routine) {
  const std::uint16_t temp = cx.ws.size_words();
  const Passed<F> x = ready_argument<F>(cx, a, *e.operands[0], temp);
  return std::visit(
      [&](auto body) -> t800::Fp<F> {
        using Body = decltype(body);
        if constexpr (std::is_same_v<Body, t800::Fp<F> (*)(t800::Workspace&, F)>) {
          cx.ws.charge(x.load);
          return body(cx.ws, x.value);
        } else if constexpr (std::is_same_v<Body, t800::Fp<F> (*)(t800::Workspace&, F, F)>) {
          const Passed<F> y = ready_argument<F>(cx, a, *e.operands[1], temp + (std::is_same_v<F, float> ? 1 : 2));
          cx.ws.charge(y.load + x.load);
          return body(cx.ws, x.value, y.value);
        } else if constexpr (std::is_same_v<Body, t800::Fp<F> (*)(t800::Workspace&, F, std::int32_t)>) {
          const Word n = eval_word(cx, a, *e.operands[1]);
          t800::detail::check(n);
          cx.ws.charge(n.load() + x.load);
          return body(cx.ws, x.value, n.value());
        } else {
          throw std::logic_error(e.decl->name + ": the routine's precision is not its call's");
        }
      },
      routine.body);
}

template <class F>
t800::Operand<F> predefined_real(Ctx& cx, Activation& a, const Expr& e) {
  const std::string& n = e.decl->name;
  const Expr& x = *e.operands[0];
  if (n == "ABS" || n == "DABS") {
    const t800::Operand<F> arg = eval_real<F>(cx, a, x);
    const F v = arg.value < 0 ? -arg.value : arg.value;
    if (arg.kind == t800::Operand<F>::Kind::constant) return t800::detail::constant_operand(v);
    cx.ws.charge(arg.push + t800::selector_cost(Instr::fpuabs));
    return stack<F>(cx, v, arg.depth);
  }
  if (n == "SQRT" || n == "DSQRT") {
    // the FPU's square root: fpusqrtfirst, steps (2 for REAL32, 5 for REAL64), fpusqrtlast,
    // each a selector op (t800-timing.md §4; the step counts are a recollection, L)
    const t800::Operand<F> arg = eval_real<F>(cx, a, x);
    const F v = std::sqrt(arg.value);  // IEEE 754's correctly rounded root, as the FPU gives it
    if (arg.kind == t800::Operand<F>::Kind::constant) return t800::detail::constant_operand(v);
    Cost c = arg.push + t800::selector_cost(Instr::fpusqrtfirst);
    for (int i = 0; i < (std::is_same_v<F, float> ? 2 : 5); ++i) c += t800::selector_cost(Instr::fpusqrtstep);
    cx.ws.charge(c + t800::selector_cost(Instr::fpusqrtlast));
    return stack<F>(cx, v, arg.depth);
  }
  // the maths library's own code, as the C++ kernels call it (maths_routines.hpp)
  const kernels::MathsRoutine* routine = kernels::find_maths_routine(n);
  if (routine == nullptr) throw std::logic_error(n + " is not a costed library routine");
  return call_maths_routine<F>(cx, a, e, *routine).operand();
}

}  // namespace

template <class F>
t800::Operand<F> eval_real(Ctx& cx, Activation& a, const Expr& e) {
  switch (e.kind) {
    case ExprKind::Literal: {
      const F v = static_cast<F>(std::stod(e.text));
      return t800::detail::constant_operand(v);
    }
    case ExprKind::Name:
    case ExprKind::Subscript: return load_real<F>(locate(cx, a, e));
    case ExprKind::MostPos: return t800::detail::constant_operand(std::numeric_limits<F>::max());
    case ExprKind::MostNeg: return t800::detail::constant_operand(std::numeric_limits<F>::lowest());
    case ExprKind::Monadic: {
      const t800::Operand<F> x = eval_real<F>(cx, a, *e.operands[0]);
      if (x.kind == t800::Operand<F>::Kind::constant) return t800::detail::constant_operand<F>(-x.value);
      // no negate instruction: 0 - x (costed.hpp's unary minus)
      cx.ws.charge(Cost::of(t800::FpTraits<F>::zero) + x.push + Cost::of(Instr::fpsub));
      cx.ws.fpu_started(Instr::fpsub);
      return stack<F>(cx, -x.value, std::max<int>(2, x.depth + 1));
    }
    case ExprKind::Dyadic: {
      const t800::Operand<F> l = eval_real<F>(cx, a, *e.operands[0]);
      const t800::Operand<F> r = eval_real<F>(cx, a, *e.operands[1]);
      t800::BinOp op = t800::BinOp::add;
      switch (e.op) {
        case Op::Add: op = t800::BinOp::add; break;
        case Op::Sub: op = t800::BinOp::sub; break;
        case Op::Mul: op = t800::BinOp::mul; break;
        case Op::Div: op = t800::BinOp::div; break;
        case Op::Rem: op = t800::BinOp::rem; break;
        default: throw t800::RunTimeError(std::string("REAL operator ") + to_string(e.op) + " is not costed yet");
      }
      const t800::Operand<F> out = t800::detail::binary(cx.ws, l, r, op).operand();
      // The FPU's error flag, which the store's fpchkerr turns into the processor's (HALT mode):
      // set here by an infinity or NaN made from finite operands.
      if (cx.ws.error_checks() && std::isfinite(l.value) && std::isfinite(r.value) && !std::isfinite(out.value)) {
        if (r.value == 0 && (op == t800::BinOp::div || op == t800::BinOp::rem)) fail("REAL division by zero");
        fail(std::isnan(out.value) ? "REAL invalid operation" : "REAL arithmetic overflow");
      }
      return out;
    }
    case ExprKind::Conversion: {
      const Expr& x = *e.operands[0];
      const Prim from = x.type.prim;
      if (from == real_prim<F>()) return eval_real<F>(cx, a, x);
      if constexpr (std::is_same_v<F, double>) {
        if (from == Prim::Real32) {
          const t800::Operand<float> o = eval_real<float>(cx, a, x);
          if (o.kind == t800::Operand<float>::Kind::constant) return t800::detail::constant_operand(static_cast<double>(o.value));
          cx.ws.charge(o.push + t800::selector_cost(Instr::fpur32tor64));
          return stack<double>(cx, static_cast<double>(o.value), o.depth);
        }
      } else {
        if (from == Prim::Real64) {
          const t800::Operand<double> o = eval_real<double>(cx, a, x);
          const float v = static_cast<float>(o.value);  // round to nearest, the FPU's default mode
          if (o.kind == t800::Operand<double>::Kind::constant) return t800::detail::constant_operand(v);
          cx.ws.charge(o.push + t800::selector_cost(Instr::fpur64tor32));
          return stack<float>(cx, v, o.depth);
        }
      }
      if (from == Prim::Int64) {
        const std::int64_t v = eval_int64(cx, a, x);
        // `ldlp t; fpb32tor64`-style sequences are not in the table: the two words' conversion
        // is charged as two fpi32tor conversions and an add (docs/cost-model.md)
        cx.ws.charge(Cost::of(Instr::fpi32tor64) + Cost::of(Instr::fpi32tor64) + Cost::of(Instr::fpadd));
        return stack<F>(cx, static_cast<F>(v), 2);
      }
      return word_to_real<F>(cx, eval_word(cx, a, x), e.mode);
    }
    case ExprKind::Call: {
      if (e.decl->kind == DeclKind::Predefined && is_intrinsic(e.decl->name)) return intrinsic_real<F>(cx, a, e);
      if (e.decl->kind == DeclKind::Predefined) return predefined_real<F>(cx, a, e);
      const auto results = call_function(cx, a, e);
      return stack<F>(cx, read_as<F>(results.front().data()), 1);  // RESULT left on the FPU stack
    }
    default: break;
  }
  throw std::logic_error("occam2run: not a REAL expression");
}

template t800::Operand<float> eval_real<float>(Ctx&, Activation&, const Expr&);
template t800::Operand<double> eval_real<double>(Ctx&, Activation&, const Expr&);

// ------------------------------------------------------------------------------------ INT64

std::int64_t eval_int64(Ctx& cx, Activation& a, const Expr& e) {
  auto two_words = [&](const Loc& l) {
    if (l.kind == Loc::Kind::local) cx.ws.charge(Cost::of(Instr::ldl, l.slot) + Cost::of(Instr::ldl, l.slot + 1));
    else if (l.kind != Loc::Kind::constant) cx.ws.charge(l.base() + Cost::of(Instr::ldnl, 0) + l.base() + Cost::of(Instr::ldnl, 1));
    return read_as<std::int64_t>(l.data);
  };
  switch (e.kind) {
    case ExprKind::Literal: return literal_int(e);
    case ExprKind::Name:
    case ExprKind::Subscript: return two_words(locate(cx, a, e));
    case ExprKind::MostPos: return std::numeric_limits<std::int64_t>::max();
    case ExprKind::MostNeg: return std::numeric_limits<std::int64_t>::min();
    case ExprKind::Monadic: {
      const std::int64_t x = eval_int64(cx, a, *e.operands[0]);
      const auto u = static_cast<std::uint64_t>(x);
      cx.ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldiff) + Cost::of(Instr::ldiff));
      if (e.op == Op::BitNot) return static_cast<std::int64_t>(~u);
      if (e.op == Op::Neg && x == std::numeric_limits<std::int64_t>::min()) fail("INT64 arithmetic overflow");
      return static_cast<std::int64_t>(0 - u);
    }
    case ExprKind::Dyadic: {
      const std::int64_t l = eval_int64(cx, a, *e.operands[0]);
      const std::int64_t r = eval_int64(cx, a, *e.operands[1]);
      const auto ul = static_cast<std::uint64_t>(l), ur = static_cast<std::uint64_t>(r);
      std::int64_t out = 0;
      // per word: `ladd`/`lsub` (checked) or `lsum`/`ldiff` (modulo), `lmul` for products
      switch (e.op) {
        case Op::Add:
          if (__builtin_add_overflow(l, r, &out)) fail("INT64 arithmetic overflow");
          cx.ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::lsum) + Cost::of(Instr::ladd));
          return out;
        case Op::Sub:
          if (__builtin_sub_overflow(l, r, &out)) fail("INT64 arithmetic overflow");
          cx.ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldiff) + Cost::of(Instr::lsub));
          return out;
        case Op::Mul:
          if (__builtin_mul_overflow(l, r, &out)) fail("INT64 arithmetic overflow");
          cx.ws.charge(Cost::of(Instr::lmul) + Cost::of(Instr::lmul) + Cost::of(Instr::lmul) + Cost::of(Instr::lsum));
          return out;
        case Op::Plus: cx.ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::lsum) + Cost::of(Instr::lsum)); return static_cast<std::int64_t>(ul + ur);
        case Op::Minus: cx.ws.charge(Cost::of(Instr::ldc, 0) + Cost::of(Instr::ldiff) + Cost::of(Instr::ldiff)); return static_cast<std::int64_t>(ul - ur);
        case Op::Times: cx.ws.charge(Cost::of(Instr::lmul) + Cost::of(Instr::lmul) + Cost::of(Instr::lmul)); return static_cast<std::int64_t>(ul * ur);
        case Op::Div:
        case Op::Rem:
          if (r == 0 || (l == std::numeric_limits<std::int64_t>::min() && r == -1)) fail("INT64 arithmetic overflow");
          // a long division is a library routine's loop of ldiv steps
          cx.ws.charge(Cost::of(Instr::ldiv) + Cost::of(Instr::ldiv) + Cost::of(Instr::ldiv));
          return e.op == Op::Div ? l / r : l % r;
        case Op::BitAnd: cx.ws.charge(Cost::of(Instr::and_) + Cost::of(Instr::and_)); return l & r;
        case Op::BitOr: cx.ws.charge(Cost::of(Instr::or_) + Cost::of(Instr::or_)); return l | r;
        case Op::Xor: cx.ws.charge(Cost::of(Instr::xor_) + Cost::of(Instr::xor_)); return l ^ r;
        case Op::Shl:
        case Op::Shr: {
          const std::int64_t n = r;
          if (n < 0 || n > 64) fail("shift count out of range");
          cx.ws.op_plus(e.op == Op::Shl ? Instr::lshl_base : Instr::lshr_base, static_cast<std::uint32_t>(n));
          if (n == 64) return 0;
          return static_cast<std::int64_t>(e.op == Op::Shl ? ul << n : ul >> n);
        }
        default: break;
      }
      break;
    }
    case ExprKind::Conversion: {
      const Expr& x = *e.operands[0];
      const Prim from = x.type.prim;
      if (from == Prim::Int64) return eval_int64(cx, a, x);
      if (from == Prim::Real32 || from == Prim::Real64) {
        const double v = from == Prim::Real32 ? eval_real<float>(cx, a, x).value : eval_real<double>(cx, a, x).value;
        const double r = e.mode == ConversionMode::Trunc ? std::trunc(v) : std::nearbyint(v);
        if (!(r >= -9.2233720368547758e18 && r < 9.2233720368547758e18)) fail("conversion out of range");
        cx.ws.charge(Cost::of(Instr::fpint) + Cost::of(Instr::fpstnli32) + Cost::of(Instr::fpstnli32));
        return static_cast<std::int64_t>(r);
      }
      const Word w = eval_word(cx, a, x);
      t800::detail::check(w);
      cx.ws.charge(w.load() + Cost::of(Instr::xdble));
      return w.value();
    }
    case ExprKind::Call: {
      const auto results = call_function(cx, a, e);
      return read_as<std::int64_t>(results.front().data());
    }
    default: break;
  }
  throw std::logic_error("occam2run: not an INT64 expression");
}

// ----------------------------------------------------------------------------- any as bytes

void eval_bytes(Ctx& cx, Activation& a, const Expr& e, std::byte* out, bool charge) {
  const types::Type& t = e.type;
  if (t.is_array()) {
    if (e.kind == ExprKind::String) {
      std::memcpy(out, e.text.data(), e.text.size());
      return;
    }
    if (e.kind == ExprKind::Table) {
      const std::size_t each = e.operands.empty() ? 0 : element_bytes(t.prim) * [&] {
        std::size_t n = 1;
        for (std::size_t i = 1; i < t.dims.size(); ++i) n *= static_cast<std::size_t>(t.dims[i]);
        return n;
      }();
      for (std::size_t i = 0; i < e.operands.size(); ++i) eval_bytes(cx, a, *e.operands[i], out + i * each, charge);
      return;
    }
    const Loc l = locate(cx, a, e);
    std::memcpy(out, l.data, l.bytes());
    return;
  }
  switch (t.prim) {
    case Prim::Real32: {
      const auto o = eval_real<float>(cx, a, e);
      if (charge) cx.ws.charge(o.push);
      write_as<float>(out, o.value);
      return;
    }
    case Prim::Real64: {
      const auto o = eval_real<double>(cx, a, e);
      if (charge) cx.ws.charge(o.push);
      write_as<double>(out, o.value);
      return;
    }
    case Prim::Int64: write_as<std::int64_t>(out, eval_int64(cx, a, e)); return;
    case Prim::Bool: {
      const Cond c = eval_cond(cx, a, e);
      t800::detail::check(c);
      if (charge && !c.is_constant()) cx.ws.charge(c.as_value());
      write_word(out, Prim::Bool, c.value() ? 1 : 0);
      return;
    }
    case Prim::Chan:
    case Prim::Timer: {
      const Loc l = locate(cx, a, e);
      std::memcpy(out, l.data, 8);
      return;
    }
    default: {
      const Word w = eval_word(cx, a, e);
      t800::detail::check(w);
      if (charge) cx.ws.charge(w.load());
      write_word(out, t.prim, w.value());
      return;
    }
  }
}

// ------------------------------------------------------------------------------- assignment

void store_bytes(const Loc& target, const std::byte* value, std::size_t bytes) { std::memcpy(target.data, value, bytes); }

namespace {

template <class F>
void assign_real(Ctx& cx, const Loc& l, const t800::Operand<F>& v) {
  write_as<F>(l.data, v.value);
  if (v.kind == t800::Operand<F>::Kind::constant && l.kind == Loc::Kind::local) {
    // a folded constant: its bits by ldc/stl (costed.hpp assign_constant)
    if constexpr (std::is_same_v<F, float>) {
      cx.ws.charge(Cost::of(Instr::ldc, std::bit_cast<std::int32_t>(v.value)) + Cost::of(Instr::stl, l.slot));
    } else {
      const auto bits = std::bit_cast<std::uint64_t>(v.value);
      cx.ws.charge(Cost::of(Instr::ldc, static_cast<std::int32_t>(bits & 0xffffffffu)) + Cost::of(Instr::stl, l.slot) +
                   Cost::of(Instr::ldc, static_cast<std::int32_t>(bits >> 32)) + Cost::of(Instr::stl, l.slot + 1));
    }
    return;
  }
  const Cost address = l.kind == Loc::Kind::local ? Cost::of(Instr::ldlp, l.slot) : l.base();
  // the value on the FPU stack, then `address; fpstnl` (and fpchkerr in the default error mode)
  cx.ws.charge(v.push);
  Cost store = address + Cost::of(t800::FpTraits<F>::store);
  if (cx.ws.error_checks()) store += Cost::of(Instr::fpchkerr);
  cx.ws.charge_after_fpu(store, l.kind == Loc::Kind::local ? address.cycles() : 0);
}

void assign_word(Ctx& cx, const Loc& l, const Word& w, Prim prim) {
  t800::detail::check(w);
  if (prim == Prim::Byte && (w.value() < 0 || w.value() > 255)) throw t800::RunTimeError("BYTE out of range");
  cx.ws.charge(w.load() + l.word_store(byte_sized(prim)));
  write_word(l.data, prim, w.value());
}

}  // namespace

void assign_to(Ctx& cx, Activation& a, const Loc& dst, const Expr& value) {
  switch (dst.prim) {
    case Prim::Real32: assign_real(cx, dst, eval_real<float>(cx, a, value)); return;
    case Prim::Real64: assign_real(cx, dst, eval_real<double>(cx, a, value)); return;
    case Prim::Bool: {
      const Cond c = eval_cond(cx, a, value);
      t800::detail::check(c);
      assign_word(cx, dst, Word::code(&cx.ws, c.value() ? 1 : 0, c.is_constant() ? Cost::of(Instr::ldc, c.value() ? 1 : 0) : c.as_value(), 1,
                                      WordType::int32),
                  Prim::Bool);
      return;
    }
    case Prim::Int64: {
      const std::int64_t v = eval_int64(cx, a, value);
      cx.ws.charge(Cost::of(Instr::stl, dst.slot) + Cost::of(Instr::stl, dst.slot + 1));
      write_as<std::int64_t>(dst.data, v);
      return;
    }
    default: assign_word(cx, dst, eval_word(cx, a, value), dst.prim); return;
  }
}

void assign(Ctx& cx, Activation& a, const Expr& target, const Expr& value) {
  const types::Type& t = target.type;
  if (t.is_array()) {
    // a block move: `source; target; ldc bytes; move` (2w + 8 cycles)
    const Loc dst = locate(cx, a, target);
    std::vector<std::byte> tmp(dst.bytes());
    const Loc src = locate(cx, a, value);
    if (src.bytes() != dst.bytes()) throw t800::RunTimeError("array sizes differ in an assignment");
    std::memcpy(tmp.data(), src.data, tmp.size());
    std::memcpy(dst.data, tmp.data(), tmp.size());
    const std::uint64_t words = (tmp.size() + 3) / 4;
    cx.ws.charge(src.base() + dst.base() + Cost::of(Instr::ldc, static_cast<std::int64_t>(tmp.size())) +
                 Cost::of(Instr::move_base) + Cost::copy(words));
    return;
  }
  if ((t.prim == Prim::Real32 || t.prim == Prim::Real64) && (value.kind == ExprKind::Name || value.kind == ExprKind::Subscript)) {
    const Loc src = locate(cx, a, value);
    if (src.kind != Loc::Kind::constant) {
      // x := y of REALs is a data move, word by word (`ldl y; stl x`), no FPU (costed.hpp's
      // Real::operator=(const Real&))
      const Loc dst = locate(cx, a, target);
      const int words = t.prim == Prim::Real32 ? 1 : 2;
      auto word = [](const Loc& l, int w, bool store) {
        const Instr local = store ? Instr::stl : Instr::ldl, through = store ? Instr::stnl : Instr::ldnl;
        if (l.kind == Loc::Kind::local) return Cost::of(local, l.slot + w);
        return l.base() + Cost::of(through, w);
      };
      Cost c;
      for (int w = 0; w < words; ++w) c += word(src, w, false) + word(dst, w, true);
      cx.ws.charge(c);
      std::memcpy(dst.data, src.data, element_bytes(t.prim));
      return;
    }
  }
  switch (t.prim) {
    case Prim::Real32: {
      const auto v = eval_real<float>(cx, a, value);
      assign_real(cx, locate(cx, a, target), v);
      return;
    }
    case Prim::Real64: {
      const auto v = eval_real<double>(cx, a, value);
      assign_real(cx, locate(cx, a, target), v);
      return;
    }
    case Prim::Int64: {
      const std::int64_t v = eval_int64(cx, a, value);
      const Loc l = locate(cx, a, target);
      if (l.kind == Loc::Kind::local) cx.ws.charge(Cost::of(Instr::stl, l.slot) + Cost::of(Instr::stl, l.slot + 1));
      else cx.ws.charge(l.base() + Cost::of(Instr::stnl, 0) + l.base() + Cost::of(Instr::stnl, 1));
      write_as<std::int64_t>(l.data, v);
      return;
    }
    case Prim::Bool: {
      const Cond c = eval_cond(cx, a, value);
      t800::detail::check(c);
      const Word w = Word::code(&cx.ws, c.value() ? 1 : 0, c.is_constant() ? Cost::of(Instr::ldc, c.value() ? 1 : 0) : c.as_value(), 1,
                                WordType::int32);
      assign_word(cx, locate(cx, a, target), w, Prim::Bool);
      return;
    }
    default: {
      const Word w = eval_word(cx, a, value);
      assign_word(cx, locate(cx, a, target), w, t.prim);
      return;
    }
  }
}

}  // namespace t800emu::occam2run
