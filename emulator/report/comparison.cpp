#include "emulator/report/comparison.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace t800emu::report {

namespace {

// The file name without its folders: what a table column can hold.
std::string short_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}

}  // namespace

std::vector<ComparedRun> compare(std::vector<RunSummary> runs) {
  std::vector<ComparedRun> out;
  for (auto& r : runs) out.push_back({std::move(r), 1});
  if (out.empty()) return out;
  const double first = out.front().run.latency_worst_us;
  for (auto& c : out) c.speedup = c.run.latency_worst_us > 0 ? first / c.run.latency_worst_us : 0;
  return out;
}

std::string conclusion(const std::vector<ComparedRun>& runs) {
  if (runs.empty()) return "";
  std::vector<std::string> meet, miss;
  for (const auto& c : runs) (c.run.deadline_misses == 0 ? meet : miss).push_back(short_name(c.run.topology));
  std::string out;
  if (miss.empty()) out = fmt::format("all meet their deadline");
  else if (meet.empty()) out = fmt::format("none meets its deadline");
  else out = fmt::format("{} meet{} the deadline, {} miss{} it", list(meet), meet.size() == 1 ? "s" : "", list(miss),
                         miss.size() == 1 ? "es" : "");
  std::vector<const ComparedRun*> by_latency;
  for (const auto& c : runs) by_latency.push_back(&c);
  std::stable_sort(by_latency.begin(), by_latency.end(),
                   [](const ComparedRun* a, const ComparedRun* b) { return a->run.latency_worst_us < b->run.latency_worst_us; });
  // Latencies are whole picoseconds converted alike, so equal ones compare equal: a tie, not
  // "1.00x faster".
  std::vector<std::string> fastest;
  std::size_t next = 0;
  while (next < by_latency.size() && by_latency[next]->run.latency_worst_us == by_latency.front()->run.latency_worst_us) {
    fastest.push_back(short_name(by_latency[next++]->run.topology));
  }
  const auto& best = *by_latency.front();
  if (fastest.size() == 1) {
    out += fmt::format("; fastest is {} ({:.1f} us worst latency)", fastest.front(), best.run.latency_worst_us);
  } else {
    out += fmt::format("; fastest is a tie between {} ({:.1f} us worst latency)", list(fastest), best.run.latency_worst_us);
  }
  if (next < by_latency.size()) {
    const auto& after = *by_latency[next];
    out += fmt::format(", {:.2f}x faster than {} ({:.1f} us)", after.run.latency_worst_us / best.run.latency_worst_us,
                       short_name(after.run.topology), after.run.latency_worst_us);
  }
  return out;
}

std::string format_comparison_text(const std::vector<ComparedRun>& runs) {
  std::string out;
  if (runs.empty()) return out;
  const auto& first = runs.front().run;
  out += fmt::format("t800emu {} - compare ({}{}speedup relative to {})\n\n", first.version, first.description,
                     first.description.empty() ? "" : "; ", short_name(first.topology));
  // The name columns are as wide as their longest entry (at least the header's), so a long file
  // name pushes the table right instead of breaking its columns.
  std::size_t name_width = 15, program_width = 8;
  for (const auto& c : runs) {
    name_width = std::max(name_width, short_name(c.run.topology).size());
    program_width = std::max(program_width, c.run.program.size());
  }
  out += fmt::format("{:<{}}  {:<{}}  {:>5}  {:>12}  {:>12}  {:>10}  {:>13}  {:>8}  {:>7}\n", "topology", name_width, "program",
                     program_width, "cpus", "latency (us)", "mean (us)", "periods/s", "deadline", "speedup", "comm.");
  for (const auto& c : runs) {
    const auto& r = c.run;
    out += fmt::format("{:<{}}  {:<{}}  {:>5}  {:>12.3f}  {:>12.3f}  {:>10.0f}  {:>13}  {:>7.3f}x  {:>6.1f}%\n",
                       short_name(r.topology), name_width, r.program, program_width, r.processors.size(), r.latency_worst_us,
                       r.latency_mean_us, r.throughput_per_s,
                       r.deadline_misses == 0 ? fmt::format("met {}", r.periods)
                                              : fmt::format("missed {}/{}", r.deadline_misses, r.periods),
                       c.speedup, 100 * r.communication_share);
  }
  out += "\nconclusion: " + conclusion(runs) + "\n";
  return out;
}

std::string format_comparison_json(const std::vector<ComparedRun>& runs) {
  nlohmann::ordered_json j;
  auto& list = j["topologies"] = nlohmann::ordered_json::array();
  for (const auto& c : runs) {
    const auto& r = c.run;
    nlohmann::ordered_json o;
    o["topology"] = r.topology;
    o["program"] = r.program;
    o["processors"] = r.processors.size();
    o["latency_us"] = r.latency_worst_us;
    o["latency_mean_us"] = r.latency_mean_us;
    o["throughput_per_s"] = r.throughput_per_s;
    o["periods"] = r.periods;
    o["deadline_misses"] = r.deadline_misses;
    o["speedup"] = c.speedup;
    o["communication_share"] = r.communication_share;
    o["total_us"] = r.total_timer_us;
    if (!r.output_names.empty()) o[r.hash_name + "_hash"] = fmt::format("{:016x}", r.output_hash);
    list.push_back(o);
  }
  j["conclusion"] = conclusion(runs);
  return j.dump(2) + "\n";
}

}  // namespace t800emu::report
