// occam 2's types as the checker computes them. A type is a primitive (or CHAN / TIMER) with
// zero or more array dimensions, outermost first: [3][4]INT is {Int, {3, 4}}. The later
// costing pass reads sizes from here (INT is 32 bits on the T800).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace t800emu::occam2::types {

enum class Prim : std::uint8_t { Bool, Byte, Int, Int16, Int32, Int64, Real32, Real64, Chan, Timer };

constexpr std::int64_t kOpen = -1;  // the length of an open dimension, []T in a formal

struct Protocol;

struct Type {
  Prim prim = Prim::Int;
  std::vector<std::int64_t> dims;        // kOpen for an open dimension
  const Protocol* protocol = nullptr;    // Chan only

  bool is_array() const { return !dims.empty(); }
  Type element() const;  // one dimension fewer
};

// One item of a sequential protocol: a type, or a counted array `count.type::[]element`.
struct ProtocolItem {
  Type type;                   // the item, or the count's type when counted
  std::optional<Type> element; // counted: the array's type ([]element)
};

struct Tag {
  std::string name;
  std::vector<ProtocolItem> items;
};

// A channel's protocol: simple (one item), sequential (items), or tagged (CASE).
struct Protocol {
  std::string name;  // empty for an anonymous protocol written in CHAN OF
  bool tagged = false;
  std::vector<ProtocolItem> items;  // not tagged
  std::vector<Tag> tags;            // tagged
};

bool is_integer(Prim p);  // INT, INT16, INT32, INT64, BYTE
bool is_real(Prim p);
bool is_data(Prim p);     // not CHAN or TIMER
int bits(Prim p);         // BOOL and BYTE 8, INT 32 on the T800
// The value range of an integer type (BYTE 0..255; INT the T800's 32 bits).
std::int64_t min_value(Prim p);
std::int64_t max_value(Prim p);

std::string to_string(Prim p);
std::string to_string(const Type& t);  // "[4]INT", "[]BYTE", "CHAN OF INT"

// Same type: same primitive, same dimensions (an open dimension matches any length), channels
// of the same protocol (named protocols by identity, anonymous ones by structure).
bool same(const Type& a, const Type& b);
bool same(const Protocol& a, const Protocol& b);

}  // namespace t800emu::occam2::types
