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
  const auto& best = *by_latency.front();
  out += fmt::format("; fastest is {} ({:.1f} us worst latency)", short_name(best.run.topology), best.run.latency_worst_us);
  if (by_latency.size() > 1) {
    const auto& next = *by_latency[1];
    out += fmt::format(", {:.2f}x faster than {} ({:.1f} us)", next.run.latency_worst_us / best.run.latency_worst_us,
                       short_name(next.run.topology), next.run.latency_worst_us);
  }
  return out;
}

std::string format_comparison_text(const std::vector<ComparedRun>& runs) {
  std::string out;
  if (runs.empty()) return out;
  const auto& first = runs.front().run;
  out += fmt::format("t800emu {} - compare ({}{}speedup relative to {})\n\n", first.version, first.description,
                     first.description.empty() ? "" : "; ", short_name(first.topology));
  out += fmt::format("{:<16} {:<9} {:>5}  {:>12}  {:>12}  {:>10}  {:>13}  {:>8}  {:>7}\n", "topology", "program", "cpus",
                     "latency (us)", "mean (us)", "periods/s", "deadline", "speedup", "comm.");
  for (const auto& c : runs) {
    const auto& r = c.run;
    out += fmt::format("{:<16} {:<9} {:>5}  {:>12.3f}  {:>12.3f}  {:>10.0f}  {:>13}  {:>7.3f}x  {:>6.1f}%\n",
                       short_name(r.topology), r.program, r.processors.size(), r.latency_worst_us, r.latency_mean_us,
                       r.throughput_per_s,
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
