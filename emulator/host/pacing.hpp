#pragma once
// How emulated time is paced against the host's clock across the host link (issue 14):
// `lockstep` runs as fast as the plant answers; `realtime` holds each period's request until the
// host's steady clock reaches the emulated instant of its sampling, and records how late each
// request went out (the lag) and the periods that went out more than a period late (overruns).
#include <array>
#include <chrono>
#include <cstdint>
#include <string>

namespace t800emu::host {

enum class Pacing { lockstep, realtime };
Pacing pacing_from(const std::string& name);  // "lockstep" | "realtime"; std::invalid_argument else

class Pacer {
 public:
  Pacer(Pacing pacing, std::int64_t period_ps);
  // Waits, in realtime pacing, until the host clock reaches emulated instant t (ps from the
  // first call's instant, which starts the clock); records the lag if it is already past.
  void wait_for(std::int64_t t_ps);

  Pacing pacing() const { return pacing_; }
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t requests() const { return requests_; }
  // The lag not exceeded by a share p (0 < p ≤ 1) of the requests, in whole µs (a histogram
  // of 1 µs bins, so memory stays flat however long the run); lags of 10 ms or more count as 10 ms.
  std::uint32_t lag_us(double p) const;
  std::uint32_t worst_lag_us() const { return worst_us_; }

 private:
  Pacing pacing_;
  std::int64_t period_ps_;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  static constexpr std::uint32_t kBins = 10'000;
  std::array<std::uint64_t, kBins + 1> lag_bins_{};
  std::uint64_t requests_ = 0;
  std::uint32_t worst_us_ = 0;
  std::uint64_t overruns_ = 0;
};

}  // namespace t800emu::host
