#include "emulator/program/precedence_graph.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace t800emu::program {

PrecedenceGraph precedence_graph(const ControllerShape& shape, std::span<const std::uint64_t> cycles) {
  const std::size_t n = shape.operations.size();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  PrecedenceGraph g;
  g.level_of.assign(n, 1);
  g.depends_on.assign(n, {});
  g.cycles.assign(n, 0);
  for (std::size_t i = 0; i < n && i < cycles.size(); ++i) g.cycles[i] = cycles[i];
  std::vector<std::size_t> writer(shape.variables.size(), kNone);  // the last writer so far
  std::vector<std::uint64_t> path(n, 0);                           // heaviest path ending here
  std::vector<std::size_t> via(n, kNone);
  for (std::size_t i = 0; i < n; ++i) {
    const Operation& op = shape.operations[i];
    for (std::size_t v : op.reads) {
      const std::size_t w = v < writer.size() ? writer[v] : kNone;
      if (w == kNone || std::find(g.depends_on[i].begin(), g.depends_on[i].end(), w) != g.depends_on[i].end()) continue;
      g.depends_on[i].push_back(w);
    }
    std::sort(g.depends_on[i].begin(), g.depends_on[i].end());
    for (std::size_t w : g.depends_on[i]) {
      const int step = shape.operations[w].kind == Operation::Kind::expression ? 1 : 0;
      g.level_of[i] = std::max(g.level_of[i], g.level_of[w] + step);
      if (via[i] == kNone || path[w] > path[via[i]]) via[i] = w;
    }
    path[i] = (via[i] == kNone ? 0 : path[via[i]]) + g.cycles[i];
    for (std::size_t v : op.writes) {
      if (v < writer.size()) writer[v] = i;
    }
  }
  int deepest = 0;
  for (int l : g.level_of) deepest = std::max(deepest, l);
  g.levels.resize(static_cast<std::size_t>(deepest));
  for (int l = 1; l <= deepest; ++l) g.levels[static_cast<std::size_t>(l - 1)].level = l;
  for (std::size_t i = 0; i < n; ++i) {
    auto& level = g.levels[static_cast<std::size_t>(g.level_of[i] - 1)];
    level.operations.push_back(i);
    level.cycles += g.cycles[i];
    level.widest_cycles = std::max(level.widest_cycles, g.cycles[i]);
    g.total_cycles += g.cycles[i];
  }
  std::size_t end = kNone;
  for (std::size_t i = 0; i < n; ++i) {
    if (end == kNone || path[i] > path[end]) end = i;
  }
  if (end != kNone) {
    g.critical_path_cycles = path[end];
    for (std::size_t i = end; i != kNone; i = via[i]) g.critical_path.push_back(i);
    std::reverse(g.critical_path.begin(), g.critical_path.end());
  }
  return g;
}

namespace {

std::string names(const ControllerShape& s, const std::vector<std::size_t>& vars) {
  std::string out;
  for (std::size_t v : vars) out += (out.empty() ? "" : ", ") + s.variables[v];
  return out;
}

nlohmann::ordered_json json_names(const ControllerShape& s, const std::vector<std::size_t>& vars) {
  auto out = nlohmann::ordered_json::array();
  for (std::size_t v : vars) out.push_back(s.variables[v]);
  return out;
}

std::string graph_text(const ControllerShape& s, const PrecedenceGraph& g, const std::string& grade) {
  std::string out = fmt::format("precedence graph of {} ({} operations, {} levels; cycles at T800-{})\n\n", s.controller,
                                s.operations.size(), g.levels.size(), grade);
  for (const auto& level : g.levels) {
    out += fmt::format("level {}: {} operations, {} cycles, longest {} cycles\n", level.level, level.operations.size(),
                       level.cycles, level.widest_cycles);
    for (std::size_t i : level.operations) {
      const Operation& op = s.operations[i];
      out += fmt::format("  {:<14} {:>6} cycles  {:<10} reads {}; writes {}\n", op.name, g.cycles[i],
                         op.kind == Operation::Kind::call ? "(call)" : "", names(s, op.reads), names(s, op.writes));
    }
  }
  std::string path;
  for (std::size_t i : g.critical_path) path += (path.empty() ? "" : " -> ") + s.operations[i].name;
  out += fmt::format("\ncritical path: {} cycles ({})\n", g.critical_path_cycles, path);
  out += fmt::format("total work: {} cycles; average parallelism {:.2f}\n", g.total_cycles, g.parallelism());
  out += "parallelism profile (operations per level):";
  for (const auto& level : g.levels) out += fmt::format(" {}", level.operations.size());
  out += "\n";
  return out;
}

std::string graph_json(const ControllerShape& s, const PrecedenceGraph& g) {
  nlohmann::ordered_json j;
  j["kernel"] = s.controller;
  auto& levels = j["levels"] = nlohmann::ordered_json::array();
  for (const auto& level : g.levels) {
    nlohmann::ordered_json l;
    l["level"] = level.level;
    l["cycles"] = level.cycles;
    auto& ops = l["operations"] = nlohmann::ordered_json::array();
    for (std::size_t i : level.operations) {
      const Operation& op = s.operations[i];
      nlohmann::ordered_json o;
      o["name"] = op.name;
      o["kind"] = op.kind == Operation::Kind::call ? "call" : "expression";
      o["cycles"] = g.cycles[i];
      o["reads"] = json_names(s, op.reads);
      o["writes"] = json_names(s, op.writes);
      auto& deps = o["depends_on"] = nlohmann::ordered_json::array();
      for (std::size_t d : g.depends_on[i]) deps.push_back(s.operations[d].name);
      ops.push_back(o);
    }
    levels.push_back(l);
  }
  auto& path = j["critical_path"] = nlohmann::ordered_json::array();
  for (std::size_t i : g.critical_path) path.push_back(s.operations[i].name);
  j["critical_path_cycles"] = g.critical_path_cycles;
  j["total_cycles"] = g.total_cycles;
  j["parallelism"] = g.parallelism();
  auto& profile = j["parallelism_profile"] = nlohmann::ordered_json::array();
  for (const auto& level : g.levels) profile.push_back(level.operations.size());
  return j.dump(2) + "\n";
}

// DOT: one cluster per level, an edge per dependency labelled with the variables it carries.
std::string graph_dot(const ControllerShape& s, const PrecedenceGraph& g) {
  const auto quote = [](const std::string& t) {
    std::string out = "\"";
    for (char c : t) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
  };
  std::string out = fmt::format("digraph {} {{\n  rankdir=TB;\n  node [shape=box, fontname=\"Helvetica\"];\n", quote(s.controller));
  for (const auto& level : g.levels) {
    out += fmt::format("  subgraph cluster_level{} {{\n    label={};\n", level.level,
                       quote(fmt::format("level {} ({} cycles)", level.level, level.cycles)));
    for (std::size_t i : level.operations) {
      const Operation& op = s.operations[i];
      out += fmt::format("    op{} [label={}{}];\n", i, quote(fmt::format("{}\\n{} cycles", op.name, g.cycles[i])),
                         op.kind == Operation::Kind::call ? ", style=rounded" : "");
    }
    out += "  }\n";
  }
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    for (std::size_t d : g.depends_on[i]) {
      std::vector<std::size_t> carried;
      for (std::size_t v : s.operations[i].reads) {
        const auto& w = s.operations[d].writes;
        if (std::find(w.begin(), w.end(), v) != w.end()) carried.push_back(v);
      }
      out += fmt::format("  op{} -> op{} [label={}];\n", d, i, quote(names(s, carried)));
    }
  }
  return out + "}\n";
}

}  // namespace

std::string format_graph(const ControllerShape& shape, const PrecedenceGraph& graph, GraphFormat format,
                         const std::string& clock_grade) {
  switch (format) {
    case GraphFormat::json: return graph_json(shape, graph);
    case GraphFormat::dot: return graph_dot(shape, graph);
    case GraphFormat::text: break;
  }
  return graph_text(shape, graph, clock_grade);
}

}  // namespace t800emu::program
