// The kernel's memory follows what is queued, not what has run: an instant of zero-time events
// (rendezvous on the zero-cost Environment) may last for a million events without the queue
// growing with them (sim/kernel.hpp, NowQueue).
#include <catch2/catch.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::occam::Channel;
using t800emu::occam::Environment;
using t800emu::sim::Kernel;
using t800emu::sim::Task;

namespace {

Task output_n(Process& p, Channel<int>& c, int n) {
  for (int i = 0; i < n; ++i) co_await c.out(p, i);
}

Task input_n(Process& p, Channel<int>& c, int n, std::int64_t& sum) {
  for (int i = 0; i < n; ++i) {
    int v = 0;
    co_await c.in(p, v);
    sum += v;
  }
}

}  // namespace

TEST_CASE("a million zero-time rendezvous among a thousand processes keep the event queue small", "[kernel][memory]") {
  constexpr int kPairs = 500, kRounds = 2000;  // 1000 processes, 10^6 rendezvous, all at time 0
  Kernel k;
  Environment env(k);
  std::vector<std::unique_ptr<Channel<int>>> channels;
  std::vector<std::int64_t> sums(kPairs, 0);
  for (int i = 0; i < kPairs; ++i) {
    auto& c = *channels.emplace_back(std::make_unique<Channel<int>>("c" + std::to_string(i)));
    Process& w = env.create("writer" + std::to_string(i), Priority::high);
    env.start(w, output_n(w, c, kRounds));
    Process& r = env.create("reader" + std::to_string(i), Priority::high);
    env.start(r, input_n(r, c, kRounds, sums[i]));
  }
  REQUIRE(k.run() == Kernel::Outcome::finished);
  CHECK(k.now() == Time{});
  std::uint64_t messages = 0;
  for (const auto& c : channels) messages += c->messages;
  CHECK(messages == 1'000'000);
  CHECK(sums.front() == std::int64_t{kRounds} * (kRounds - 1) / 2);
  CHECK(k.events_processed() >= 1'000'000);
  // At most one event per process is queued at a time, so the storage stays within a small
  // multiple of the processes, not of the million events the instant ran.
  CHECK(k.queued_capacity() <= 4 * 2 * kPairs);
}
