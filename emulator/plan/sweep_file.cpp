#include "emulator/plan/sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <span>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "emulator/plan/case_set.hpp"

namespace t800emu::plan {
namespace {

// A grid's values are rounded to this many significant digits, so that 0.1 steps read 0.3, not
// 0.30000000000000004.
constexpr int kGridDigits = 12;
constexpr std::uint64_t kMaxGridValues = 100'000;

const char* kSpeedsMhz[] = {"17.5", "20", "22.5", "25", "30", "35"};  // topology-format.md, SPEED
const char* kLinkMbits[] = {"5", "10", "20"};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  net::SourceLocation at(const toml::source_region& r) const {
    return {file_, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
  }
  [[noreturn]] void fail(const toml::source_region& r, const std::string& message) const {
    throw net::TopologyError(at(r), message);
  }

  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

  // The keys of a table in the order they were written (toml++ keeps them sorted).
  static std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
    std::vector<std::pair<const toml::key*, const toml::node*>> out;
    for (const auto& [k, v] : t) out.emplace_back(&k, &v);
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
      const auto& x = a.first->source().begin;
      const auto& y = b.first->source().begin;
      return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
    return out;
  }

  void only_keys(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& where) const {
    for (const auto& [k, v] : in_file_order(t)) {
      if (std::find(known.begin(), known.end(), k->str()) == known.end()) {
        std::string list;
        for (auto n : known) list += (list.empty() ? "" : ", ") + std::string(n);
        fail(k->source(), fmt::format("unknown key '{}' in {} (expected {})", k->str(), where, list));
      }
    }
  }

  const toml::table& table(const toml::node& n, const std::string& what) const {
    if (!n.is_table()) fail(n.source(), fmt::format("{} is a table, found {}", what, type_name(n)));
    return *n.as_table();
  }
  const toml::array& array(const toml::node& n, const std::string& what) const {
    if (!n.is_array()) fail(n.source(), fmt::format("{} is an array, found {}", what, type_name(n)));
    const auto& a = *n.as_array();
    if (a.empty()) fail(n.source(), fmt::format("{} is empty", what));
    return a;
  }
  double number(const toml::node& n, const std::string& what) const {
    if (!n.is_number()) fail(n.source(), fmt::format("{} is a number, found {}", what, type_name(n)));
    const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
    if (!std::isfinite(v)) fail(n.source(), fmt::format("{} is not a finite number", what));
    return v;
  }
  std::int64_t integer(const toml::node& n, const std::string& what, std::int64_t lo, std::int64_t hi) const {
    if (!n.is_integer()) fail(n.source(), fmt::format("{} is a whole number, found {}", what, type_name(n)));
    const std::int64_t v = n.as_integer()->get();
    if (v < lo || v > hi) fail(n.source(), fmt::format("{} {} is out of range (expected {} .. {})", what, v, lo, hi));
    return v;
  }
  std::string string(const toml::node& n, const std::string& what) const {
    if (!n.is_string()) fail(n.source(), fmt::format("{} is a string, found {}", what, type_name(n)));
    return n.as_string()->get();
  }
  // A PARAM value as a topology's PARAM line writes it: a string as is, a number in full.
  std::string value_text(const toml::node& n, const std::string& what) const {
    if (n.is_string()) return n.as_string()->get();
    if (n.is_integer()) return std::to_string(n.as_integer()->get());
    if (n.is_floating_point()) return number_text(number(n, what));
    fail(n.source(), fmt::format("{} is a string or a number, found {}", what, type_name(n)));
  }

  Axis axis(const std::string& name, const toml::key& key, const toml::node& n) const {
    Axis a;
    a.name = name;
    a.name_where = at(key.source());
    a.where = at(n.source());
    const std::string what = fmt::format("the value of '{}'", name);
    if (n.is_array()) {
      for (const auto& e : array(n, what)) {
        a.values.push_back(value_text(e, fmt::format("each value of '{}'", name)));
        a.value_where.push_back(at(e.source()));
      }
      return a;
    }
    if (!n.is_table()) {
      a.values.push_back(value_text(n, what));
      return a;
    }
    const auto& t = *n.as_table();
    if (t.contains("uniform") || t.contains("log_uniform")) {
      only_keys(t, {"uniform", "log_uniform"}, fmt::format("the random value of '{}'", name));
      const bool log = t.contains("log_uniform");
      if (log && t.contains("uniform")) fail(n.source(), fmt::format("'{}' is either uniform or log_uniform", name));
      const std::string kind = log ? "log_uniform" : "uniform";
      const auto& range = array(*t.get(kind), fmt::format("{} of '{}'", kind, name));
      if (range.size() != 2) fail(range.source(), fmt::format("{} of '{}' is [low, high], found {} values", kind, name, range.size()));
      a.kind = log ? Axis::Kind::log_uniform : Axis::Kind::uniform;
      a.low = number(*range.get(0), "low");
      a.high = number(*range.get(1), "high");
      if (!(a.low < a.high)) fail(range.source(), fmt::format("{} of '{}' is empty: low {} is not below high {}", kind, name, a.low, a.high));
      if (log && a.low <= 0) fail(range.source(), fmt::format("log_uniform of '{}' needs low > 0, found {}", name, a.low));
      return a;
    }
    only_keys(t, {"from", "to", "step", "count", "scale"}, fmt::format("the grid of '{}'", name));
    for (const char* k : {"from", "to"}) {
      if (!t.contains(k)) fail(n.source(), fmt::format("the grid of '{}' needs from, to and step or count (no {})", name, k));
    }
    if (t.contains("step") == t.contains("count")) {
      fail(n.source(), fmt::format("the grid of '{}' needs either step or count", name));
    }
    const double from = number(*t.get("from"), "from"), to = number(*t.get("to"), "to");
    std::string scale = "linear";
    if (const auto* s = t.get("scale")) {
      scale = string(*s, "scale");
      if (scale != "linear" && scale != "log") fail(s->source(), fmt::format("scale '{}' is not known (expected linear or log)", scale));
    }
    const auto rounded = [](double v) { return std::stod(fmt::format("{:.{}g}", v, kGridDigits)); };
    if (const auto* s = t.get("step")) {
      if (scale != "linear") fail(t.get("scale")->source(), "a log grid takes count, not step");
      const double step = number(*s, "step");
      if (!(step > 0)) fail(s->source(), fmt::format("step of '{}' is {}: it must be above 0", name, step));
      if (to < from) fail(n.source(), fmt::format("the grid of '{}' is empty: to {} is below from {}", name, to, from));
      const double span = (to - from) / step;
      if (span >= static_cast<double>(kMaxGridValues)) fail(s->source(), fmt::format("the grid of '{}' has more than {} values", name, kMaxGridValues));
      const auto n_values = static_cast<std::uint64_t>(std::floor(span + 1e-9)) + 1;  // `to` counts despite rounding
      for (std::uint64_t i = 0; i < n_values; ++i) a.values.push_back(number_text(rounded(from + static_cast<double>(i) * step)));
      return a;
    }
    const auto count = static_cast<std::uint64_t>(integer(*t.get("count"), "count", 1, kMaxGridValues));
    if (to < from) fail(n.source(), fmt::format("the grid of '{}' is empty: to {} is below from {}", name, to, from));
    if (scale == "log" && !(from > 0)) fail(t.get("from")->source(), fmt::format("a log grid needs from > 0, found {}", from));
    for (std::uint64_t i = 0; i < count; ++i) {
      const double f = count == 1 ? 0 : static_cast<double>(i) / static_cast<double>(count - 1);
      const double v = scale == "log" ? from * std::pow(to / from, f) : from + f * (to - from);
      a.values.push_back(number_text(rounded(v)));
    }
    return a;
  }

  // A [param] table: each key a PARAM. A dotted key (period.us = 500) is a nested table to TOML;
  // it is read back as the PARAM's name.
  void axes(const toml::table& t, const std::string& prefix, std::vector<Axis>& out) const {
    for (const auto& [k, v] : in_file_order(t)) {
      const std::string name = prefix + std::string(k->str());
      if (v->is_table() && !v->as_table()->is_inline()) {
        axes(*v->as_table(), name + ".", out);
        continue;
      }
      for (const auto& a : out) {
        if (a.name == name) fail(k->source(), fmt::format("PARAM '{}' is given twice", name));
      }
      out.push_back(axis(name, *k, *v));
    }
  }

  void weights(const toml::table& t, const std::string& prefix, std::vector<CostWeight>& out) const {
    for (const auto& [k, v] : in_file_order(t)) {
      const std::string key = prefix + std::string(k->str());
      if (v->is_table() && !v->as_table()->is_inline()) {
        weights(*v->as_table(), key + ".", out);
        continue;
      }
      out.push_back({key, number(*v, fmt::format("the weight of '{}'", key)), at(k->source())});
    }
  }

  std::vector<Choice> speeds(const toml::node& n, const std::string& what, std::span<const char* const> allowed,
                             const std::string& unit) const {
    std::vector<Choice> out;
    for (const auto& e : array(n, what)) {
      const std::string v = e.is_string() ? e.as_string()->get() : number_text(number(e, fmt::format("each of {}", what)));
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        std::string list;
        for (const char* s : allowed) list += (list.empty() ? "" : ", ") + std::string(s);
        fail(e.source(), fmt::format("{} {} {} is not supported (expected {})", what, v, unit, list));
      }
      out.push_back({v, at(e.source())});
    }
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

Sweep parse_sweep(std::string_view text, const std::string& file, const std::string& folder) {
  const Reader r(file);
  toml::table doc;
  try {
    doc = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw net::TopologyError(r.at(e.source()), std::string(e.description()));
  }
  Sweep s;
  s.file = file;
  r.only_keys(doc, {"topologies", "cpu_speeds", "link_speeds", "seed", "samples", "param", "cost", "family"}, "the sweep");
  const auto* topologies = doc.get("topologies");
  if (topologies == nullptr) throw net::TopologyError({file, 1, 1}, "the sweep names no topologies (topologies = [\"single.top\"])");
  for (const auto& t : r.array(*topologies, "topologies")) {
    const std::string path = r.string(t, "each of topologies");
    const std::filesystem::path p(path);
    s.topologies.push_back({path, p.is_absolute() || folder.empty() ? path : (std::filesystem::path(folder) / p).string(), r.at(t.source())});
  }
  if (const auto* n = doc.get("cpu_speeds")) s.cpu_speeds = r.speeds(*n, "cpu_speeds", kSpeedsMhz, "MHz");
  if (const auto* n = doc.get("link_speeds")) s.link_speeds = r.speeds(*n, "link_speeds", kLinkMbits, "Mbit/s");
  if (const auto* n = doc.get("seed")) s.seed = static_cast<std::uint64_t>(r.integer(*n, "seed", 0, INT64_MAX));
  std::uint64_t samples = 0;  // 0: not given
  if (const auto* n = doc.get("samples")) samples = static_cast<std::uint64_t>(r.integer(*n, "samples", 1, sweep_limits::max_cases));
  std::vector<Axis> shared;
  if (const auto* n = doc.get("param")) r.axes(r.table(*n, "param"), "", shared);
  if (const auto* n = doc.get("cost")) {
    const auto& c = r.table(*n, "cost");
    r.only_keys(c, {"weights", "deadline_penalty"}, "[cost]");
    if (const auto* w = c.get("weights")) r.weights(r.table(*w, "cost.weights"), "", s.cost.weights);
    if (const auto* p = c.get("deadline_penalty")) {
      s.cost.deadline_penalty = r.number(*p, "deadline_penalty");
      if (s.cost.deadline_penalty < 0) r.fail(p->source(), fmt::format("deadline_penalty {} is below 0", s.cost.deadline_penalty));
    }
  }
  const auto make_family = [&](std::string name, const std::vector<Axis>& own, std::uint64_t own_samples, const toml::source_region& where,
                               const toml::node* samples_node) {
    Family f;
    f.name = std::move(name);
    f.where = r.at(where);
    for (const auto& a : shared) {
      if (std::none_of(own.begin(), own.end(), [&](const Axis& o) { return o.name == a.name; })) f.axes.push_back(a);
    }
    f.axes.insert(f.axes.end(), own.begin(), own.end());
    const bool random = std::any_of(f.axes.begin(), f.axes.end(), [](const Axis& a) { return a.random(); });
    if (samples_node != nullptr && !random) r.fail(samples_node->source(), "samples given, but no value is random (uniform or log_uniform)");
    if (random && own_samples == 0 && samples == 0) {
      const auto first = std::find_if(f.axes.begin(), f.axes.end(), [](const Axis& a) { return a.random(); });
      throw net::TopologyError(first->where, fmt::format("'{}' is random: the family needs samples (how many draws)", first->name));
    }
    f.samples = random ? (own_samples != 0 ? own_samples : samples) : 1;
    s.families.push_back(std::move(f));
  };
  if (const auto* n = doc.get("family")) {
    if (!n->is_array_of_tables()) r.fail(n->source(), fmt::format("family is an array of tables ([[family]]), found {}", Reader::type_name(*n)));
    std::set<std::string> names;
    for (const auto& e : *n->as_array()) {
      const auto& t = *e.as_table();
      r.only_keys(t, {"name", "samples", "param"}, "[[family]]");
      std::string name = std::to_string(s.families.size() + 1);
      if (const auto* v = t.get("name")) {
        name = r.string(*v, "name");
        if (name.empty()) r.fail(v->source(), "a family's name is empty");
      }
      if (!names.insert(name).second) r.fail(t.get("name") ? t.get("name")->source() : t.source(), fmt::format("family '{}' is given twice", name));
      std::uint64_t own = 0;
      const auto* sn = t.get("samples");
      if (sn != nullptr) own = static_cast<std::uint64_t>(r.integer(*sn, "samples", 1, sweep_limits::max_cases));
      std::vector<Axis> axes;
      if (const auto* p = t.get("param")) r.axes(r.table(*p, "param"), "", axes);
      make_family(name, axes, own, t.source(), sn);
    }
  } else {
    make_family("1", {}, 0, doc.source(), nullptr);
  }
  (void)case_count(s);  // the limit on cases, before anything is expanded
  return s;
}

Sweep load_sweep(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw net::TopologyError({path, 0, 0}, "cannot open the sweep file: it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw net::TopologyError({path, 0, 0}, "cannot open the sweep file");
  std::string text;
  text.resize(sweep_limits::max_file_bytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > sweep_limits::max_file_bytes) {
    throw net::TopologyError({path, 0, 0}, fmt::format("the sweep file is larger than {} bytes", sweep_limits::max_file_bytes));
  }
  return parse_sweep(text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace t800emu::plan
