#pragma once
// The latencies of a run, kept as a map from latency (ps) to how many periods had it, so that
// percentiles are exact and memory stays bounded however long the run (docs/results.md, "What
// the report's quantities are"). A deterministic run has few distinct latencies; should one
// have more than kMaxBuckets, neighbouring values are merged into buckets of twice the width
// (1, 2, 4, ... ps) until they fit, and a percentile is then known to within a bucket: the
// reported value is the bucket's upper end (an upper bound, as a deadline analysis wants),
// never beyond the exact maximum. Min and max stay exact.
#include <algorithm>
#include <cstdint>
#include <map>

#include "emulator/sim/time.hpp"

namespace t800emu::program {

class LatencyDistribution {
 public:
  static constexpr std::size_t kMaxBuckets = 4096;

  void add(sim::Duration latency) {
    const std::int64_t ps = latency.ps();
    if (count_ == 0 || ps < min_ps_) min_ps_ = ps;
    if (count_ == 0 || ps > max_ps_) max_ps_ = ps;
    ++count_;
    ++buckets_[floor_to_width(ps)];
    while (buckets_.size() > kMaxBuckets) coarsen();
  }

  std::uint64_t count() const { return count_; }
  sim::Duration min() const { return sim::Duration::ps(min_ps_); }
  sim::Duration max() const { return sim::Duration::ps(max_ps_); }
  // Peak to peak: the spread of the latency over the run.
  sim::Duration jitter() const { return sim::Duration::ps(max_ps_ - min_ps_); }
  // 1 while every latency is kept exactly; else the bucket width percentiles are known to.
  std::int64_t resolution_ps() const { return width_ps_; }
  std::size_t buckets() const { return buckets_.size(); }

  // The nearest-rank percentile: the smallest latency that at least `percent` % of the periods
  // do not exceed (rank ceil(percent/100 x count)); p100 is the maximum. Zero when empty.
  sim::Duration percentile(unsigned percent) const {
    if (count_ == 0) return sim::Duration{};
    std::uint64_t rank = (static_cast<std::uint64_t>(percent) * count_ + 99) / 100;
    rank = std::clamp<std::uint64_t>(rank, 1, count_);
    std::uint64_t seen = 0;
    for (const auto& [ps, n] : buckets_) {
      seen += n;
      if (seen >= rank) {
        const std::int64_t top = std::min(ps + width_ps_ - 1, max_ps_);
        return sim::Duration::ps(std::max(top, min_ps_));
      }
    }
    return max();
  }

 private:
  std::int64_t floor_to_width(std::int64_t ps) const { return ps - ps % width_ps_; }  // latencies are >= 0
  void coarsen() {
    width_ps_ *= 2;
    std::map<std::int64_t, std::uint64_t> merged;
    for (const auto& [ps, n] : buckets_) merged[floor_to_width(ps)] += n;
    buckets_.swap(merged);
  }

  std::map<std::int64_t, std::uint64_t> buckets_;  // bucket start (ps) -> periods
  std::int64_t width_ps_ = 1;
  std::int64_t min_ps_ = 0, max_ps_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace t800emu::program
