// The latency distribution behind the report's percentiles and jitter: nearest-rank
// percentiles, exact while the distinct latencies fit, and bounded memory when they do not.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "emulator/program/latency_distribution.hpp"

using t800emu::program::LatencyDistribution;
using t800emu::sim::Duration;

TEST_CASE("latency percentiles are nearest-rank: of 1..100 ps, p50 is 50 ps and p99 is 99 ps", "[latency]") {
  LatencyDistribution d;
  for (int i = 100; i >= 1; --i) d.add(Duration::ps(i));  // order does not matter
  CHECK(d.count() == 100);
  CHECK(d.percentile(50).ps() == 50);
  CHECK(d.percentile(99).ps() == 99);
  CHECK(d.percentile(100).ps() == 100);
  CHECK(d.percentile(0).ps() == 1);
  CHECK(d.min().ps() == 1);
  CHECK(d.max().ps() == 100);
  CHECK(d.jitter().ps() == 99);
  CHECK(d.resolution_ps() == 1);
}

TEST_CASE("one late period in a hundred moves p99 not, and the maximum and jitter do", "[latency]") {
  LatencyDistribution d;
  for (int i = 0; i < 99; ++i) d.add(Duration::us(140));
  d.add(Duration::us(900));
  CHECK(d.percentile(50) == Duration::us(140));
  CHECK(d.percentile(99) == Duration::us(140));
  CHECK(d.max() == Duration::us(900));
  CHECK(d.jitter() == Duration::us(760));
  d.add(Duration::us(900));  // two in 101: rank ceil(0.99 x 101) = 100 is now a late one
  CHECK(d.percentile(99) == Duration::us(900));
}

TEST_CASE("a run with one latency keeps one bucket however long", "[latency]") {
  LatencyDistribution d;
  for (int i = 0; i < 1'000'000; ++i) d.add(Duration::ps(140'450'000));
  CHECK(d.buckets() == 1);
  CHECK(d.percentile(50).ps() == 140'450'000);
  CHECK(d.jitter().ps() == 0);
}

TEST_CASE("more distinct latencies than the buckets: bounded, and percentiles are upper bounds within the resolution",
          "[latency]") {
  LatencyDistribution d;
  std::vector<std::int64_t> all;
  std::uint64_t x = 12345;
  for (int i = 0; i < 200'000; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;  // a fixed LCG: the same values every run
    const auto ps = static_cast<std::int64_t>(100'000'000 + (x >> 33) % 50'000'000);
    all.push_back(ps);
    d.add(Duration::ps(ps));
  }
  CHECK(d.buckets() <= LatencyDistribution::kMaxBuckets);
  CHECK(d.resolution_ps() > 1);
  std::sort(all.begin(), all.end());
  CHECK(d.min().ps() == all.front());
  CHECK(d.max().ps() == all.back());
  for (unsigned p : {1u, 50u, 90u, 99u}) {
    CAPTURE(p);
    const std::int64_t exact = all[(p * all.size() + 99) / 100 - 1];
    CHECK(d.percentile(p).ps() >= exact);
    CHECK(d.percentile(p).ps() < exact + d.resolution_ps());
  }
}
