#include "emulator/report/run_summary.hpp"

#include <fmt/format.h>

#include <utility>

#include <nlohmann/json.hpp>

namespace t800emu::report {

namespace {
std::string diff_text(double emulated, std::optional<double> paper) {
  if (!paper) return "";
  const double d = emulated - *paper;
  return fmt::format("{:+.1f} us ({:+.1f}%)", d, 100.0 * d / *paper);
}

// The busiest of a list (the first of equals), for the brief report.
template <class T>
const T* busiest(const std::vector<T>& items) {
  const T* best = nullptr;
  for (const auto& i : items) {
    if (best == nullptr || i.busy_share > best->busy_share) best = &i;
  }
  return best;
}
}  // namespace

std::string format_text(const RunSummary& s, Detail detail) {
  const bool brief = detail == Detail::brief;
  std::string out;
  auto line = [&out](const std::string& l) { out += l + "\n"; };
  line(fmt::format("t800emu {} - topology {} - program {}{}", s.version, s.topology, s.program,
                   s.description.empty() ? "" : " (" + s.description + ")"));
  if (!brief) {
    for (const auto& p : s.processors) {
      line(fmt::format("  processor {}: {}, {}; workspace {} bytes, code {} bytes, on-chip {} of {} bytes", p.name, p.type,
                       p.memory, p.workspace_bytes, p.code_bytes, p.onchip_bytes, p.onchip_capacity));
    }
  }
  if (s.periodic) line(fmt::format("  {} periods of {:.0f} us, {:.3f} s emulated", s.periods, s.period_us, s.emulated_s));
  else line(fmt::format("  {:.6f} s emulated", s.emulated_s));
  for (const auto& w : s.warnings) line("  warning: " + w);
  // an occam program's console, each line indented under its channel's name
  for (const auto& [name, text] : {std::pair<const char*, const std::string&>{"screen", s.console_screen}, {"error", s.console_error}}) {
    if (text.empty()) continue;
    line(fmt::format("  {}:", name));
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      line("    " + text.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  line("");
  if (!s.levels.empty()) {
    const bool mixed = s.level_timer == "mixed";
    const std::string timer = mixed ? "timer" : s.level_timer;
    // The reference and difference columns only where the reference gives a figure (the paper's
    // are for one T800-20 in on-chip memory): an empty column would read as a comparison.
    bool referenced = s.reference_total_us.has_value();
    for (const auto& l : s.levels) referenced = referenced || l.reference_us.has_value();
    if (referenced) {
      line(fmt::format("level   {} (mean)   ticks     exact      {:>7}    difference ({} - {})", timer, s.reference_name, timer,
                       s.reference_name));
    } else {
      line(fmt::format("level   {} (mean)   ticks     exact", timer));
    }
    const auto reference = [&](double emulated, std::optional<double> figure) {
      if (!referenced) return std::string();
      return fmt::format("  {:>6}   {}", figure ? fmt::format("{:.0f} us", *figure) : "", diff_text(emulated, figure));
    };
    for (const auto& l : s.levels) {
      std::string row = fmt::format("{:<7} {:>10.3f} us   {:>3}..{:<3}  {:>8.3f} us{}", l.level, l.timer_us_mean, l.ticks_min,
                                    l.ticks_max, l.exact_us_mean, reference(l.timer_us_mean, l.reference_us));
      if (mixed) row += fmt::format("  (read with {})", l.timer);
      line(row);
    }
    line(fmt::format("{:<7} {:>10.3f} us   {:>8}  {:>8.3f} us{}", "total", s.total_timer_us, "", s.total_exact_us,
                     reference(s.total_timer_us, s.reference_total_us)));
    line("");
  }
  if (s.periodic) {
    line(fmt::format("deadline {:.0f} us: met {}/{}, missed {}; latency sample->{} worst {:.3f} us, mean {:.3f} us",
                     s.period_us, s.periods - s.deadline_misses, s.periods, s.deadline_misses, s.hash_name, s.latency_worst_us,
                     s.latency_mean_us));
    line(fmt::format("latency sample->{}: min {:.3f} us, p50 {:.3f} us, p99 {:.3f} us, max {:.3f} us, jitter {:.3f} us (max - min){}",
                     s.hash_name, s.latency_min_us, s.latency_p50_us, s.latency_p99_us, s.latency_worst_us, s.latency_jitter_us,
                     s.latency_resolution_ps > 1 ? fmt::format("; percentiles to within {} ps", s.latency_resolution_ps) : ""));
    line(fmt::format("throughput: the network could sustain {:.0f} periods/s", s.throughput_per_s));
  }
  if (brief) {
    if (const auto* p = busiest(s.processors)) {
      line(fmt::format("processors: {}, busiest {} busy {:.2f}% (--brief: no line per processor)", s.processors.size(), p->name,
                       100 * p->busy_share));
    }
    if (const auto* l = busiest(s.links)) {
      line(fmt::format("links: {} directions, busiest {} busy {:.2f}% (--brief: no line per link)", s.links.size(), l->name,
                       100 * l->busy_share));
    }
  } else {
    for (const auto& p : s.processors) {
      line(fmt::format("processor {}: busy {:.2f}% (high priority {:.2f}%), idle {:.2f}%, preemptions {}, timeslices {}", p.name,
                       100 * p.busy_share, 100 * p.busy_high_share, 100 * (1 - p.busy_share), p.preemptions, p.timeslices));
    }
    for (const auto& l : s.links) {
      // A direction that moved no data but was busy carried acknowledges of the other way's bytes.
      line(fmt::format("link {} at {} Mbit/s: {} bytes, busy {:.2f}%{}", l.name, l.mbit_per_s, l.bytes, 100 * l.busy_share,
                       l.bytes == 0 && l.busy_share > 0 ? " (acknowledges only, of the bytes sent the other way)" : ""));
    }
  }
  if (!s.links.empty()) {
    line(fmt::format("communication {:.1f}% / computation {:.1f}% of the busy time of links and processors",
                     100 * s.communication_share, 100 * (1 - s.communication_share)));
  }
  if (!s.output_names.empty()) {
    std::string values;
    for (std::size_t i = 0; i < s.output_names.size() && i < s.last_outputs.size(); ++i) {
      values += fmt::format("{}{} = {:.6g}{}{}", i == 0 ? "" : ", ", s.output_names[i], s.last_outputs[i],
                            s.output_unit.empty() ? "" : " ", s.output_unit);
    }
    line(fmt::format("{} (last period): {}; {} hash {:016x}", s.outputs_name, values, s.hash_name, s.output_hash));
  }
  for (const auto& m : s.metrics) {
    line(fmt::format("{} = {:.{}f}{}{}", m.label, m.value, m.decimals, m.unit.empty() ? "" : " ", m.unit));
  }
  return out;
}

std::string format_json(const RunSummary& s, Detail detail) {
  nlohmann::ordered_json j;
  j["version"] = s.version;
  j["topology"] = s.topology;
  j["program"] = s.program;
  for (const auto& [key, value] : s.settings) j[key] = value;
  if (!s.warnings.empty()) j["warnings"] = s.warnings;
  // bytes, read as Latin-1 (JSON strings are UTF-8)
  const auto latin1 = [](const std::string& bytes) {
    std::string out;
    for (const char ch : bytes) {
      const auto b = static_cast<unsigned char>(ch);
      if (b < 0x80) {
        out.push_back(ch);
      } else {
        out.push_back(static_cast<char>(0xC0 | (b >> 6)));
        out.push_back(static_cast<char>(0x80 | (b & 0x3F)));
      }
    }
    return out;
  };
  if (!s.console_screen.empty()) j["screen"] = latin1(s.console_screen);
  if (!s.console_error.empty()) j["error"] = latin1(s.console_error);
  j["period_us"] = s.period_us;
  j["periods"] = s.periods;
  j["level_timer"] = s.level_timer;
  auto& levels = j["levels"] = nlohmann::ordered_json::array();
  for (const auto& l : s.levels) {
    nlohmann::ordered_json o;
    o["level"] = l.level;
    o["emulated_us"] = l.timer_us_mean;
    o["ticks_min"] = l.ticks_min;
    o["ticks_max"] = l.ticks_max;
    o["exact_us"] = l.exact_us_mean;
    o[s.reference_name + "_us"] = l.reference_us ? nlohmann::ordered_json(*l.reference_us) : nlohmann::ordered_json(nullptr);
    if (s.level_timer == "mixed") o["timer"] = l.timer;
    levels.push_back(o);
  }
  j["total_us"] = s.total_timer_us;
  j["total_exact_us"] = s.total_exact_us;
  j[s.reference_name + "_total_us"] = s.reference_total_us ? nlohmann::ordered_json(*s.reference_total_us) : nlohmann::ordered_json(nullptr);
  j["latency_us"] = s.latency_worst_us;
  j["latency_mean_us"] = s.latency_mean_us;
  j["latency_min_us"] = s.latency_min_us;
  j["latency_p50_us"] = s.latency_p50_us;
  j["latency_p99_us"] = s.latency_p99_us;
  j["latency_max_us"] = s.latency_worst_us;
  j["latency_jitter_us"] = s.latency_jitter_us;
  j["latency_resolution_ps"] = s.latency_resolution_ps;
  j["throughput_per_s"] = s.throughput_per_s;
  j["deadline_misses"] = s.deadline_misses;
  if (detail == Detail::brief) {  // counts instead of an entry each
    j["processor_count"] = s.processors.size();
    j["link_count"] = s.links.size();
  } else {
    auto& procs = j["processors"] = nlohmann::ordered_json::array();
    for (const auto& p : s.processors) {
      procs.push_back({{"name", p.name}, {"type", p.type}, {"memory", p.memory}, {"workspace_bytes", p.workspace_bytes},
                       {"code_bytes", p.code_bytes}, {"onchip_bytes", p.onchip_bytes}, {"onchip_capacity", p.onchip_capacity},
                       {"busy_share", p.busy_share},
                       {"busy_high_share", p.busy_high_share}, {"preemptions", p.preemptions},
                       {"timeslices", p.timeslices}});
    }
    auto& links = j["links"] = nlohmann::ordered_json::array();
    for (const auto& l : s.links) {
      links.push_back({{"name", l.name}, {"mbit_per_s", l.mbit_per_s}, {"bytes", l.bytes}, {"busy_share", l.busy_share}});
    }
  }
  j["communication_share"] = s.communication_share;
  j["emulated_s"] = s.emulated_s;
  if (!s.output_names.empty()) {
    j[s.outputs_name] = s.last_outputs;
    j[s.hash_name + "_hash"] = fmt::format("{:016x}", s.output_hash);
  }
  for (const auto& m : s.metrics) j[m.key] = m.value;
  return j.dump(2) + "\n";
}

}  // namespace t800emu::report
