#pragma once
// Costed occam control flow: IF, WHILE, SEQ i = base FOR count and CASE, charging the jumps and
// the loop bookkeeping that `occ21 -t800` emits around the kernel's own code (docs/cost-model.md,
// "The kernel SDK: integers and control flow"). Every form is usable in a coroutine: the kernel
// writes a plain C++ `if`, `while` or range `for`, so its body may co_await.
//
//   IF                      each condition in turn, `cond; cj next`; a branch that runs ends with
//     c1 ...                `j end` (the last one too); TRUE is not tested. No TRUE condition is
//     c2 ...                STOP (a RunTimeError).
//   WHILE c                 L: `c; cj out`; body; `j L`. WHILE TRUE: body; `j L`.
//   SEQ i = b FOR n         `b; stl i; n; stl i+1`, the replicator checks (below), then the body
//                           and `ldlp i; ldc offset; lend` after each iteration: lend loops (11
//                           cycles) or exits (6).
//   CASE s                  up to 3 selection values: tested in ascending order, `ldc v; s; diff;
//                           cj branch` (`s; cj` for 0), the last one `s; eqc v; cj else; j branch`;
//                           more: a binary chop, `s; ldc mid; gt; cj lower`, down to groups of 3.
//
// The replicator checks of SEQ FOR in the default error mode: a count that is not a constant is
// tested for a negative value (`ldl i+1; mint; csub0`, which leaves the count in A for a `cj` past
// the loop when it is 0); and base + count - 1 must not overflow: `ldl i+1; adc -1; ldl i; add`
// for a variable base and count, `ldl i+1; adc b-1` for a constant base b > 1, `ldl i; adc n-1` for
// a constant count n (nothing when both are constants, or the base is 0 or 1). Without the error
// checks: `ldl i+1; cj` for a count that is not a constant, nothing else.
//
// Jump distances: the SDK does not lay out code, so every jump offset (cj, j and lend's ldc) is
// taken as short, 0..15 bytes, with no prefix, unless a loop is given its body's size in
// CodeBytes: then its cj, j and ldc carry the prefixes of that distance.
//
// Where the cycles fall: a WHILE's `j` back is charged at the next test and a SEQ FOR's lend in
// next(), after the body, as the code runs. A branch's closing `j end` is charged with its test
// (when(), case_of), before the branch: the same sum, but 3 cycles before a wait in the branch
// that the real code spends after it.
//
// Declarations inside a loop body take the same slots in every iteration (the loop releases them
// before the next one, Workspace::release), and a loop's own control block is free after it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "emulator/t800/condition.hpp"
#include "emulator/t800/costed_int.hpp"

namespace t800emu::t800 {

// The size of the code a loop jumps over, for the prefixes of its jump offsets.
struct CodeBytes {
  std::int64_t bytes = 0;
};

// ---- IF ------------------------------------------------------------------------------------------

// One branch of an IF: charges the condition's code and its cj, and, if it holds, the branch's
// closing `j`; returns whether the branch runs. A FALSE constant costs nothing (occ21 drops the
// branch), a TRUE one only the j.
//   if (when(ws, x > y)) { ... } else if (when(ws, x == y)) { ... } else if (otherwise(ws)) { ... }
inline bool when(Workspace& ws, const Cond& c) {
  detail::check(c);
  const Cost j = Cost::of(Instr::j);
  if (c.is_constant()) {
    if (c.value()) ws.charge(j);
    return c.value();
  }
  ws.charge(c.value() ? c.jump_if_false() + j : c.jump_if_false());
  return c.value();
}
// The TRUE branch of an IF.
inline bool otherwise(Workspace& ws) { return when(ws, Cond::constant(true)); }
// An IF none of whose conditions held behaves as STOP: in the HALT error mode, an error.
[[noreturn]] inline void no_condition_true() { throw RunTimeError("IF: no condition is TRUE"); }

// ---- WHILE ---------------------------------------------------------------------------------------

// WHILE c: `while (loop.test(c)) { ... }`. test() charges the jump back from the previous
// iteration, then the condition and its cj.
class While {
 public:
  explicit While(Workspace& ws, CodeBytes body = {}) : ws_(&ws), mark_(ws.size_words()), body_(body.bytes) {}
  While(const While&) = delete;

  bool test(const Cond& c) {
    ws_->release(mark_);
    detail::check(c);
    Cost cost = first_ ? Cost{} : Cost::of(Instr::j) + Cost::prefixes(-body_);
    first_ = false;
    if (!c.is_constant()) cost += c.jump_if_false() + Cost::prefixes(body_);
    ws_->charge(cost);
    return c.value();
  }

 private:
  Workspace* ws_;
  std::uint16_t mark_;
  std::int64_t body_;
  bool first_ = true;
};

// WHILE, for code without co_await: while_(ws, [&] { return i < n; }, [&] { ... }).
template <class Condition, class Body>
void while_(Workspace& ws, Condition&& condition, Body&& body) {
  While loop(ws);
  while (loop.test(condition())) body();
}

// ---- SEQ i = base FOR count ----------------------------------------------------------------------

// The replicated SEQ: the constructor declares the control block (the index i, then the count
// left) and charges the set-up and checks; next() charges the lend after an iteration.
//   for (const Int32& i : SeqFor(ws, 0, n)) { ... }
//   for (SeqFor loop(ws, 0, n); loop.more(); loop.next()) { ... loop.index() ... }
class SeqFor {
 public:
  SeqFor(Workspace& ws, const Word& base, const Word& count, CodeBytes body = {})
      : ws_(&ws), index_(ws, base.value()), count_slot_(ws.allocate(1)), body_(body.bytes) {
    mark_ = ws.size_words();
    detail::check(base);
    detail::check(count);
    const std::int64_t last = std::int64_t{base.value()} + count.value() - 1;
    if (count.value() < 0) throw RunTimeError("SEQ FOR: negative replicator count");
    if (count.value() > 0 && last > std::numeric_limits<std::int32_t>::max()) throw RunTimeError("SEQ FOR: replicator overflow");
    left_ = count.value();
    if (!(count.is_constant() && count.value() == 0)) {  // a constant 0: no code at all
      ws.charge(setup(ws, base, count, index_.slot(), count_slot_) + skip_test(ws, count));
    }
    if (left_ == 0) ws.release(index_.slot());
  }
  SeqFor(const SeqFor&) = delete;

  // The replicator index: read it as an operand, never assign it.
  const Int32& index() const { return index_; }
  bool more() const { return left_ > 0; }
  // The end of an iteration: `ldlp i; ldc offset; lend`, looping or exiting.
  // After the last one the control block's slots are free again (released here, not in a
  // destructor, which may run when the kernel destroys a suspended process after its workspace).
  void next() {
    --left_;
    const bool loops = left_ > 0;
    ws_->charge(Cost::of(Instr::ldlp, index_.slot()) + Cost::of(Instr::ldc, body_) +
                Cost::of(loops ? Instr::lend_loop : Instr::lend_exit));
    ws_->release(loops ? mark_ : index_.slot());
    if (loops) index_.preset(index_.value() + 1);
  }

  struct End {};
  class Iterator {
   public:
    explicit Iterator(SeqFor& loop) : loop_(&loop) {}
    const Int32& operator*() const { return loop_->index(); }
    Iterator& operator++() {
      loop_->next();
      return *this;
    }
    bool operator!=(End) const { return loop_->more(); }

   private:
    SeqFor* loop_;
  };
  Iterator begin() { return Iterator(*this); }
  End end() { return {}; }

 private:
  static Cost setup(const Workspace& ws, const Word& base, const Word& count, std::uint16_t i, std::uint16_t c) {
    Cost cost = base.load() + Cost::of(Instr::stl, i) + count.load() + Cost::of(Instr::stl, c);
    if (!ws.error_checks()) return cost;
    // base + count - 1 must not overflow (the result is thrown away)
    if (count.is_constant()) {
      if (!base.is_constant()) cost += Cost::of(Instr::ldl, i) + Cost::of(Instr::adc, count.value() - 1);
    } else if (!base.is_constant()) {
      cost += Cost::of(Instr::ldl, c) + Cost::of(Instr::adc, -1) + Cost::of(Instr::ldl, i) + Cost::of(Instr::add);
    } else if (base.value() != 0 && base.value() != 1) {
      cost += Cost::of(Instr::ldl, c) + Cost::of(Instr::adc, base.value() - 1);
    }
    return cost;
  }
  // A count that is not a constant: `ldl i+1; mint; csub0` (error if negative), then `cj` past the
  // loop, taken when the count is 0. Without the checks: `ldl i+1; cj`.
  Cost skip_test(const Workspace& ws, const Word& count) const {
    if (count.is_constant()) return {};
    Cost cost = Cost::of(Instr::ldl, count_slot_);
    if (ws.error_checks()) cost += Cost::of(Instr::mint) + Cost::of(Instr::csub0);
    return cost + Cost::of(count.value() == 0 ? Instr::cj_taken : Instr::cj_not_taken) + Cost::prefixes(body_);
  }

  Workspace* ws_;
  Int32 index_;
  std::uint16_t count_slot_;
  std::uint16_t mark_ = 0;
  std::int64_t body_;
  std::int32_t left_ = 0;
};

// SEQ FOR, for code without co_await: seq_for(ws, 0, n, [&](const Int32& i) { ... }).
template <class Body>
void seq_for(Workspace& ws, const Word& base, const Word& count, Body&& body) {
  for (const Int32& i : SeqFor(ws, base, count)) body(i);
}

// ---- CASE ----------------------------------------------------------------------------------------

struct CaseElse {};
// Marks a CASE with an ELSE branch.
inline constexpr CaseElse with_else{};

namespace detail {

struct Selection {
  std::int32_t value;
  std::size_t branch;
};

// How occ21 selects a CASE's branch (be/gen9.c tjumptable; checked with occ21-asm): at most
// DELTA = 3 values get sequential tests; from MIN_JTAB_SIZE = 13 values, the largest run of
// values with at most DENSITY = 3 table entries a value becomes a jump table, the values below
// and above it selected the same way; otherwise a binary chop, whose halves get no tables.
inline constexpr std::size_t kCaseSequentialValues = 3;
inline constexpr std::size_t kCaseJumpTableValues = 13;
inline constexpr std::uint32_t kCaseDensity = 3;
// A table entry is `j branch`, padded to case.scale bytes: the branches lie beyond the table,
// so each j takes a pfix (chosen: 2 bytes, a table and branches under 256 bytes).
inline constexpr std::int32_t kCaseTableEntryBytes = 2;
inline constexpr std::int64_t kCaseTableJumpOffset = 0x10;  // an offset that takes that one pfix

// Charges the selection of s among sel[low..high] (sorted) and returns the branch, or `none`.
inline std::size_t case_select(Cost& cost, const Word& s, const std::vector<Selection>& sel, std::size_t low,
                               std::size_t high, std::size_t none, bool no_tables) {
  const auto cj = [](bool taken) { return Cost::of(taken ? Instr::cj_taken : Instr::cj_not_taken); };
  const std::size_t n = high - low + 1;
  if (n <= kCaseSequentialValues) {
    for (std::size_t i = low; i <= high; ++i) {
      const std::int32_t v = sel[i].value;
      const bool match = s.value() == v;
      if (i == high && v != 0 && v != std::numeric_limits<std::int32_t>::min()) {
        // the last value: `s; eqc v; cj else; j branch`
        cost += s.load() + Cost::of(Instr::eqc, v) + cj(!match);
        if (!match) return none;
        cost += Cost::of(Instr::j);
        return sel[i].branch;
      }
      // `ldc v; s; diff; cj branch` (`s; cj branch` for 0)
      cost += (v == 0 ? s.load() : Cost::of(Instr::ldc, v) + s.load() + Cost::of(Instr::diff)) + cj(match);
      if (match) return sel[i].branch;
    }
    cost += Cost::of(Instr::j);  // to the ELSE
    return none;
  }
  // the largest dense run, sel[best_low..best_high]
  std::size_t best_low = 0, best_high = 0, best_size = 0;
  if (!no_tables && n >= kCaseJumpTableValues) {
    for (std::size_t i = low; i < low + n - kCaseSequentialValues; ++i) {
      const auto max_accept = static_cast<std::uint32_t>(high - i + 1) * kCaseDensity;
      for (std::size_t j = i + std::max(best_size, kCaseJumpTableValues - 1); j <= high; ++j) {
        const std::uint32_t diff = static_cast<std::uint32_t>(sel[j].value) - static_cast<std::uint32_t>(sel[i].value);
        if (diff > max_accept) break;
        const std::size_t size = j - i + 1;
        if (diff <= kCaseDensity * static_cast<std::uint32_t>(size)) {
          best_low = i;
          best_high = j;
          best_size = size;
        }
      }
    }
  }
  if (best_size == 0) {
    // binary chop: `s; ldc mid; gt; cj lower` (taken when s <= mid)
    const std::size_t mid = (low + high) / 2;
    const bool above = s.value() > sel[mid].value;
    cost += s.load() + Cost::of(Instr::ldc, sel[mid].value) + Cost::of(Instr::gt) + cj(!above);
    return above ? case_select(cost, s, sel, mid + 1, high, none, true) : case_select(cost, s, sel, low, mid, none, true);
  }
  // the table's bounds: `ldc low; s; gt; eqc 0; cj below` and `s; ldc high; gt; eqc 0; cj above`
  const std::int32_t first = sel[best_low].value, last = sel[best_high].value;
  if (first != std::numeric_limits<std::int32_t>::min()) {
    const bool below = s.value() < first;
    cost += Cost::of(Instr::ldc, first) + s.load() + Cost::of(Instr::gt) + Cost::of(Instr::eqc, 0) + cj(below);
    if (below) return best_low > low ? case_select(cost, s, sel, low, best_low - 1, none, false) : none;
  }
  if (last != std::numeric_limits<std::int32_t>::max()) {
    const bool above = s.value() > last;
    cost += s.load() + Cost::of(Instr::ldc, last) + Cost::of(Instr::gt) + Cost::of(Instr::eqc, 0) + cj(above);
    if (above) return best_high < high ? case_select(cost, s, sel, best_high + 1, high, none, false) : none;
  }
  // the jump into the table: `s; [ldc low; diff;] ldc scale; prod; ldc table; ldpi; bsub; gcall`,
  // then the entry's j (to the branch, or to the ELSE for a value not selected)
  cost += s.load();
  if (first != 0) cost += Cost::of(Instr::ldc, first) + Cost::of(Instr::diff);
  cost += Cost::of(Instr::ldc, kCaseTableEntryBytes) + Cost::of(Instr::prod_base) + Cost::cycles_only(prod_extra(kCaseTableEntryBytes)) +
          Cost::of(Instr::ldc, 2) + Cost::of(Instr::ldpi) + Cost::of(Instr::bsub) + Cost::of(Instr::gcall) +
          Cost::of(Instr::j, kCaseTableJumpOffset);
  for (std::size_t i = best_low; i <= best_high; ++i) {
    if (sel[i].value == s.value()) return sel[i].branch;
  }
  return none;
}

// `branches`: a list of lists of selection values (initializer lists, or vectors from the occam
// interpreter).
template <class Branches>
std::size_t case_of(Workspace& ws, const Word& selector, const Branches& branches, bool has_else) {
  check(selector);
  std::vector<Selection> sel;
  std::size_t b = 0;
  for (const auto& values : branches) {
    for (std::int32_t v : values) sel.push_back({v, b});
    ++b;
  }
  if (sel.empty()) throw std::logic_error("CASE: no selection values");
  std::sort(sel.begin(), sel.end(), [](const Selection& x, const Selection& y) { return x.value < y.value; });
  for (std::size_t i = 1; i < sel.size(); ++i) {
    if (sel[i].value == sel[i - 1].value) throw std::logic_error("CASE: a selection value twice");
  }
  // A selector that is not a variable goes to a temporary first (`s; stl t`, then `ldl t`).
  Cost cost;
  Word s = selector;
  if (selector.kind() == Word::Kind::code) {
    const std::uint16_t t = ws.size_words();
    cost += selector.load() + Cost::of(Instr::stl, t);
    s = Word::local(ws, selector.value(), t, selector.type());
  }
  const std::size_t none = b;
  const std::size_t chosen = case_select(cost, s, sel, 0, sel.size() - 1, none, false);
  if (chosen == none && !has_else) throw RunTimeError("CASE: no selection matches and no ELSE");
  ws.charge(cost + Cost::of(Instr::j));  // the branch's closing j
  return chosen;
}

}  // namespace detail

// CASE s: charges the tests that find s's branch and the branch's closing `j`, and returns the
// branch's index in `branches` (each a list of selection values). Without ELSE, no match is an
// error; with_else, no match returns branches.size().
//   switch (case_of(ws, s, {{1}, {3, 5}}, with_else)) { case 0: ...; case 1: ...; default: ... }
inline std::size_t case_of(Workspace& ws, const Word& selector,
                           std::initializer_list<std::initializer_list<std::int32_t>> branches) {
  return detail::case_of(ws, selector, branches, false);
}
inline std::size_t case_of(Workspace& ws, const Word& selector,
                           std::initializer_list<std::initializer_list<std::int32_t>> branches, CaseElse) {
  return detail::case_of(ws, selector, branches, true);
}

}  // namespace t800emu::t800
