#include "emulator/occam2run/intrinsics.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "emulator/t800/condition.hpp"
#include "emulator/t800/costed_int.hpp"
#include "emulator/t800/run_time_error.hpp"

namespace t800emu::occam2run {

using namespace occam2;
using t800::Cond;
using t800::Cost;
using t800::Instr;
using t800::Word;
using t800::WordType;

namespace {

constexpr std::array<std::string_view, 28> kInline = {
    "LONGADD",     "LONGSUB",    "LONGSUM",     "LONGDIFF",  "LONGPROD",   "LONGDIV",    "SHIFTRIGHT",
    "SHIFTLEFT",   "NORMALISE",  "ASHIFTRIGHT", "ASHIFTLEFT", "ROTATERIGHT", "ROTATELEFT", "FRACMUL",
    "MULBY2",      "DMULBY2",    "DIVBY2",      "DDIVBY2",   "FPINT",      "DFPINT",     "ISNAN",
    "DISNAN",      "NOTFINITE",  "DNOTFINITE",  "ORDERED",   "DORDERED",   "MINUSX",     "DMINUSX"};

template <std::size_t N>
bool among(const std::array<std::string_view, N>& names, std::string_view n) {
  for (std::string_view x : names) {
    if (x == n) return true;
  }
  return false;
}

std::uint32_t u(std::int32_t v) { return static_cast<std::uint32_t>(v); }
std::int32_t s(std::uint64_t v) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(v)); }

// The word operands of a call, each evaluated (its code not yet charged) and its own errors
// raised first, as the operand's code would raise them before the routine's.
std::vector<Word> word_args(Ctx& cx, Activation& a, const Expr& call) {
  std::vector<Word> out;
  for (const auto& o : call.operands) {
    out.push_back(eval_word(cx, a, *o));
    t800::detail::check(out.back());
  }
  return out;
}

// One value pushed onto the integer stack: its code and the registers that code needs.
struct Push {
  Cost code;
  int depth;
};
Push push(const Word& w) { return {w.load(), w.depth()}; }

// The pushes in order, the first ending deepest (in C of three). The i-th push finds i
// registers taken: one that needs more than the 3 - i left is evaluated first into a
// temporary (`code; stl t`) and reloaded in its turn (`ldl t`), as occ21-asm on
// LONGADD (a + b, b * c, c - a) shows: `a; b; add; stl t; c; a; sub; b; c; mul; ldl t; ladd`.
Cost push_in_order(Ctx& cx, std::vector<Push> pushes) {
  Cost first, rest;
  std::uint16_t temp = cx.ws.size_words();
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    Push& p = pushes[i];
    if (p.depth + static_cast<int>(i) > 3) {
      first += p.code + Cost::of(Instr::stl, temp);
      p = {Cost::of(Instr::ldl, temp), 1};
      ++temp;
    }
    rest += p.code;
  }
  return first + rest;
}

// lshl / lshr by n places: n + 3 cycles below 32, n - 28 from 32 (cost_table.hpp).
Cost long_shift(Instr i, std::int32_t places) {
  return Cost::of(i) + Cost::cycles_only(t800::long_shift_extra(u(places)));
}

// A variable count of ASHIFTRIGHT/ASHIFTLEFT/ROTATE*: checked into 0..32 (`ldc 33; csub0`,
// kept by occ21 even with -k).
Push checked_places(const Word& n) {
  return {n.load() + Cost::of(Instr::ldc, 33) + Cost::of(Instr::csub0), std::max(n.depth(), 2)};
}
const char* places_error(std::int32_t n) { return n < 0 || n > 32 ? "shift count out of range" : nullptr; }

// The double-length value (hi, lo) shifted by n places, n any unsigned count (0 past 63).
std::uint64_t shift64(std::uint64_t v, std::uint32_t n, bool left) {
  if (n >= 64) return 0;
  return left ? v << n : v >> n;
}
std::uint64_t join(std::int32_t hi, std::int32_t lo) { return (std::uint64_t{u(hi)} << 32) | u(lo); }

Word code_word(Ctx& cx, std::int32_t v, Cost c, int depth, const char* error) {
  return Word::code(&cx.ws, v, c, depth, WordType::int32, error);
}

// ASHIFTRIGHT (x, n), ASHIFTLEFT (x, n): x widened by xdble and shifted as a double word, the
// low word kept (the left shift checked by csngl). occ21-asm: with n a constant
// `x; xdble; ldc n; lshr`; else `n; ldc 33; csub0; stl t; x; xdble; ldl t; lshr` (lshl; csngl).
Word arithmetic_shift(Ctx& cx, const Word& x, const Word& n, bool left) {
  const auto wide = static_cast<std::uint64_t>(static_cast<std::int64_t>(x.value()));
  const std::uint32_t places = u(n.value());
  std::int64_t r = 0;
  if (left) r = static_cast<std::int64_t>(shift64(wide, places, true));
  else r = places >= 64 ? (x.value() < 0 ? -1 : 0) : static_cast<std::int64_t>(x.value()) >> places;
  const Instr op = left ? Instr::lshl_base : Instr::lshr_base;
  Cost c;
  const char* error = places_error(n.value());
  if (n.is_constant()) {
    c = x.load() + Cost::of(Instr::xdble) + Cost::of(Instr::ldc, n.value()) + long_shift(op, n.value());
  } else {
    const std::uint16_t t = cx.ws.size_words();
    c = checked_places(n).code + Cost::of(Instr::stl, t) + x.load() + Cost::of(Instr::xdble) + Cost::of(Instr::ldl, t) +
        long_shift(op, error ? 0 : n.value());
  }
  if (left) {
    c += Cost::of(Instr::csngl);
    if (error == nullptr && (r < std::numeric_limits<std::int32_t>::min() || r > std::numeric_limits<std::int32_t>::max())) {
      error = "ASHIFTLEFT arithmetic overflow";
    }
  }
  return code_word(cx, static_cast<std::int32_t>(r), c, 3, error);
}

// ROTATERIGHT (x, n): (x, x) shifted right, the low word; ROTATELEFT (x, n): (0, x) shifted
// left, its two words or-ed. occ21-asm, x a variable: `x; x; ldc n; lshr`, `x; n; ldc 33;
// csub0; x; rev; lshr`, `ldc 0; x; ldc n; lshl; or`, `ldc 0; n; ldc 33; csub0; x; rev; lshl;
// or`; x an expression (a + c): `x; dup; ldc n; lshr`, `x; n; ldc 33; csub0; ldc 0; rev; lshr;
// or` ((x, 0) shifted), and `n; ldc 33; csub0; stl t; ldc 0; x; ldl t; lshl; or`.
Word rotation(Ctx& cx, const Word& x, const Word& n, bool left) {
  const std::uint32_t places = u(n.value()) % 32;
  const std::uint32_t v = u(x.value());
  const std::uint32_t r = places == 0 ? v : left ? (v << places) | (v >> (32 - places)) : (v >> places) | (v << (32 - places));
  const char* error = places_error(n.value());
  const bool reload = x.depth() == 1;  // a variable or constant is loaded again
  const Push count = {Cost::of(Instr::ldc, n.value()), 1};
  const Push zero = {Cost::of(Instr::ldc, 0), 1};
  const Cost rev = Cost::of(Instr::rev), or_ = Cost::of(Instr::or_);
  Cost c;
  if (left) {
    if (n.is_constant()) c = push_in_order(cx, {zero, push(x), count});
    else if (reload) c = push_in_order(cx, {zero, checked_places(n), push(x)}) + rev;
    else {
      const std::uint16_t t = cx.ws.size_words();
      c = checked_places(n).code + Cost::of(Instr::stl, t) + push_in_order(cx, {zero, push(x), {Cost::of(Instr::ldl, t), 1}});
    }
    c += long_shift(Instr::lshl_base, error ? 0 : n.value()) + or_;
  } else {
    if (n.is_constant()) c = reload ? push_in_order(cx, {push(x), push(x), count}) : x.load() + Cost::of(Instr::dup) + count.code;
    else if (reload) c = push_in_order(cx, {push(x), checked_places(n), push(x)}) + rev;
    else c = push_in_order(cx, {push(x), checked_places(n), zero}) + rev;
    c += long_shift(Instr::lshr_base, error ? 0 : n.value());
    if (!n.is_constant() && !reload) c += or_;
  }
  return code_word(cx, static_cast<std::int32_t>(r), c, 3, error);
}

// FRACMUL (x, y): x and y fractions of 2^31, their product rounded to nearest (ties to even,
// as the INMOS library's fracmul.occ and KRoC's cgtest19 check it), an error for -1.0 * -1.0.
// occ21-asm: `y; x; fmul`.
Word fracmul(Ctx& cx, const Word& x, const Word& y) {
  const std::int64_t p = std::int64_t{x.value()} * y.value();
  std::int64_t q = p >> 31;  // floor
  const std::int64_t rest = p & 0x7fffffff;
  if (rest > 0x40000000 || (rest == 0x40000000 && (q & 1) != 0)) ++q;
  const char* error = q > std::numeric_limits<std::int32_t>::max() ? "FRACMUL arithmetic overflow" : nullptr;
  return code_word(cx, static_cast<std::int32_t>(q), push_in_order(cx, {push(y), push(x)}) + Cost::of(Instr::fmul), 3, error);
}

// The results of a routine with several, and their code up to the stores.
struct Results {
  std::vector<std::int32_t> values;  // in the order of the targets
  Cost code;
  const char* error = nullptr;
};

Results multiple(Ctx& cx, const std::string& n, const std::vector<Word>& w) {
  const std::int32_t l = w[0].value(), r = w[1].value();
  if (n == "LONGSUM" || n == "LONGDIFF" || n == "LONGPROD") {
    // (left, right, carry): occ21-asm `carry; right; left; lsum` (`lmul`), and `borrow; left;
    // right; ldiff`. Unsigned: the sum and difference take the carry's bit 0 (Reference Manual
    // appendix K), the product the whole carry word.
    const std::int32_t k = w[2].value();
    if (n == "LONGSUM") {
      const std::uint64_t sum = std::uint64_t{u(l)} + u(r) + (u(k) & 1);
      return {{s(sum >> 32), s(sum)}, push_in_order(cx, {push(w[2]), push(w[1]), push(w[0])}) + Cost::of(Instr::lsum)};
    }
    if (n == "LONGDIFF") {
      const std::uint64_t diff = std::uint64_t{u(l)} - u(r) - (u(k) & 1);
      return {{(diff >> 32) != 0 ? 1 : 0, s(diff)}, push_in_order(cx, {push(w[2]), push(w[0]), push(w[1])}) + Cost::of(Instr::ldiff)};
    }
    const std::uint64_t prod = std::uint64_t{u(l)} * u(r) + u(k);
    return {{s(prod >> 32), s(prod)}, push_in_order(cx, {push(w[2]), push(w[1]), push(w[0])}) + Cost::of(Instr::lmul)};
  }
  if (n == "LONGDIV") {
    // (hi, lo, divisor): `hi; lo; divisor; ldiv`, an error when the quotient needs more than a
    // word (hi >= divisor, unsigned; a zero divisor among them)
    const std::uint32_t d = u(w[2].value());
    const Cost c = push_in_order(cx, {push(w[0]), push(w[1]), push(w[2])}) + Cost::of(Instr::ldiv);
    if (u(l) >= d) return {{0, 0}, c, "LONGDIV quotient overflow"};
    const std::uint64_t dividend = join(l, r);
    return {{s(dividend / d), s(dividend % d)}, c};
  }
  if (n == "SHIFTRIGHT" || n == "SHIFTLEFT") {
    // (hi, lo, places): `hi; lo; places; lshr` (lshl), unchecked: past 64 places the result is
    // 0, in the time the instruction takes for the count
    const bool left = n == "SHIFTLEFT";
    const std::uint64_t v = shift64(join(l, r), u(w[2].value()), left);
    return {{s(v >> 32), s(v)},
            push_in_order(cx, {push(w[0]), push(w[1]), push(w[2])}) + long_shift(left ? Instr::lshl_base : Instr::lshr_base, w[2].value())};
  }
  // NORMALISE (hi, lo) -> places, hi, lo: `hi; lo; norm`, shifted left until the top bit is
  // set; a zero value gives 64 places and zero
  const std::uint64_t v = join(l, r);
  const Cost c = push_in_order(cx, {push(w[0]), push(w[1])});
  if (v == 0) return {{64, 0, 0}, c + Cost::of(Instr::norm_zero)};
  const auto places = static_cast<std::uint32_t>(std::countl_zero(v));
  const std::uint64_t out = v << places;
  return {{static_cast<std::int32_t>(places), s(out >> 32), s(out)}, c + Cost::of(Instr::norm_base) + Cost::cycles_only(t800::norm_extra(places))};
}

// The argument of a REAL routine on the FPU stack: its operand, value and push code.
template <class F>
t800::Operand<F> real_arg(Ctx& cx, Activation& a, const Expr& call, std::size_t i) {
  return eval_real<F>(cx, a, *call.operands[i]);
}

template <class F>
t800::Operand<F> on_stack(Ctx& cx, F v, int depth) {
  return t800::Fp<F>(cx.ws, v, static_cast<std::uint8_t>(depth)).operand();
}

// MINUSX (x): the sign bit flipped by integer code, no FPU operation. occ21-asm on a REAL32
// variable: `ldl x; mint; xor; stl t`, then t loaded as the value; on a REAL64 the two words
// are copied to t first (`ldl x; stl t; ldl x+1; stl t+1`) and the high one flipped
// (`ldl t+1; mint; xor; stl t+1`). An expression (occ21-asm on MINUSX (a + b)) is stored to
// t from the FPU first: `ldlp t; fpchkerr; fpstnlsn`, then flipped the same way.
template <class F>
t800::Operand<F> minusx(Ctx& cx, Activation& a, const Expr& x) {
  constexpr bool single = std::is_same_v<F, float>;
  const std::uint16_t t = cx.ws.size_words();
  const Cost flip = Cost::of(Instr::mint) + Cost::of(Instr::xor_);
  F v{};
  Cost c;
  const bool variable = x.kind == ExprKind::Name || x.kind == ExprKind::Subscript;
  const Loc l = variable ? locate(cx, a, x) : Loc{};
  if (variable && l.kind != Loc::Kind::constant) {
    v = read_as<F>(l.data);
    auto word = [&](int i) { return l.kind == Loc::Kind::local ? Cost::of(Instr::ldl, l.slot + i) : l.base() + Cost::of(Instr::ldnl, i); };
    if (single) c = word(0) + flip + Cost::of(Instr::stl, t);
    else c = word(0) + Cost::of(Instr::stl, t) + word(1) + Cost::of(Instr::stl, t + 1) + Cost::of(Instr::ldl, t + 1) + flip + Cost::of(Instr::stl, t + 1);
  } else {
    const t800::Operand<F> o = eval_real<F>(cx, a, x);
    v = o.value;
    if (o.kind == t800::Operand<F>::Kind::constant) return t800::detail::constant_operand(-v);  // folded
    const int high = single ? 0 : 1;
    c = o.push + Cost::of(Instr::ldlp, t) + (cx.ws.error_checks() ? Cost::of(Instr::fpchkerr) : Cost{}) +
        Cost::of(t800::FpTraits<F>::store) + Cost::of(Instr::ldl, t + high) + flip + Cost::of(Instr::stl, t + high);
  }
  cx.ws.charge(c);
  using Bits = std::conditional_t<single, std::uint32_t, std::uint64_t>;
  const F r = std::bit_cast<F>(static_cast<Bits>(std::bit_cast<Bits>(v) ^ (Bits{1} << (sizeof(Bits) * 8 - 1))));
  return t800::detail::local_operand(r, t);
}

}  // namespace

bool is_intrinsic(std::string_view name) { return among(kInline, name); }
Word intrinsic_word(Ctx& cx, Activation& a, const Expr& call) {
  const std::string& n = call.decl->name;
  const std::vector<Word> w = word_args(cx, a, call);
  if (n == "LONGADD" || n == "LONGSUB") {
    // (left, right, carry): occ21-asm `carry; right; left; ladd` and `borrow; left; right;
    // lsub`; signed, checked, the carry's bit 0 taken
    const bool add = n == "LONGADD";
    const std::int64_t k = w[2].value() & 1;
    const std::int64_t v = add ? std::int64_t{w[0].value()} + w[1].value() + k : std::int64_t{w[0].value()} - w[1].value() - k;
    const bool overflow = v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max();
    const Cost c = add ? push_in_order(cx, {push(w[2]), push(w[1]), push(w[0])}) + Cost::of(Instr::ladd)
                       : push_in_order(cx, {push(w[2]), push(w[0]), push(w[1])}) + Cost::of(Instr::lsub);
    return code_word(cx, s(static_cast<std::uint64_t>(v)), c, 3, overflow ? (add ? "LONGADD arithmetic overflow" : "LONGSUB arithmetic overflow") : nullptr);
  }
  if (n == "ASHIFTRIGHT" || n == "ASHIFTLEFT") return arithmetic_shift(cx, w[0], w[1], n == "ASHIFTLEFT");
  if (n == "ROTATERIGHT" || n == "ROTATELEFT") return rotation(cx, w[0], w[1], n == "ROTATELEFT");
  if (n == "FRACMUL") return fracmul(cx, w[0], w[1]);
  throw std::logic_error("occam2run: " + n + " has no single INT result");
}

Cond intrinsic_cond(Ctx& cx, Activation& a, const Expr& call) {
  const std::string& n = call.decl->name;
  const bool single = call.operands[0]->type.prim == types::Prim::Real32;
  auto leaf = [](bool v, Cost test) { return Cond::leaf(v, test, true, test + Cost::of(Instr::eqc, 0), true, nullptr); };
  auto run = [&](auto zero) -> Cond {
    using F = decltype(zero);
    const t800::Operand<F> x = real_arg<F>(cx, a, call, 0);
    // occ21-asm: `x; fpnan` / `x; fpnotfinite` / `x; y; fpordered`, the answer in A
    if (n == "ISNAN" || n == "DISNAN") return leaf(std::isnan(x.value), x.push + Cost::of(Instr::fpnan));
    if (n == "NOTFINITE" || n == "DNOTFINITE") return leaf(!std::isfinite(x.value), x.push + Cost::of(Instr::fpnotfinite));
    const t800::Operand<F> y = real_arg<F>(cx, a, call, 1);
    return leaf(!std::isnan(x.value) && !std::isnan(y.value), x.push + y.push + Cost::of(Instr::fpordered));
  };
  return single ? run(0.0f) : run(0.0);
}

template <class F>
t800::Operand<F> intrinsic_real(Ctx& cx, Activation& a, const Expr& call) {
  const std::string& n = call.decl->name;
  if (n == "MINUSX" || n == "DMINUSX") return minusx<F>(cx, a, *call.operands[0]);
  const t800::Operand<F> x = real_arg<F>(cx, a, call, 0);
  if (n == "MULBY2" || n == "DMULBY2" || n == "DIVBY2" || n == "DDIVBY2") {
    // occ21-asm: `x; fpumulby2` (fpudivby2), the code of x * 2.0 (costed.hpp binary)
    const bool mul = n == "MULBY2" || n == "DMULBY2";
    return t800::detail::binary(cx.ws, x, t800::detail::constant_operand(F{2}), mul ? t800::BinOp::mul : t800::BinOp::div).operand();
  }
  if (n == "FPINT" || n == "DFPINT") {
    // occ21-asm: `x; fpint`, rounded to an integral value in the FPU's mode, to nearest
    const F v = std::nearbyint(x.value);
    if (x.kind == t800::Operand<F>::Kind::constant) return t800::detail::constant_operand(v);
    cx.ws.charge(x.push + Cost::of(Instr::fpint));
    return on_stack<F>(cx, v, x.depth);
  }
  throw std::logic_error("occam2run: " + n + " has no REAL result");
}

template t800::Operand<float> intrinsic_real<float>(Ctx&, Activation&, const Expr&);
template t800::Operand<double> intrinsic_real<double>(Ctx&, Activation&, const Expr&);

void intrinsic_assign(Ctx& cx, Activation& a, const Expr& call, const std::vector<ExprPtr>& targets) {
  const std::vector<Word> w = word_args(cx, a, call);
  const Results r = multiple(cx, call.decl->name, w);
  if (r.error != nullptr) throw t800::RunTimeError(r.error);  // as a Word's error: before its code is charged
  // the results left in A, B (C), stored last first as occ21 does: a local's `stl`, else its
  // address and `stnl` (as a FUNCTION's results are stored, execution.cpp)
  Cost stores;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Loc l = locate(cx, a, *targets[i]);
    write_word(l.data, l.prim, r.values[i]);
    stores += l.kind == Loc::Kind::local ? Cost::of(Instr::stl, l.slot) : l.base() + Cost::of(Instr::stnl, 0);
  }
  cx.ws.charge(r.code + stores);
}

}  // namespace t800emu::occam2run
