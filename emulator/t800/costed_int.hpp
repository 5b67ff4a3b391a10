#pragma once
// Costed INT (INT32) and BYTE: variables in workspace slots and the word-sized expressions
// built from them, which charge the integer code an INMOS occam 2 compiler emits for the same
// expression on a T800 (docs/cost-model.md, "The kernel SDK: integers and control flow"). What
// `occ21 -t800` (KRoC's release of that compiler) emits, and what this header charges:
//  - a variable is `ldl n`, a constant `ldc k`, each with the pfix/nfix bytes of its operand;
//  - x := e is e's code then `stl n`; x := y is `ldl y; stl x`;
//  - + - * / \ are add sub mul div rem (the checked operators); PLUS MINUS TIMES are bsub diff
//    prod (modulo); /\ \/ >< ~ are and or xor not; -x is `ldc 0; x; sub`;
//  - x + k, k + x and x - k are `x; adc ±k`; x * 2 is `x; dup; add`; x << k is the compiler's
//    shift-immediate code (x << 1 `dup; bsub`, << 2 `bcnt`, << 3 `ldc 0; wsubdb`, << 4 two
//    bcnt, << 6 three, otherwise `ldc k; shl`), and so is x TIMES 2^k; x >> k is `ldc k; shr`;
//    x << y and x >> y check the count: `x; y; ldc 33; csub0; shl`;
//  - a commutative operator with one constant operand loads the constant first (`ldc k; x; op`),
//    but prod last (`x; ldc k; prod`: its time grows with A, here the constant);
//  - operands are evaluated left first unless that needs more than the three registers and the
//    right first needs fewer (then `rev` before a non-commutative op); if both orders need
//    more, the right operand goes to a temporary at the next free slot (`right; stl t; left;
//    ldl t; op`);
//  - BYTE arithmetic is checked into 0..255 (`op; ldc 256; csub0`); BYTE PLUS MINUS TIMES are
//    masked (`op; ldc 255; and`); BYTE x is `x; ldc 256; csub0`; INT b costs nothing;
//  - without the error checks (CompileOptions::error_checks false, occ21 -u) the csub0 checks
//    go, and * is TIMES.
// Expressions (Word) are values, not yet code: the statement that uses one (an assignment, a
// subscript, a condition, a loop bound) charges its code, so an operand's code is charged only
// where the compiler's code would run it (the right side of AND and OR, for instance).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <utility>

#include "emulator/t800/run_time_error.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::t800 {

// The occam type of a word-sized expression. A literal takes the type of the other operand.
enum class WordType : std::uint8_t { literal, int32, byte };

// A word-sized integer expression (INT or BYTE) that the compiler would leave in the A register:
// its value, the cost of its code, and the registers that code needs. A constant or a variable
// is a leaf, whose code its user may fold into another instruction (adc, eqc, ldnl).
class Word {
 public:
  enum class Kind : std::uint8_t { constant, local, code };

  // An integer literal or VAL: `ldc k`.
  constexpr Word(std::int32_t k) : value_(k), load_(Cost::of(Instr::ldc, k)) {}  // NOLINT: a literal is a Word
  Word(bool) = delete;  // a BOOL is a Cond (condition.hpp)

  // A variable at workspace slot `slot`: `ldl slot`.
  static Word local(Workspace& ws, std::int32_t value, std::uint16_t slot, WordType type) {
    Word w(value);
    w.ws_ = &ws;
    w.kind_ = Kind::local;
    w.type_ = type;
    w.slot_ = slot;
    w.load_ = Cost::of(Instr::ldl, slot);
    return w;
  }
  // Code that leaves `value` in A, needing `depth` registers. `error` names the run-time error
  // that code would raise, or is null.
  static Word code(Workspace* ws, std::int32_t value, Cost load, int depth, WordType type,
                   const char* error = nullptr) {
    Word w(value);
    w.ws_ = ws;
    w.kind_ = Kind::code;
    w.type_ = type;
    w.depth_ = static_cast<std::uint8_t>(depth);
    w.load_ = load;
    w.error_ = error;
    return w;
  }
  // A constant of a given type (a BYTE literal such as 'a', or a folded expression).
  static Word constant(std::int32_t value, WordType type, const char* error = nullptr) {
    Word w(value);
    w.type_ = type;
    w.error_ = error;
    return w;
  }

  std::int32_t value() const { return value_; }
  Kind kind() const { return kind_; }
  bool is_constant() const { return kind_ == Kind::constant; }
  bool is_constant(std::int32_t k) const { return is_constant() && value_ == k; }
  WordType type() const { return type_; }
  int depth() const { return depth_; }
  std::uint16_t slot() const { return slot_; }
  Cost load() const { return load_; }
  const char* error() const { return error_; }
  Workspace* workspace() const { return ws_; }

  // The same expression with another occam type (INT b, a literal given a type).
  Word as(WordType t) const {
    Word w = *this;
    w.type_ = t;
    return w;
  }
  Word with_error(const char* e) const {
    Word w = *this;
    if (w.error_ == nullptr) w.error_ = e;
    return w;
  }

 private:
  std::int32_t value_;
  Kind kind_ = Kind::constant;
  WordType type_ = WordType::literal;
  std::uint8_t depth_ = 1;
  std::uint16_t slot_ = 0;
  Cost load_;
  const char* error_ = nullptr;
  Workspace* ws_ = nullptr;
};

namespace detail {

// Throws the run-time error an expression's code would raise.
inline void check(const Word& w) {
  if (w.error() != nullptr) throw RunTimeError(w.error());
}

inline Workspace* workspace_of(const Word& a, const Word& b) {
  return a.workspace() != nullptr ? a.workspace() : b.workspace();
}
inline bool error_checks(const Workspace* ws) { return ws == nullptr || ws->error_checks(); }

inline WordType result_type(const Word& a, const Word& b) {
  if (a.type() == WordType::literal) return b.type();
  if (b.type() == WordType::literal || a.type() == b.type()) return a.type();
  throw std::logic_error("costed integers: an INT and a BYTE in one expression (occam needs a conversion)");
}
inline const char* first_error(const Word& a, const Word& b) {
  return a.error() != nullptr ? a.error() : b.error();
}

inline std::int32_t wrap(std::int64_t v) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(v)); }

// The cycles prod takes beyond its base: b, the highest set bit of A, for A >= 0; for a negative
// A the T800 takes one more than for the highest clear bit (t800-timing.md §2b "m+5").
inline std::uint32_t prod_extra(std::int32_t a) {
  if (a >= 0) return a == 0 ? 0 : static_cast<std::uint32_t>(std::bit_width(static_cast<std::uint32_t>(a)) - 1);
  const auto m = static_cast<std::uint32_t>(~a);
  return 1 + (m == 0 ? 0 : static_cast<std::uint32_t>(std::bit_width(m) - 1));
}
inline Cost shift(Instr i, std::uint32_t places) { return Cost::of(i) + Cost::cycles_only(places); }

// Both operands in the registers, the left one in B and the right one in A (Sethi–Ullman; see
// the header comment). `a_is_left` tells which value ends in A, for prod's time.
struct Operands {
  Cost cost;
  int depth;
  bool a_is_left;
};
inline Operands both(Workspace* ws, const Word& l, const Word& r, bool commutative) {
  const int left_first = std::max(l.depth(), r.depth() + 1);
  const int right_first = std::max(r.depth(), l.depth() + 1);
  if (left_first <= 3) return {l.load() + r.load(), left_first, false};
  if (right_first <= 3) {
    return {r.load() + l.load() + (commutative ? Cost{} : Cost::of(Instr::rev)), right_first, true};
  }
  // occ21: "right; stl temp; left; ldl temp; op", the temporary at the next free slot.
  const std::uint16_t temp = ws->size_words();
  return {r.load() + Cost::of(Instr::stl, temp) + l.load() + Cost::of(Instr::ldl, temp), 3, false};
}

// occ21's shift-immediate code for x << k (and x TIMES 2^k), with x already in A.
inline Cost shift_left_immediate(std::int32_t k) {
  const Cost bcnt = Cost::of(Instr::bcnt);
  switch (k) {
    case 0: return {};
    case 1: return Cost::of(Instr::dup) + Cost::of(Instr::bsub);
    case 2: return bcnt;
    case 3: return Cost::of(Instr::ldc, 0) + Cost::of(Instr::wsubdb);
    case 4: return bcnt + bcnt;
    case 6: return bcnt + bcnt + bcnt;
    default: return Cost::of(Instr::ldc, k) + shift(Instr::shl_base, static_cast<std::uint32_t>(k));
  }
}
// The registers it needs: dup, ldc need a second one; bcnt does not.
inline int shift_left_immediate_depth(std::int32_t k) { return k == 0 || k == 2 || k == 4 || k == 6 ? 1 : 2; }
inline int power_of_two(std::int32_t k) {
  return k > 0 && std::has_single_bit(static_cast<std::uint32_t>(k)) ? std::countr_zero(static_cast<std::uint32_t>(k))
                                                                       : -1;
}

// A BYTE result of a checked operator is checked into 0..255; of a modulo one, masked.
inline Word byte_result(Workspace* ws, Word w, bool checked) {
  if (w.type() != WordType::byte) return w;
  if (w.is_constant()) {  // folded
    if (checked) return w.with_error(w.value() >= 0 && w.value() <= 255 ? nullptr : "BYTE arithmetic out of range");
    return Word::constant(w.value() & 0xFF, WordType::byte, w.error());
  }
  if (checked) {
    const bool in_range = w.value() >= 0 && w.value() <= 255;
    const bool test = error_checks(ws);
    const Cost code = test ? Cost::of(Instr::ldc, 256) + Cost::of(Instr::csub0) : Cost{};
    return Word::code(ws, w.value(), w.load() + code, test ? std::max(w.depth(), 2) : w.depth(), WordType::byte,
                      w.error())
        .with_error(in_range ? nullptr : "BYTE arithmetic out of range");
  }
  return Word::code(ws, w.value() & 0xFF, w.load() + Cost::of(Instr::ldc, 255) + Cost::of(Instr::and_),
                    std::max(w.depth(), 2), WordType::byte, w.error());
}

// A binary operator with no special form: both operands, then `op` (and `extra` cycles).
inline Word plain(const Word& l, const Word& r, Instr op, bool commutative, std::int32_t value, const char* error,
                  std::uint32_t extra = 0) {
  Workspace* ws = workspace_of(l, r);
  const WordType type = result_type(l, r);
  const char* e = first_error(l, r) != nullptr ? first_error(l, r) : error;
  if (l.is_constant() && r.is_constant()) return Word::constant(value, type, e);  // folded
  // A commutative operator loads a constant operand first (occ21: `ldc k; ldl x; op`), except
  // prod, which takes it last, in A, so that its time is the constant's (`ldl x; ldc k; prod`).
  const bool swap = op == Instr::prod_base ? l.is_constant() && !r.is_constant() : commutative && r.is_constant();
  const Operands o = swap ? both(ws, r, l, true) : both(ws, l, r, commutative);
  const bool a_is_l = swap ? !o.a_is_left : o.a_is_left;
  if (op == Instr::prod_base) extra = prod_extra(a_is_l ? l.value() : r.value());
  return Word::code(ws, value, o.cost + Cost::of(op) + Cost::cycles_only(extra), o.depth, type, e);
}

inline const char* overflow(std::int64_t v, WordType type = WordType::int32) {
  if (type == WordType::byte) return v < 0 || v > 255 ? "BYTE arithmetic out of range" : nullptr;
  return v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max()
             ? "INT arithmetic overflow"
             : nullptr;
}

// x; adc k (checked x + k).
inline Word add_constant(const Word& x, std::int32_t k, std::int64_t sum) {
  const char* e = x.error() != nullptr ? x.error() : overflow(sum);
  return Word::code(x.workspace(), wrap(sum), x.load() + Cost::of(Instr::adc, k), x.depth(), x.type(), e);
}

}  // namespace detail

// ---- the checked operators: + - * / \ ----------------------------------------------------------

inline Word operator+(const Word& a, const Word& b) {
  const std::int64_t sum = std::int64_t{a.value()} + b.value();
  Word w = [&] {
    if (b.is_constant() && !a.is_constant()) return detail::add_constant(a.as(detail::result_type(a, b)), b.value(), sum);
    if (a.is_constant() && !b.is_constant()) return detail::add_constant(b.as(detail::result_type(a, b)), a.value(), sum);
    return detail::plain(a, b, Instr::add, true, detail::wrap(sum), detail::overflow(sum));
  }();
  return detail::byte_result(detail::workspace_of(a, b), w, true);
}

inline Word operator-(const Word& a, const Word& b) {
  const std::int64_t difference = std::int64_t{a.value()} - b.value();
  const bool adc = b.is_constant() && !a.is_constant() && b.value() != std::numeric_limits<std::int32_t>::min();
  Word w = adc ? detail::add_constant(a.as(detail::result_type(a, b)), -b.value(), difference)
               : detail::plain(a, b, Instr::sub, false, detail::wrap(difference), detail::overflow(difference));
  return detail::byte_result(detail::workspace_of(a, b), w, true);
}

// TIMES: prod, modulo 2^32; by a constant power of two, the shift-immediate code.
inline Word times(const Word& a, const Word& b) {
  const std::int32_t value = detail::wrap(std::int64_t{a.value()} * b.value());
  Workspace* ws = detail::workspace_of(a, b);
  const Word& x = b.is_constant() ? a : b;
  const Word& k = b.is_constant() ? b : a;
  const int places = k.is_constant() && !x.is_constant() ? detail::power_of_two(k.value()) : -1;
  const Word w = places >= 0 ? Word::code(ws, value, x.load() + detail::shift_left_immediate(places),
                                          std::max(x.depth(), detail::shift_left_immediate_depth(places)),
                                          detail::result_type(a, b), x.error())
                             : detail::plain(a, b, Instr::prod_base, true, value, nullptr);
  return detail::byte_result(ws, w, false);
}

inline Word operator*(const Word& a, const Word& b) {
  Workspace* ws = detail::workspace_of(a, b);
  const std::int64_t product = std::int64_t{a.value()} * b.value();
  const WordType type = detail::result_type(a, b);
  const char* e = detail::overflow(product, type);
  if (!detail::error_checks(ws)) return times(a, b).with_error(e);  // occ21 -u: * is TIMES
  // x * 2: `x; dup; add`
  if (a.is_constant(2) && !b.is_constant()) return b * a;
  const Word w = b.is_constant(2) && !a.is_constant()
                     ? Word::code(ws, detail::wrap(product), a.load() + Cost::of(Instr::dup) + Cost::of(Instr::add),
                                  std::max(a.depth(), 2), type, a.error())
                           .with_error(e)
                     : detail::plain(a, b, Instr::mul, true, detail::wrap(product), e);
  return detail::byte_result(ws, w, true);
}

inline Word operator/(const Word& a, const Word& b) {
  const char* e = b.value() == 0 ? "division by zero"
                  : (a.value() == std::numeric_limits<std::int32_t>::min() && b.value() == -1) ? "INT arithmetic overflow"
                                                                                              : nullptr;
  const std::int32_t q = e != nullptr ? 0 : a.value() / b.value();
  return detail::byte_result(detail::workspace_of(a, b), detail::plain(a, b, Instr::div, false, q, e), true);
}

// occam's \ (remainder, with the sign of the dividend).
inline Word operator%(const Word& a, const Word& b) {
  const char* e = b.value() == 0 ? "remainder by zero" : nullptr;
  const std::int32_t r = e != nullptr || b.value() == -1 ? 0 : a.value() % b.value();
  return detail::byte_result(detail::workspace_of(a, b), detail::plain(a, b, Instr::rem, false, r, e), true);
}

inline Word operator-(const Word& a) { return Word(0) - a; }

// ---- the modulo operators: PLUS MINUS (TIMES above) ---------------------------------------------

// PLUS: bsub (A + B, no overflow check).
inline Word plus(const Word& a, const Word& b) {
  const std::int32_t v = detail::wrap(std::int64_t{a.value()} + b.value());
  return detail::byte_result(detail::workspace_of(a, b), detail::plain(a, b, Instr::bsub, true, v, nullptr), false);
}
// MINUS: diff.
inline Word minus(const Word& a, const Word& b) {
  const std::int32_t v = detail::wrap(std::int64_t{a.value()} - b.value());
  return detail::byte_result(detail::workspace_of(a, b), detail::plain(a, b, Instr::diff, false, v, nullptr), false);
}

// ---- bitwise operators and shifts: /\ \/ >< ~ << >> ----------------------------------------------

inline Word operator&(const Word& a, const Word& b) {
  return detail::plain(a, b, Instr::and_, true, a.value() & b.value(), nullptr);
}
inline Word operator|(const Word& a, const Word& b) {
  return detail::plain(a, b, Instr::or_, true, a.value() | b.value(), nullptr);
}
inline Word operator^(const Word& a, const Word& b) {
  return detail::plain(a, b, Instr::xor_, true, a.value() ^ b.value(), nullptr);
}
inline Word operator~(const Word& a) {
  const std::int32_t v = ~a.value();
  if (a.is_constant()) return Word::constant(v, a.type(), a.error());
  return Word::code(a.workspace(), v, a.load() + Cost::of(Instr::not_), a.depth(), a.type(), a.error());
}

namespace detail {
inline std::int32_t shifted(std::int32_t x, std::int32_t n, bool left) {
  if (n < 0 || n >= 32) return 0;
  const auto u = static_cast<std::uint32_t>(x);
  return static_cast<std::int32_t>(left ? u << n : u >> n);
}
inline Word shift_op(const Word& x, const Word& n, bool left) {
  Workspace* ws = workspace_of(x, n);
  const WordType type = x.type();
  const char* range = n.value() < 0 || n.value() > 32 ? "shift count out of range" : nullptr;
  const std::int32_t v = shifted(x.value(), n.value(), left);
  const char* e = first_error(x, n) != nullptr ? first_error(x, n) : range;
  if (x.is_constant() && n.is_constant()) return Word::constant(v, type, e);
  if (n.is_constant()) {
    const Cost code = left ? shift_left_immediate(n.value())
                           : (n.value() == 0 ? Cost{}
                                             : Cost::of(Instr::ldc, n.value()) +
                                                   shift(Instr::shr_base, static_cast<std::uint32_t>(n.value())));
    return Word::code(ws, v, x.load() + code, std::max(x.depth(), n.value() == 0 ? 1 : 2), type, e);
  }
  // x << n: `x; n; ldc 33; csub0; shl` (the count checked into 0..32)
  const Operands o = both(ws, x, n, false);
  const Cost test = error_checks(ws) ? Cost::of(Instr::ldc, 33) + Cost::of(Instr::csub0) : Cost{};
  const auto places = static_cast<std::uint32_t>(std::clamp(n.value(), 0, 32));
  return Word::code(ws, v, o.cost + test + shift(left ? Instr::shl_base : Instr::shr_base, places),
                    std::max(o.depth, error_checks(ws) ? 3 : 2), type, e);
}
}  // namespace detail

inline Word operator<<(const Word& x, const Word& n) { return detail::shift_op(x, n, true); }
inline Word operator>>(const Word& x, const Word& n) { return detail::shift_op(x, n, false); }

// ---- BYTE and INT conversions ------------------------------------------------------------------

// BYTE x: `x; ldc 256; csub0` (checked into 0..255).
inline Word to_byte(const Word& x) {
  const bool in_range = x.value() >= 0 && x.value() <= 255;
  const char* e = in_range ? x.error() : "BYTE conversion out of range";
  if (x.is_constant()) return Word::constant(x.value(), WordType::byte, e);
  Workspace* ws = x.workspace();
  const bool test = detail::error_checks(ws);
  const Cost code = test ? Cost::of(Instr::ldc, 256) + Cost::of(Instr::csub0) : Cost{};
  return Word::code(ws, x.value(), x.load() + code, test ? std::max(x.depth(), 2) : x.depth(), WordType::byte, e);
}
// INT b: no code.
inline Word to_int(const Word& b) { return b.as(WordType::int32); }

// ---- variables ---------------------------------------------------------------------------------

// An INT (INT32) variable in a workspace slot, allocated in declaration order.
class Int32 {
 public:
  Int32(Workspace& ws, std::int32_t initial = 0)
      : ws_(&ws), slot_(ws.allocate(1)), value_(initial), store_(Cost::of(Instr::stl, slot_)) {}
  Int32(const Int32&) = delete;

  std::int32_t value() const { return value_; }
  std::uint16_t slot() const { return slot_; }
  Workspace& workspace() const { return *ws_; }
  operator Word() const { return Word::local(*ws_, value_, slot_, WordType::int32); }  // NOLINT: used as an operand

  // x := e: e's code, then `stl x`.
  Int32& operator=(const Word& e) {
    detail::check(e);
    if (e.type() == WordType::byte) throw std::logic_error("costed integers: a BYTE assigned to an INT (write to_int)");
    ws_->charge(e.load() + store_);
    value_ = e.value();
    return *this;
  }
  Int32& operator=(const Int32& y) { return *this = static_cast<Word>(y); }  // ldl y; stl x

  // Set the value without cost (data present before the timed code runs).
  void preset(std::int32_t v) { value_ = v; }

  // The maths library's instruction-by-instruction interface (occam_kernels/inmos_maths*.cpp).
  void set(std::int32_t v) { value_ = v; }
  void load() const { ws_->op(Instr::ldl, slot_); }
  void store(std::int32_t v) {
    ws_->op(Instr::stl, slot_);
    value_ = v;
  }

 private:
  Workspace* ws_;
  std::uint16_t slot_;
  std::int32_t value_;
  Cost store_;
};
using Int = Int32;

// A BYTE variable: a word slot, as occ21 gives a BYTE local (`ldl`, `stl`).
class Byte {
 public:
  Byte(Workspace& ws, std::uint8_t initial = 0)
      : ws_(&ws), slot_(ws.allocate(1)), value_(initial), store_(Cost::of(Instr::stl, slot_)) {}
  Byte(const Byte&) = delete;

  std::uint8_t value() const { return value_; }
  std::uint16_t slot() const { return slot_; }
  Workspace& workspace() const { return *ws_; }
  operator Word() const { return Word::local(*ws_, value_, slot_, WordType::byte); }  // NOLINT: used as an operand

  Byte& operator=(const Word& e) {
    detail::check(e);
    if (e.type() == WordType::int32) throw std::logic_error("costed integers: an INT assigned to a BYTE (write to_byte)");
    if (e.value() < 0 || e.value() > 255) throw std::logic_error("costed integers: a BYTE literal out of 0..255");
    ws_->charge(e.load() + store_);
    value_ = static_cast<std::uint8_t>(e.value());
    return *this;
  }
  Byte& operator=(const Byte& y) { return *this = static_cast<Word>(y); }
  void preset(std::uint8_t v) { value_ = v; }

 private:
  Workspace* ws_;
  std::uint16_t slot_;
  std::uint8_t value_;
  Cost store_;
};

// a, b := e, f: occ21 loads every expression, then stores them last first (`ldl b; ldl a;
// stl b; stl a` for a, b := b, a), which costs what the single assignments cost; the values are
// all taken before any is stored.
inline void assign(std::initializer_list<std::reference_wrapper<Int32>> targets, std::initializer_list<Word> values) {
  if (targets.size() != values.size()) throw std::logic_error("costed integers: a multiple assignment of unequal lists");
  for (const Word& v : values) detail::check(v);
  auto value = values.begin();
  for (Int32& t : targets) {
    Word v = *value++;
    t = v;
  }
}

}  // namespace t800emu::t800
