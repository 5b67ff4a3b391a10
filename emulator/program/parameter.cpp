#include "emulator/program/parameter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace t800emu::program {

namespace {

using net::TopologyError;

// A count is read as signed, so that a negative one is reported as out of range, not as not a
// number; a number must be finite.
// A setting as its user wrote it, for messages: a topology's PARAM line or --param on the
// command line.
std::string written(const ParameterSetting& s) {
  return s.where.file == "command line" ? fmt::format("--param {}={}", s.name, s.value) : fmt::format("PARAM {} = {}", s.name, s.value);
}
std::string named(const ParameterSetting& s) {
  return s.where.file == "command line" ? fmt::format("--param {}", s.name) : fmt::format("PARAM {}", s.name);
}

void parse_into(const ParameterSpec& spec, const ParameterSetting& s, double& number, std::string& text) {
  const char* end = s.value.data() + s.value.size();
  switch (spec.kind) {
    case ParameterSpec::Kind::number: {
      double v = 0;
      auto [ptr, ec] = std::from_chars(s.value.data(), end, v);
      if (ec != std::errc{} || ptr != end || !std::isfinite(v)) {
        throw TopologyError(s.where, fmt::format("{}: '{}' is not a number", named(s), s.value));
      }
      if (v < spec.minimum || v > spec.maximum) {
        throw TopologyError(s.where, fmt::format("{} is out of range (expected {})", written(s), spec.range_text()));
      }
      number = v;
      break;
    }
    case ParameterSpec::Kind::count: {
      std::int64_t v = 0;
      auto [ptr, ec] = std::from_chars(s.value.data(), end, v);
      if (ec != std::errc{} || ptr != end) {
        throw TopologyError(s.where, fmt::format("{}: '{}' is not a whole number", named(s), s.value));
      }
      if (static_cast<double>(v) < spec.minimum || static_cast<double>(v) > spec.maximum) {
        throw TopologyError(s.where, fmt::format("{} is out of range (expected {})", written(s), spec.range_text()));
      }
      number = static_cast<double>(v);
      break;
    }
    case ParameterSpec::Kind::text:
      text = s.value;
      break;
    case ParameterSpec::Kind::choice: {
      for (const auto& c : spec.choices) {
        if (c == s.value) {
          text = c;
          return;
        }
      }
      std::string expected;
      for (const auto& c : spec.choices) expected += (expected.empty() ? "" : " or ") + c;
      throw TopologyError(s.where, fmt::format("{} '{}' is not known (expected {})", s.name, s.value, expected));
    }
  }
}

std::string number_text(double v) { return fmt::format("{}", v); }

}  // namespace

ParameterSpec ParameterSpec::number(std::string name, std::string unit, double lo, double hi, std::string def, std::string doc) {
  ParameterSpec p;
  p.name = std::move(name);
  p.kind = Kind::number;
  p.unit = std::move(unit);
  p.minimum = lo;
  p.maximum = hi;
  p.default_value = std::move(def);
  p.doc = std::move(doc);
  return p;
}
ParameterSpec ParameterSpec::count(std::string name, std::string unit, std::uint64_t lo, std::uint64_t hi, std::string def,
                                   std::string doc) {
  ParameterSpec p = number(std::move(name), std::move(unit), static_cast<double>(lo), static_cast<double>(hi), std::move(def), std::move(doc));
  p.kind = Kind::count;
  return p;
}
ParameterSpec ParameterSpec::choice(std::string name, std::vector<std::string> choices, std::string def, std::string doc) {
  ParameterSpec p;
  p.name = std::move(name);
  p.kind = Kind::choice;
  p.default_value = std::move(def);
  p.choices = std::move(choices);
  p.doc = std::move(doc);
  return p;
}

ParameterSpec ParameterSpec::text(std::string name, std::string def, std::string doc) {
  ParameterSpec p;
  p.name = std::move(name);
  p.kind = Kind::text;
  p.default_value = std::move(def);
  p.doc = std::move(doc);
  return p;
}

std::string ParameterSpec::range_text() const {
  if (kind == Kind::text) return "text";
  if (kind == Kind::choice) {
    std::string out;
    for (const auto& c : choices) out += (out.empty() ? "" : " | ") + c;
    return out;
  }
  return number_text(minimum) + " .. " + number_text(maximum);
}

ParameterValues ParameterValues::resolve(const std::vector<ParameterSpec>& specs, const std::vector<ParameterSetting>& settings) {
  ParameterValues out;
  for (const auto& spec : specs) {
    Value v;
    v.kind = spec.kind;
    ParameterSetting def{spec.name, spec.default_value, {"default"}, {"default"}};
    parse_into(spec, def, v.number, v.text);  // a bad default is a bug in the declaration
    out.values_[spec.name] = v;
  }
  for (const auto& s : settings) {
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParameterSpec& p) { return p.name == s.name; });
    if (spec == specs.end()) {
      throw TopologyError(s.name_where, fmt::format("unknown {} '{}'", s.where.file == "command line" ? "parameter" : "PARAM", s.name));
    }
    Value& v = out.values_[s.name];
    parse_into(*spec, s, v.number, v.text);
    v.set = true;
    v.where = s.where;
  }
  return out;
}

const ParameterValues::Value& ParameterValues::at(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error(fmt::format("parameter '{}' is not declared", name));
  return it->second;
}

double ParameterValues::number(std::string_view name) const { return at(name).number; }
std::uint64_t ParameterValues::count(std::string_view name) const { return static_cast<std::uint64_t>(at(name).number); }
const std::string& ParameterValues::choice(std::string_view name) const { return at(name).text; }
const net::SourceLocation* ParameterValues::set_at(std::string_view name) const {
  const Value& v = at(name);
  return v.set ? &v.where : nullptr;
}

std::vector<ParameterSetting> settings_from(const net::Topology& t) {
  std::vector<ParameterSetting> out;
  for (const auto& p : t.params) out.push_back({p.name, p.value, p.where, p.name_where});
  return out;
}

}  // namespace t800emu::program
