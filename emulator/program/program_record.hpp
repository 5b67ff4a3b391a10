#pragma once
// What a periodic program observes about itself, period by period, aggregated so that memory
// stays flat however long the run: per level the timer ticks (as the paper measured, with the
// timer of the process that read them) and the exact emulated time; per period the latency from
// sample to outputs and deadline misses; a hash of every output's bits (so two mappings can be
// checked to compute the same values); and named metrics. Nothing here knows which controller
// or program filled it in: the session turns it into a report. An observer, when set, is also
// given each period as a row (PeriodRow) as soon as the period ends: `t800emu run --csv`.
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "emulator/program/latency_distribution.hpp"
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

struct ProgramRecord;

// One period as a row: its index (0 = the first), when its sample was taken, its latency
// (sample to outputs), each level's timer ticks (as the report's level table counts them), and
// its outputs.
struct PeriodRow {
  std::uint64_t period = 0;
  sim::Time sampled;
  sim::Duration latency;
  bool deadline_met = true;
  std::span<const std::uint32_t> level_ticks;
  std::span<const double> outputs;
};

// Watches the periods of a run as they end, in order; it only watches (the report is the same
// with or without). An exception it throws stops the run as a failing process would.
class PeriodObserver {
 public:
  virtual ~PeriodObserver() = default;
  virtual void period(const ProgramRecord& record, const PeriodRow& row) = 0;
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
  std::string console_screen, console_error;  // what an occam program output on its console
  LatencyDistribution latencies;      // every period's latency, for percentiles and jitter
  PeriodObserver* observer = nullptr;  // given each period's row when set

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
  // Sets every field of the metric `key`, which keeps its place if it was there.
  void put_metric(const std::string& key, const std::string& label, double value, const std::string& unit, int decimals) {
    Metric& m = metric(key);
    m.label = label;
    m.value = value;
    m.unit = unit;
    m.decimals = decimals;
  }

  // One period's end: its latency (sample to outputs) and its work time (cycle).
  void add_latency(sim::Duration latency, sim::Duration cycle) {
    ++periods;
    latency_sum += latency;
    if (latency > latency_worst) latency_worst = latency;
    if (cycle > cycle_worst) cycle_worst = cycle;
    if (period.ps() > 0 && latency > period) ++deadline_misses;
    latencies.add(latency);
  }
  // A period's end as a whole: add_latency, add_outputs, and the row to the observer. The levels
  // of the period are added before (add_levels), possibly by other processes.
  template <class F>
  void end_period(sim::Time sampled, sim::Duration latency, sim::Duration cycle, std::span<const F> values) {
    const std::uint64_t index = periods;
    add_latency(latency, cycle);
    add_outputs<F>(values);
    if (observer == nullptr) return;
    PendingRow row = take_pending(index);
    row.ticks.resize(levels.size());
    const PeriodRow out{index, sampled, latency, !(period.ps() > 0 && latency > period), row.ticks, last_outputs};
    observer->period(*this, out);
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
      if (observer != nullptr) {  // this level's samples so far = the index of the period it belongs to
        auto& row = pending(s.samples).ticks;
        if (row.size() < levels.size()) row.resize(levels.size());
        row[first_level + l] = ticks[l + 1] - ticks[l];
      }
      s.add(ticks[l + 1] - ticks[l], at[l + 1] - at[l]);
    }
  }

 private:
  // The level ticks of periods not yet ended, from period pending_first_ on (a pipeline's first
  // stage may be several periods ahead of its last); only kept while an observer watches.
  struct PendingRow {
    std::vector<std::uint32_t> ticks;
  };
  std::deque<PendingRow> pending_;
  std::uint64_t pending_first_ = 0;
  PendingRow& pending(std::uint64_t index) {
    while (pending_first_ + pending_.size() <= index) pending_.emplace_back();
    return pending_[index - pending_first_];
  }
  PendingRow take_pending(std::uint64_t index) {
    (void)pending(index);
    while (pending_first_ < index) {  // periods that ended without a row cannot come back
      pending_.pop_front();
      ++pending_first_;
    }
    PendingRow row = std::move(pending_.front());
    pending_.pop_front();
    ++pending_first_;
    return row;
  }
};

}  // namespace t800emu::program
