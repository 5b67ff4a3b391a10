#pragma once
// A program's or controller's parameters, declared once (name, unit, range, default, doc) and
// set by a topology's PARAM lines and by the command line. Values are checked against their
// declaration where they are read, so a program only ever sees values in range, by type.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/net/topology.hpp"

namespace t800emu::program {

struct ParameterSpec {
  enum class Kind { number, count, choice, text };  // text: any string (a file name, a list)
  std::string name;
  Kind kind = Kind::number;
  std::string unit;                  // "kg", "us", "" for none
  double minimum = 0, maximum = 0;   // number and count (inclusive)
  std::string default_value;         // as a user would write it ("1000", "REAL32")
  std::string default_shown;         // for listings when the default is computed ("twice the periods + 1 s")
  std::vector<std::string> choices;  // choice
  std::string doc;

  static ParameterSpec number(std::string name, std::string unit, double lo, double hi, std::string def, std::string doc);
  static ParameterSpec count(std::string name, std::string unit, std::uint64_t lo, std::uint64_t hi, std::string def,
                             std::string doc);
  static ParameterSpec choice(std::string name, std::vector<std::string> choices, std::string def, std::string doc);
  static ParameterSpec text(std::string name, std::string def, std::string doc);
  // "1 .. 100000000", "REAL32 | REAL64", for listings and messages.
  std::string range_text() const;
};

// One setting: a PARAM line or a command-line option, with where it was written.
struct ParameterSetting {
  std::string name;
  std::string value;
  net::SourceLocation where;       // the value
  net::SourceLocation name_where;  // the name (for "unknown PARAM")
};

// The values of a set of declared parameters, each checked against its spec.
class ParameterValues {
 public:
  double number(std::string_view name) const;
  std::uint64_t count(std::string_view name) const;
  const std::string& choice(std::string_view name) const;
  const std::string& text(std::string_view name) const { return choice(name); }
  bool is(std::string_view name, std::string_view choice_value) const { return choice(name) == choice_value; }
  // Whether the user set it (not the default), and where.
  const net::SourceLocation* set_at(std::string_view name) const;
  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }

  // Sets from the declaration's defaults, then the settings in order (later wins). Throws
  // net::TopologyError at the setting for a bad value, or for a name no spec declares.
  static ParameterValues resolve(const std::vector<ParameterSpec>& specs, const std::vector<ParameterSetting>& settings);

 private:
  struct Value {
    ParameterSpec::Kind kind = ParameterSpec::Kind::number;
    double number = 0;
    std::string text;
    bool set = false;
    net::SourceLocation where;
  };
  const Value& at(std::string_view name) const;
  std::map<std::string, Value, std::less<>> values_;
};

// The topology's PARAM lines as settings.
std::vector<ParameterSetting> settings_from(const net::Topology& t);

}  // namespace t800emu::program
