#pragma once
// Everything a run report says, as plain data with simulated quantities only (no wall clock,
// no addresses), so that the same input gives byte-identical reports (architecture.md §5).
#include <cstdint>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace t800emu::report {

struct LevelSummary {
  int level = 0;
  double timer_us_mean = 0;   // timer ticks between the reads around the level, mean, in us
  std::uint32_t ticks_min = 0, ticks_max = 0;
  double exact_us_mean = 0;   // the emulated time between the two reads, exactly
  std::optional<double> reference_us;  // the reference measurement (RunSummary::reference_name)
  std::string timer;          // "timer 0" or "timer 1": the timer this level was read with
};

// A figure of merit besides the timings: "tracking: worst |q - q_d| = 0.036006 rad".
struct MetricSummary {
  std::string key;    // JSON
  std::string label;  // text
  double value = 0;
  std::string unit;
  int decimals = 6;
};

struct ProcessorSummary {
  std::string name;
  std::string type;         // "T800-20"
  std::string memory;       // "on-chip" / "external, 2 wait states"
  // The memory map (docs/cost-model.md, "The memory map"): the workspaces of its processes at
  // their peaks with the scheduler's words below each, the code bytes its kernels ran (each
  // routine once), and the on-chip RAM they take with the reserved low words.
  std::uint64_t workspace_bytes = 0, code_bytes = 0, onchip_bytes = 0;
  std::uint64_t onchip_capacity = 0;
  double busy_share = 0;    // of the emulated time
  double busy_high_share = 0;
  std::uint64_t preemptions = 0, timeslices = 0;
};

struct LinkSummary {
  std::string name;         // "master.link0 -> worker[0].link1"
  int mbit_per_s = 0;
  std::uint64_t bytes = 0;
  double busy_share = 0;
};

struct RunSummary {
  std::string version;
  std::string topology;      // file name as given
  std::string program;
  std::string description;   // the program's reading in words: "REAL32, trig once, parameters as VAL"
  std::vector<std::pair<std::string, std::string>> settings;  // the same as keys: precision, trig, ...
  std::vector<std::string> warnings;  // e.g. a period the timer cannot keep exactly
  std::string console_screen, console_error;  // an occam program's output (PROGRAM occam)
  bool periodic = true;
  double period_us = 1000;   // the period kept (whole ticks of the timer the program waits on)
  std::uint64_t periods = 0;
  std::string level_timer = "timer 0";  // the timer the levels were read with ("mixed" if not all one)
  std::string reference_name = "paper";  // whose measurements the comparison column holds
  std::vector<LevelSummary> levels;
  double total_timer_us = 0, total_exact_us = 0;
  std::optional<double> reference_total_us;
  double latency_worst_us = 0, latency_mean_us = 0;
  // Over the periods: the least latency, the nearest-rank percentiles, and the jitter, peak to
  // peak (worst - least); percentiles are exact while latency_resolution_ps is 1 (see
  // program::LatencyDistribution), else upper bounds to within that many ps.
  double latency_min_us = 0, latency_p50_us = 0, latency_p99_us = 0, latency_jitter_us = 0;
  std::int64_t latency_resolution_ps = 1;
  double throughput_per_s = 0;  // periods per second the network could sustain
  std::uint64_t deadline_misses = 0;
  std::vector<ProcessorSummary> processors;
  std::vector<LinkSummary> links;
  // Of all the resource time the run used, the share the links spent moving bytes: summed link
  // busy time over summed link and processor busy time (0 on one CPU).
  double communication_share = 0;
  double emulated_s = 0;
  // The last period's outputs ("torques" tau1, tau2 in N m) and a hash of every period's.
  std::string outputs_name = "torques";
  std::string hash_name = "torque";  // one output, singular: "torque hash", JSON torque_hash, "sample->torque"
  std::vector<std::string> output_names;
  std::string output_unit;
  std::vector<double> last_outputs;
  std::uint64_t output_hash = 0;
  std::vector<MetricSummary> metrics;
};

// How much a report says: everything, or (brief, for large networks) the summary without a line
// or entry per processor and per link.
enum class Detail { full, brief };

std::string format_text(const RunSummary& s, Detail detail = Detail::full);
std::string format_json(const RunSummary& s, Detail detail = Detail::full);

}  // namespace t800emu::report
