#pragma once
// Costed arrays of INT and BYTE, their subscripts and abbreviations, charging what `occ21 -t800`
// emits (docs/cost-model.md, "The kernel SDK: integers and control flow"):
//  - occ21 keeps an array of at most 8 bytes in the workspace (its base is `ldlp n`) and a larger
//    one in the separate vector space, reached through a pointer in the workspace (`ldl p`);
//  - a[i] with a variable index: `i; ldc N; csub0; base; wsub; ldnl 0` for INT (`bsub; lb` for
//    BYTE); a store is `e; i; ldc N; csub0; base; wsub; stnl 0` (`bsub; sb`); without the error
//    checks the `ldc N; csub0` goes;
//  - a[k] with a constant index is checked when compiling and addressed directly: `ldl n+k` in
//    the workspace, `ldl p; ldnl k` in the vector space; a BYTE element is `base; adc k; lb`
//    (`ldnlp k/4` when k is a multiple of 4);
//  - `y IS a[i]:` stores the element's address in a new slot (`... wsub; stl y`) and then reads
//    `ldl y; ldnl 0` and writes `e; ldl y; stnl 0`; with a constant index it is just a name for
//    the element (no code). `VAL INT z IS a[i]:` is z := a[i] (occ21 copies the value to a local:
//    write it so). An abbreviation of a whole variable is a C++ reference: no code.
// Declarations cost nothing (occ21's `ldl vsp; ldnlp k; stl p` setting up a vector-space pointer
// runs once, before the timed code). An index out of range is a RunTimeError where the element is
// used.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <type_traits>

#include "emulator/t800/costed_int.hpp"

namespace t800emu::t800 {

// occ21 (trandef.h MAX_WS_ARRAY_BYTES): arrays of up to 8 bytes stay in the workspace.
inline constexpr std::size_t kMaxWorkspaceArrayBytes = 8;

template <class T>
struct ElementTraits;
template <>
struct ElementTraits<Int32> {
  using value_type = std::int32_t;
  static constexpr std::size_t bytes = 4;
  static constexpr WordType type = WordType::int32;
};
template <>
struct ElementTraits<Byte> {
  using value_type = std::uint8_t;
  static constexpr std::size_t bytes = 1;
  static constexpr WordType type = WordType::byte;
};

template <class T, std::size_t N>
class Array;

// a[i]: an element, read as a Word or assigned to. The index is fixed when it is made.
template <class T, std::size_t N>
class ArrayElement {
 public:
  using Traits = ElementTraits<T>;
  ArrayElement(Array<T, N>& a, const Word& index) : array_(&a), index_(index) {}
  ArrayElement(const ArrayElement&) = default;

  bool in_range() const { return index_.value() >= 0 && static_cast<std::size_t>(index_.value()) < N; }
  const Word& index() const { return index_; }
  Array<T, N>& array() const { return *array_; }

  // The code that leaves the element's address in A (a variable index).
  Cost address() const {
    Cost c = index_.load();
    if (array_->workspace().error_checks()) c += Cost::of(Instr::ldc, static_cast<std::int64_t>(N)) + Cost::of(Instr::csub0);
    return c + array_->base() + Cost::of(Traits::bytes == 1 ? Instr::bsub : Instr::wsub);
  }
  int address_depth() const { return std::max(index_.depth(), 2); }
  const char* error() const { return index_.error() != nullptr ? index_.error() : (in_range() ? nullptr : "subscript out of range"); }
  typename Traits::value_type value() const { return in_range() ? array_->value(static_cast<std::size_t>(index_.value())) : 0; }

  operator Word() const {  // NOLINT: an element is an operand
    Workspace& ws = array_->workspace();
    if (index_.is_constant()) {
      const auto k = index_.value();
      if (Traits::bytes == 4 && Array<T, N>::kInWorkspace && in_range()) {
        return Word::local(ws, static_cast<std::int32_t>(value()), static_cast<std::uint16_t>(array_->slot() + k), Traits::type);
      }
      const Cost load = Traits::bytes == 4 ? array_->base() + Cost::of(Instr::ldnl, k)
                                           : array_->base() + byte_offset(k) + Cost::of(Instr::lb);
      return Word::code(&ws, static_cast<std::int32_t>(value()), load, 1, Traits::type, error());
    }
    const Cost load = address() + (Traits::bytes == 4 ? Cost::of(Instr::ldnl, 0) : Cost::of(Instr::lb));
    return Word::code(&ws, static_cast<std::int32_t>(value()), load, address_depth(), Traits::type, error());
  }

  // a[i] := e: e, then the address, then the store.
  ArrayElement& operator=(const Word& e) {
    detail::check(e);
    if (error() != nullptr) throw RunTimeError(error());
    check_type(e);
    Workspace& ws = array_->workspace();
    ws.charge(e.load() + store());
    array_->preset(static_cast<std::size_t>(index_.value()), static_cast<typename Traits::value_type>(e.value()));
    return *this;
  }
  ArrayElement& operator=(const ArrayElement& other) { return *this = static_cast<Word>(other); }

  // The code after the value is in A: address and store (a constant index: direct).
  Cost store() const {
    if (index_.is_constant()) {
      const auto k = index_.value();
      if (Traits::bytes == 4) {
        return Array<T, N>::kInWorkspace ? Cost::of(Instr::stl, array_->slot() + k)
                                         : array_->base() + Cost::of(Instr::stnl, k);
      }
      return array_->base() + byte_offset(k) + Cost::of(Instr::sb);
    }
    return address() + (Traits::bytes == 4 ? Cost::of(Instr::stnl, 0) : Cost::of(Instr::sb));
  }

 private:
  // A constant byte offset: nothing, `ldnlp k/4` for whole words, else `adc k`.
  static Cost byte_offset(std::int32_t k) {
    if (k == 0) return {};
    return k % 4 == 0 ? Cost::of(Instr::ldnlp, k / 4) : Cost::of(Instr::adc, k);
  }
  static void check_type(const Word& e) {
    if (e.type() != WordType::literal && e.type() != Traits::type) {
      throw std::logic_error("costed arrays: an element assigned a value of another type");
    }
    if (Traits::bytes == 1 && (e.value() < 0 || e.value() > 255)) throw std::logic_error("costed arrays: a BYTE out of 0..255");
  }

  Array<T, N>* array_;
  Word index_;
};

// [N]INT or [N]BYTE, in the workspace (up to 8 bytes) or the vector space.
template <class T, std::size_t N>
class Array {
 public:
  using Traits = ElementTraits<T>;
  using value_type = typename Traits::value_type;
  static constexpr std::size_t kBytes = N * Traits::bytes;
  static constexpr bool kInWorkspace = kBytes <= kMaxWorkspaceArrayBytes;

  explicit Array(Workspace& ws)
      : ws_(&ws), slot_(ws.allocate(kInWorkspace ? static_cast<std::uint16_t>((kBytes + 3) / 4) : 1)) {}
  Array(Workspace& ws, std::initializer_list<value_type> init) : Array(ws) {
    std::size_t k = 0;
    for (value_type v : init) values_.at(k++) = v;
  }
  Array(const Array&) = delete;

  ArrayElement<T, N> operator[](const Word& index) { return {*this, index}; }

  value_type value(std::size_t k) const { return values_.at(k); }
  void preset(std::size_t k, value_type v) { values_.at(k) = v; }
  Workspace& workspace() const { return *ws_; }
  // The array's first slot (in the workspace) or the slot of its pointer (vector space).
  std::uint16_t slot() const { return slot_; }
  // Its base address: `ldlp n` or `ldl p`.
  Cost base() const { return kInWorkspace ? Cost::of(Instr::ldlp, slot_) : Cost::of(Instr::ldl, slot_); }

 private:
  Workspace* ws_;
  std::uint16_t slot_;
  std::array<value_type, N> values_{};
};

// y IS a[i]: a name for one element.
template <class T, std::size_t N>
class Abbreviation {
 public:
  using Traits = ElementTraits<T>;
  Abbreviation(const Abbreviation&) = default;
  explicit Abbreviation(ArrayElement<T, N> e) : element_(e) {
    if (element_.error() != nullptr) throw RunTimeError(element_.error());
    if (!element_.index().is_constant()) {
      Workspace& ws = element_.array().workspace();
      pointer_ = ws.allocate(1);
      ws.charge(element_.address() + Cost::of(Instr::stl, pointer_));
    }
  }

  operator Word() const {  // NOLINT: used as an operand
    if (element_.index().is_constant()) return static_cast<Word>(element_);
    const Cost load = Cost::of(Instr::ldl, pointer_) + (Traits::bytes == 4 ? Cost::of(Instr::ldnl, 0) : Cost::of(Instr::lb));
    return Word::code(&element_.array().workspace(), static_cast<std::int32_t>(element_.value()), load, 1, Traits::type);
  }
  Abbreviation& operator=(const Word& e) {
    if (element_.index().is_constant()) {
      element_ = e;
      return *this;
    }
    detail::check(e);
    const Cost store = Cost::of(Instr::ldl, pointer_) + (Traits::bytes == 4 ? Cost::of(Instr::stnl, 0) : Cost::of(Instr::sb));
    element_.array().workspace().charge(e.load() + store);
    element_.array().preset(static_cast<std::size_t>(element_.index().value()), static_cast<typename Traits::value_type>(e.value()));
    return *this;
  }
  Abbreviation& operator=(const Abbreviation& other) { return *this = static_cast<Word>(other); }

 private:
  ArrayElement<T, N> element_;
  std::uint16_t pointer_ = 0;
};

template <class T, std::size_t N>
Abbreviation<T, N> abbreviate(ArrayElement<T, N> e) {
  return Abbreviation<T, N>(e);
}

}  // namespace t800emu::t800
