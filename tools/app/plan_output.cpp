#include "tools/app/plan_output.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace t800emu::app {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

const std::string* setting(const plan::Case& c, const std::string& name) {
  for (const auto& s : c.settings) {
    if (s.name == name) return &s.value;
  }
  return nullptr;
}

std::string cost_formula(const plan::Sweep& sweep) {
  std::string f;
  for (const auto& w : sweep.cost.weights) f += fmt::format("{}{} * {}", f.empty() ? "" : " + ", plan::number_text(w.weight), w.key);
  return f + fmt::format("{}{} * deadline_miss_share", f.empty() ? "" : " + ", plan::number_text(sweep.cost.deadline_penalty));
}

}  // namespace

PlanColumns plan_columns(const plan::Sweep& sweep, const std::vector<std::string>& metric_keys) {
  PlanColumns c;
  for (const auto& f : sweep.families) {
    for (const auto& a : f.axes) {
      if (std::find(c.params.begin(), c.params.end(), a.name) == c.params.end()) c.params.push_back(a.name);
    }
  }
  c.figures = plan::latency_figure_keys();
  for (const auto& k : metric_keys) {
    if (std::find(c.figures.begin(), c.figures.end(), k) == c.figures.end()) c.figures.push_back(k);
  }
  c.cpu_speed = !sweep.cpu_speeds.empty();
  c.link_speed = !sweep.link_speeds.empty();
  return c;
}

std::string csv_header(const PlanColumns& columns) {
  std::vector<std::string> h = {"case", "family", "topology"};
  if (columns.cpu_speed) h.push_back("cpu_speed_mhz");
  if (columns.link_speed) h.push_back("link_speed_mbit_s");
  h.insert(h.end(), columns.params.begin(), columns.params.end());
  h.insert(h.end(), {"status", "cost"});
  h.insert(h.end(), columns.figures.begin(), columns.figures.end());
  h.push_back("note");
  std::string out;
  for (const auto& s : h) out += (out.empty() ? "" : ",") + csv_field(s);
  return out + "\n";
}

std::string case_note(const plan::CaseResult& r, const plan::CaseCost& cost) {
  if (!r.ok) return r.failure;
  if (!cost.value) return fmt::format("no cost: it reports no {}", cost.missing);
  return "";
}

std::string csv_row(const plan::Sweep& sweep, const PlanColumns& columns, const plan::Case& c, const plan::CaseResult& r,
                    const plan::CaseCost& cost) {
  std::vector<std::string> f = {std::to_string(c.index), sweep.families[c.family].name, sweep.topologies[c.topology].path};
  if (columns.cpu_speed) f.push_back(c.cpu_speed ? c.cpu_speed->value : "");
  if (columns.link_speed) f.push_back(c.link_speed ? c.link_speed->value : "");
  for (const auto& p : columns.params) {
    const std::string* v = setting(c, p);
    f.push_back(v ? *v : "");
  }
  f.push_back(r.ok ? "ok" : "failed");
  f.push_back(cost.value ? plan::number_text(*cost.value) : "");
  for (const auto& k : columns.figures) {
    const double* v = r.find(k);
    f.push_back(v ? plan::number_text(*v) : "");
  }
  f.push_back(case_note(r, cost));
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + csv_field(f[i]);
  return out + "\n";
}

std::string plan_json(const plan::Sweep& sweep, const std::vector<plan::Case>& cases, const std::vector<plan::CaseResult>& results,
                      const std::vector<plan::CaseCost>& costs, const std::vector<std::uint64_t>& ranking) {
  // Non-finite figures (a diverged plant) are written as strings: JSON has no number for them.
  const auto number = [](double v) -> nlohmann::ordered_json {
    if (std::isfinite(v)) return v;
    return plan::number_text(v);
  };
  std::vector<std::uint64_t> rank_of(cases.size());
  for (std::size_t r = 0; r < ranking.size(); ++r) rank_of[ranking[r]] = r + 1;
  nlohmann::ordered_json j;
  j["sweep"] = sweep.file;
  j["cases"] = cases.size();
  auto& cost = j["cost"];
  cost["formula"] = cost_formula(sweep);
  cost["weights"] = nlohmann::ordered_json::object();
  for (const auto& w : sweep.cost.weights) cost["weights"][w.key] = w.weight;
  cost["deadline_penalty"] = sweep.cost.deadline_penalty;
  j["ranking"] = ranking;
  auto& rows = j["results"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const auto& r = results[i];
    nlohmann::ordered_json row;
    row["case"] = c.index;
    row["rank"] = rank_of[i];
    row["family"] = sweep.families[c.family].name;
    row["topology"] = sweep.topologies[c.topology].path;
    if (c.cpu_speed) row["cpu_speed_mhz"] = c.cpu_speed->value;
    if (c.link_speed) row["link_speed_mbit_s"] = c.link_speed->value;
    row["param"] = nlohmann::ordered_json::object();
    for (const auto& s : c.settings) row["param"][s.name] = s.value;
    row["status"] = r.ok ? "ok" : "failed";
    row["cost"] = costs[i].value ? number(*costs[i].value) : nlohmann::ordered_json();
    row["figures"] = nlohmann::ordered_json::object();
    for (const auto& f : r.figures) row["figures"][f.key] = number(f.value);
    if (const std::string note = case_note(r, costs[i]); !note.empty()) row["note"] = note;
    rows.push_back(std::move(row));
  }
  return j.dump(2) + "\n";
}

std::string plan_table(const plan::Sweep& sweep, const std::vector<plan::Case>& cases, const std::vector<plan::CaseResult>& results,
                       const std::vector<plan::CaseCost>& costs, const std::vector<std::uint64_t>& ranking, std::size_t top) {
  const auto failed = static_cast<std::size_t>(std::count_if(results.begin(), results.end(), [](const auto& r) { return !r.ok; }));
  std::string out = fmt::format("sweep {}: {} cases, {} failed\ncost = {}\n\n", sweep.file, cases.size(), failed, cost_formula(sweep));
  // Columns: what varies across the sweep, then the weighted figures and the deadline.
  const auto varies = [&](const auto& value_of) {
    std::set<std::string> seen;
    for (const auto& c : cases) seen.insert(value_of(c));
    return seen.size() > 1;
  };
  std::vector<std::string> head = {"rank", "case", "cost"};
  std::vector<std::function<std::string(const plan::Case&, const plan::CaseResult&)>> cell = {};
  if (sweep.families.size() > 1) {
    head.push_back("family");
    cell.push_back([&](const plan::Case& c, const plan::CaseResult&) { return sweep.families[c.family].name; });
  }
  if (varies([](const plan::Case& c) { return std::to_string(c.topology); })) {
    head.push_back("topology");
    cell.push_back([&](const plan::Case& c, const plan::CaseResult&) { return sweep.topologies[c.topology].path; });
  }
  if (sweep.cpu_speeds.size() > 1) {
    head.push_back("cpu MHz");
    cell.push_back([](const plan::Case& c, const plan::CaseResult&) { return c.cpu_speed->value; });
  }
  if (sweep.link_speeds.size() > 1) {
    head.push_back("link Mbit/s");
    cell.push_back([](const plan::Case& c, const plan::CaseResult&) { return c.link_speed->value; });
  }
  for (const auto& p : plan_columns(sweep, {}).params) {
    const auto value = [p](const plan::Case& c) {
      const std::string* v = setting(c, p);
      return v ? *v : std::string("-");
    };
    if (!varies(value)) continue;
    head.push_back(p);
    cell.push_back([value](const plan::Case& c, const plan::CaseResult&) { return value(c); });
  }
  std::vector<std::string> figures;
  for (const auto& w : sweep.cost.weights) figures.push_back(w.key);
  for (const char* k : {"latency_worst_us", "deadline_misses"}) {
    if (std::find(figures.begin(), figures.end(), k) == figures.end()) figures.emplace_back(k);
  }
  for (const auto& k : figures) {
    head.push_back(k);
    cell.push_back([k](const plan::Case&, const plan::CaseResult& r) {
      const double* v = r.find(k);
      return v ? fmt::format("{:.6g}", *v) : std::string("-");
    });
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < std::min(top, ranking.size()); ++i) {
    const auto k = ranking[i];
    std::vector<std::string> row = {std::to_string(i + 1), std::to_string(k), costs[k].value ? fmt::format("{:.6g}", *costs[k].value) : "-"};
    for (const auto& f : cell) row.push_back(f(cases[k], results[k]));
    row.push_back(case_note(results[k], costs[k]));
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (std::size_t c = 0; c < head.size(); ++c) {
    width[c] = head[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
  }
  const auto line = [&](const std::vector<std::string>& r) {
    std::string s;
    for (std::size_t c = 0; c < head.size(); ++c) s += fmt::format("{}{:<{}}", c ? "  " : "", r[c], width[c]);
    if (r.size() > head.size() && !r.back().empty()) s += "  " + r.back();
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + "\n";
  };
  out += line(head);
  for (const auto& r : rows) out += line(r);
  if (ranking.size() > top) out += fmt::format("({} more in the CSV and JSON)\n", ranking.size() - top);
  return out;
}

}  // namespace t800emu::app
