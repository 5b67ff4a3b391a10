#pragma once
// What the controller observes about itself, period by period, aggregated so that memory stays
// flat however long the run: per level the timer-0 ticks (as the paper measured) and the exact
// emulated time, per period the latency from sample to torque and deadline misses, and a hash
// of every torque's bits (so two mappings can be checked to compute the same torques).
#include <array>
#include <cstdint>
#include <limits>

#include "emulator/sim/time.hpp"
#include "emulator/t800/cost_table.hpp"

namespace t800emu::kernels {

struct LevelStats {
  std::uint64_t ticks_sum = 0;
  std::uint32_t ticks_min = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t ticks_max = 0;
  sim::Duration exact_sum;
  void add(std::uint32_t ticks, sim::Duration exact) {
    ticks_sum += ticks;
    ticks_min = ticks < ticks_min ? ticks : ticks_min;
    ticks_max = ticks > ticks_max ? ticks : ticks_max;
    exact_sum += exact;
  }
};

struct ControlRecord {
  std::array<LevelStats, 4> levels;
  // The tick of the timer the levels were read with: timer 0 (1 us) at high priority, timer 1
  // (64 us) at low (t800-timing.md §5).
  std::uint32_t timer_tick_ns = t800::facts::timer0_tick_ns;
  std::uint64_t periods = 0;
  std::uint64_t deadline_misses = 0;
  sim::Duration latency_worst;
  sim::Duration latency_sum;
  // The longest time one process of the mapping took over one period's work; no new period can
  // start sooner, so it bounds the throughput (for one CPU or the farm's master: the latency).
  sim::Duration cycle_worst;
  std::uint64_t torque_hash = 14695981039346656037ull;  // FNV-1a over the torques' bytes
  std::array<double, 2> last_torques{0, 0};
  double worst_tracking_error = 0;  // rad, |q - q_d| over the run (planning-level quality)

  // One period of a program that reads the timer around each level (ticks[0..4], at[0..4]):
  // its level times, latency, work time (cycle) and torques.
  template <class Torques>
  void add_period(const std::uint32_t (&ticks)[5], const sim::Time (&at)[5], sim::Duration latency, sim::Duration cycle,
                  double period_s, const Torques& tau) {
    for (std::size_t level = 0; level < 4; ++level) levels[level].add(ticks[level + 1] - ticks[level], at[level + 1] - at[level]);
    ++periods;
    latency_sum += latency;
    if (latency > latency_worst) latency_worst = latency;
    if (cycle > cycle_worst) cycle_worst = cycle;
    if (latency.as_s() > period_s) ++deadline_misses;
    add_torques(&tau, sizeof tau);
    last_torques = {static_cast<double>(tau.tau1), static_cast<double>(tau.tau2)};
  }

  void add_torques(const void* bytes, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(bytes);
    for (std::size_t i = 0; i < n; ++i) {
      torque_hash ^= b[i];
      torque_hash *= 1099511628211ull;
    }
  }
};

}  // namespace t800emu::kernels
