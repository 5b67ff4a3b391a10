#pragma once
// What a periodic program observes about itself, period by period, aggregated so that memory
// stays flat however long the run: per level the timer ticks (as the paper measured, with the
// timer of the process that read them) and the exact emulated time; per period the latency from
// sample to outputs and deadline misses; a hash of every output's bits (so two mappings can be
// checked to compute the same values); and named metrics. Nothing here knows which controller
// or program filled it in: the session turns it into a report.
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "emulator/sim/time.hpp"

namespace t800emu::program {

struct LevelStats {
  std::string name;                   // "1", "2", ... or a program's own
  std::uint32_t timer_tick_ns = 0;    // of the timer the level was read with (0: not read yet)
  std::uint64_t ticks_sum = 0;
  std::uint32_t ticks_min = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t ticks_max = 0;
  sim::Duration exact_sum;
  std::uint64_t samples = 0;
  std::optional<double> reference_us;  // a published measurement to compare with (the paper's)

  void add(std::uint32_t ticks, sim::Duration exact) {
    ticks_sum += ticks;
    ticks_min = ticks < ticks_min ? ticks : ticks_min;
    ticks_max = ticks > ticks_max ? ticks : ticks_max;
    exact_sum += exact;
    ++samples;
  }
};

// A figure of merit a program reports besides its timings (tracking error, ...).
struct Metric {
  std::string key;    // JSON key: "worst_tracking_error_rad"
  std::string label;  // text: "tracking: worst |q - q_d|"
  double value = 0;
  std::string unit;   // "rad"
  int decimals = 6;
};

struct ProgramRecord {
  std::vector<LevelStats> levels;
  std::optional<double> reference_total_us;
  std::uint64_t periods = 0;
  std::uint64_t deadline_misses = 0;
  // The period the program actually keeps (whole ticks of the timer it waits on), against which
  // deadlines are judged; zero for a program that is not periodic.
  sim::Duration period;
  sim::Duration latency_worst;
  sim::Duration latency_sum;
  // The longest time one process of the mapping took over one period's work; no new period can
  // start sooner, so it bounds the throughput.
  sim::Duration cycle_worst;
  // The outputs of each period ("torques": tau1, tau2 in N m), the last period's values and a
  // hash of every one's bits (FNV-1a).
  std::string outputs_name = "outputs";
  std::string output_name = "output";  // one of them: "torque hash", "sample->torque"
  std::vector<std::string> output_names;
  std::string output_unit;
  std::vector<double> last_outputs;
  std::uint64_t output_hash = 14695981039346656037ull;
  std::vector<Metric> metrics;
  std::vector<std::string> warnings;  // said in the report, e.g. a period rounded to the timer

  void resize_levels(std::size_t n) {
    if (levels.size() < n) levels.resize(n);
    for (std::size_t i = 0; i < levels.size(); ++i) {
      if (levels[i].name.empty()) levels[i].name = std::to_string(i + 1);
    }
  }
  Metric& metric(const std::string& key) {
    for (auto& m : metrics) {
      if (m.key == key) return m;
    }
    return metrics.emplace_back(Metric{key, key, 0, "", 6});
  }

  // One period's end: its latency (sample to outputs) and its work time (cycle).
  void add_latency(sim::Duration latency, sim::Duration cycle) {
    ++periods;
    latency_sum += latency;
    if (latency > latency_worst) latency_worst = latency;
    if (cycle > cycle_worst) cycle_worst = cycle;
    if (period.ps() > 0 && latency > period) ++deadline_misses;
  }
  template <class F>
  void add_outputs(std::span<const F> values) {
    const auto* b = reinterpret_cast<const unsigned char*>(values.data());
    for (std::size_t i = 0; i < values.size_bytes(); ++i) {
      output_hash ^= b[i];
      output_hash *= 1099511628211ull;
    }
    last_outputs.assign(values.begin(), values.end());
  }
  // The levels of one period read from a timer around each (ticks[0..n], at[0..n]).
  void add_levels(std::span<const std::uint32_t> ticks, std::span<const sim::Time> at, std::uint32_t tick_ns,
                  std::size_t first_level = 0) {
    resize_levels(first_level + ticks.size() - 1);
    for (std::size_t l = 0; l + 1 < ticks.size(); ++l) {
      LevelStats& s = levels[first_level + l];
      s.timer_tick_ns = tick_ns;
      s.add(ticks[l + 1] - ticks[l], at[l + 1] - at[l]);
    }
  }
};

}  // namespace t800emu::program
