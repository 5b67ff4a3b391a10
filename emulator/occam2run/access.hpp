#pragma once
// Where a name's value is and what the compiled code spends to reach it (docs/cost-model.md,
// "occam 2 programs"): a Loc is an lvalue (a variable, an element, a slice) with the code that
// loads its address, and the word, BOOL and REAL operands the kernel SDK prices are made from it.
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

#include <boost/container/small_vector.hpp>

#include "emulator/occam2/types.hpp"
#include "emulator/occam2run/runtime.hpp"
#include "emulator/t800/condition.hpp"
#include "emulator/t800/costed.hpp"

namespace t800emu::occam2run {

struct Loc {
  enum class Kind : std::uint8_t {
    local,     // a workspace slot: ldl n (ldlp n for its address)
    pointer,   // a pointer in a workspace slot: ldl n; ldnl 0
    code,      // an address `address` computes; the element at `offset` elements from it
    constant,  // a constant in the code
  };
  std::byte* data = nullptr;
  types::Prim prim = types::Prim::Int;
  boost::container::small_vector<std::int64_t, 3> dims;  // an array's (or slice's) dimensions
  Kind kind = Kind::local;
  std::uint16_t slot = 0;
  bool in_workspace = true;  // an array held in the workspace (base `ldlp n`), else `ldl n`
  t800::Cost address{};
  std::int64_t offset = 0;  // code: elements from `address`; pointer: words from the pointer
  // code with a constant subscript: the slot of the pointer `address` loads (`ldl p`), if so
  std::optional<std::uint16_t> pointer_slot;
  int depth = 1;

  bool is_array() const { return !dims.empty(); }
  std::size_t elements() const {
    std::size_t n = 1;
    for (std::int64_t d : dims) n *= static_cast<std::size_t>(d);
    return n;
  }
  std::size_t bytes() const { return elements() * element_bytes(prim); }
  // The code that leaves the base address of this array (or the address of this scalar) in A.
  t800::Cost base() const {
    using t800::Cost;
    using t800::Instr;
    switch (kind) {
      case Kind::local: return Cost::of(is_array() && !in_workspace ? Instr::ldl : Instr::ldlp, slot);
      case Kind::pointer: return offset == 0 ? Cost::of(Instr::ldl, slot) : Cost::of(Instr::ldl, slot) + Cost::of(Instr::ldnlp, offset);
      case Kind::code: return offset == 0 ? address : address + Cost::of(Instr::ldnlp, offset * static_cast<std::int64_t>(std::max<std::size_t>(1, element_bytes(prim) / 4)));
      case Kind::constant: return Cost::of(Instr::ldc, 0x40) + Cost::of(Instr::ldpi);  // in the constant table
    }
    return {};
  }
  // The code that stores the word in A here: stl n, or through the pointer or address (sb for
  // a byte-sized BYTE or BOOL).
  t800::Cost word_store(bool byte) const {
    using t800::Cost;
    using t800::Instr;
    const Cost put = byte ? Cost::of(Instr::sb) : Cost::of(Instr::stnl, offset);
    switch (kind) {
      case Kind::local: return Cost::of(Instr::stl, slot);
      case Kind::pointer: return Cost::of(Instr::ldl, slot) + put;
      case Kind::code: return address + put;
      case Kind::constant: break;
    }
    throw std::logic_error("occam2run: a store to a constant");
  }
};

// A word-sized integer (INT, INT16, INT32, BYTE, BOOL) in storage.
inline std::int32_t read_word(const std::byte* p, types::Prim prim) {
  switch (prim) {
    case types::Prim::Byte:
    case types::Prim::Bool: return static_cast<std::int32_t>(*reinterpret_cast<const std::uint8_t*>(p));
    case types::Prim::Int16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}
inline void write_word(std::byte* p, types::Prim prim, std::int32_t v) {
  switch (prim) {
    case types::Prim::Byte:
    case types::Prim::Bool: *reinterpret_cast<std::uint8_t*>(p) = static_cast<std::uint8_t>(v); break;
    case types::Prim::Int16: {
      const auto s = static_cast<std::int16_t>(v);
      std::memcpy(p, &s, 2);
      break;
    }
    default: std::memcpy(p, &v, 4); break;
  }
}
template <class T>
T read_as(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
void write_as(std::byte* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

inline t800::WordType word_type(types::Prim p) {
  return p == types::Prim::Byte ? t800::WordType::byte : t800::WordType::int32;
}
inline bool byte_sized(types::Prim p) { return p == types::Prim::Byte || p == types::Prim::Bool; }

}  // namespace t800emu::occam2run
