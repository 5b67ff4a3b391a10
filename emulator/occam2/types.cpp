#include "emulator/occam2/types.hpp"

#include <fmt/format.h>

namespace t800emu::occam2::types {

Type Type::element() const {
  Type t = *this;
  if (!t.dims.empty()) t.dims.erase(t.dims.begin());
  return t;
}

bool is_integer(Prim p) {
  return p == Prim::Byte || p == Prim::Int || p == Prim::Int16 || p == Prim::Int32 || p == Prim::Int64;
}
bool is_real(Prim p) { return p == Prim::Real32 || p == Prim::Real64; }
bool is_data(Prim p) { return p != Prim::Chan && p != Prim::Timer; }

int bits(Prim p) {
  switch (p) {
    case Prim::Bool: case Prim::Byte: return 8;
    case Prim::Int16: return 16;
    case Prim::Int: case Prim::Int32: case Prim::Real32: return 32;
    case Prim::Int64: case Prim::Real64: return 64;
    case Prim::Chan: case Prim::Timer: return 32;  // a channel word, a timer (no storage)
  }
  return 32;
}

std::int64_t min_value(Prim p) {
  if (p == Prim::Byte || p == Prim::Bool) return 0;
  if (bits(p) == 64) return INT64_MIN;
  return -(std::int64_t{1} << (bits(p) - 1));
}

std::int64_t max_value(Prim p) {
  if (p == Prim::Byte) return 255;
  if (p == Prim::Bool) return 1;
  if (bits(p) == 64) return INT64_MAX;
  return (std::int64_t{1} << (bits(p) - 1)) - 1;
}

std::string to_string(Prim p) {
  switch (p) {
    case Prim::Bool: return "BOOL";
    case Prim::Byte: return "BYTE";
    case Prim::Int: return "INT";
    case Prim::Int16: return "INT16";
    case Prim::Int32: return "INT32";
    case Prim::Int64: return "INT64";
    case Prim::Real32: return "REAL32";
    case Prim::Real64: return "REAL64";
    case Prim::Chan: return "CHAN";
    case Prim::Timer: return "TIMER";
  }
  return "?";
}

namespace {
std::string protocol_text(const Protocol* p) {
  if (p == nullptr) return "?";
  if (!p->name.empty()) return p->name;
  std::string s;
  for (const ProtocolItem& i : p->items) {
    if (!s.empty()) s += "; ";
    s += to_string(i.type);
    if (i.element) s += "::" + to_string(*i.element);
  }
  return s;
}
}  // namespace

std::string to_string(const Type& t) {
  std::string s;
  for (std::int64_t d : t.dims) s += d == kOpen ? "[]" : fmt::format("[{}]", d);
  if (t.prim == Prim::Chan) return s + "CHAN OF " + protocol_text(t.protocol);
  return s + to_string(t.prim);
}

bool same(const ProtocolItem& a, const ProtocolItem& b) {
  return same(a.type, b.type) && a.element.has_value() == b.element.has_value() &&
         (!a.element || same(*a.element, *b.element));
}

bool same(const Protocol& a, const Protocol& b) {
  if (&a == &b) return true;
  if (!a.name.empty() || !b.name.empty() || a.tagged || b.tagged) return false;  // named: by identity
  if (a.items.size() != b.items.size()) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    if (!same(a.items[i], b.items[i])) return false;
  }
  return true;
}

bool same(const Type& a, const Type& b) {
  if (a.prim != b.prim || a.dims.size() != b.dims.size()) return false;
  for (std::size_t i = 0; i < a.dims.size(); ++i) {
    if (a.dims[i] != b.dims[i] && a.dims[i] != kOpen && b.dims[i] != kOpen) return false;
  }
  if (a.prim == Prim::Chan) {
    if (a.protocol == nullptr || b.protocol == nullptr) return a.protocol == b.protocol;
    return same(*a.protocol, *b.protocol);
  }
  return true;
}

}  // namespace t800emu::occam2::types
