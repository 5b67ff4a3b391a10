// The model's link throughput against the T805 datasheet's Table 8.1 (t800-timing.md §6; KB/s
// = 1000 bytes/s, buffers in on-chip RAM): 5 Mbit/s 450 one way / 670 both ways, 10 Mbit/s
// 910 / 1250, 20 Mbit/s 1740 / 2350, "both ways" being the total of the two directions.
// Throughput is the steady byte rate of a long message: one byte per period between the data
// starts of consecutive bytes, measured from the packet trace.
#include <catch2/catch.hpp>

#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "link_harness.hpp"

using namespace t800emu;
using namespace t800emu::link_test;
using Kind = PacketEvent::Kind;

namespace {

constexpr std::uint32_t n = 256;

// The mean period between consecutive data starts of the messages from `from`.
Duration period(const Link& l, Side from) {
  const auto starts = times(l, from, Kind::data_start);
  REQUIRE(starts.size() == n);
  return Duration::ps((starts.back() - starts.front()).ps() / (n - 1));
}

double kbytes_per_s(Duration per_byte) { return 1e9 / static_cast<double>(per_byte.ps()); }

Duration one_way(int mbit) {
  sim::Kernel k;
  Processor a(k, "A", Clock::mhz20()), b(k, "B", Clock::mhz20());
  Link l(k, "A.0-B.0", mbit);
  l.enable_trace();
  Channel<Bytes<n>> c("c");
  l.connect(Side::a, c);
  Time sent, received;
  Bytes<n> got{};
  launch(b, "in", [&](Process& p) { return input_once(p, c, got, received); });
  launch(a, "out", [&](Process& p) { return output_once(p, c, pattern<n>(), sent); });
  REQUIRE(k.run() == sim::Kernel::Outcome::finished);
  REQUIRE(got == pattern<n>());
  return period(l, Side::a);
}

// Returns the period of each direction while both stream at once.
std::pair<Duration, Duration> both_ways(int mbit) {
  sim::Kernel k;
  Processor a(k, "A", Clock::mhz20()), b(k, "B", Clock::mhz20());
  Link l(k, "A.0-B.0", mbit);
  l.enable_trace();
  Channel<Bytes<n>> ab("ab"), ba("ba");
  l.connect(Side::a, ab);
  l.connect(Side::b, ba);
  Time t1, t2, t3, t4;
  Bytes<n> at_a{}, at_b{};
  launch(a, "in", [&](Process& p) { return input_once(p, ba, at_a, t1); });
  launch(a, "out", [&](Process& p) { return output_once(p, ab, pattern<n>(3), t2); });
  launch(b, "in", [&](Process& p) { return input_once(p, ab, at_b, t3); });
  launch(b, "out", [&](Process& p) { return output_once(p, ba, pattern<n>(4), t4); });
  REQUIRE(k.run() == sim::Kernel::Outcome::finished);
  REQUIRE(at_b == pattern<n>(3));
  REQUIRE(at_a == pattern<n>(4));
  return {period(l, Side::a), period(l, Side::b)};
}

struct Row {
  int mbit;
  double table_uni, table_bi;  // Table 8.1, KB/s
};
constexpr Row kTable81[] = {{5, 450, 670}, {10, 910, 1250}, {20, 1740, 2350}};

}  // namespace

TEST_CASE("one way, a long message runs at 11.5 bit times a byte: 1739 KB/s at 20 Mbit/s, "
          "within 1% of Table 8.1's 1740",
          "[link][throughput]") {
  // The overlapped ack starts 5.5 bit times after a byte's start (and ends at 7.5), before the
  // wire is free (11 bit times); the next byte follows the turnaround, 6 bit times after the
  // ack's start: 11.5 bit times a byte. At 20 Mbit/s that is 575 ns a byte, 10^9 / 575 =
  // 1739.1 KB/s; at 10 Mbit/s 1150 ns, 869.6 KB/s; at 5 Mbit/s 2300 ns, 434.8 KB/s.
  for (const Row& row : kTable81) {
    CAPTURE(row.mbit);
    sim::Kernel k;
    const Link l(k, "speed", row.mbit);
    CHECK(one_way(row.mbit) == half_bits(l, 23));
  }
  const double uni20 = kbytes_per_s(one_way(20));
  CHECK(uni20 == Approx(1740.0).epsilon(0.01));
}

TEST_CASE("both ways, each direction runs at 17 bit times a byte: 2353 KB/s in all at 20 Mbit/s, "
          "within 1% of Table 8.1's 2350",
          "[link][throughput]") {
  // Each byte's ack is due 5.5 bit times after its start, but the opposite wire carries that
  // side's own data packet until 11 bit times: the ack runs from 11 to 13, and the next byte
  // follows the turnaround, 6 bit times after the ack's start: 17 bit times a byte per
  // direction (protocol test "both directions at once"). At 20 Mbit/s, 850 ns a byte, so
  // 2 * 10^9 / 850 = 2352.9 KB/s in all; at 10 Mbit/s 1176.5 KB/s; at 5 Mbit/s 588.2 KB/s.
  for (const Row& row : kTable81) {
    CAPTURE(row.mbit);
    sim::Kernel k;
    const Link l(k, "speed", row.mbit);
    const auto [ab, ba] = both_ways(row.mbit);
    CHECK(ab == half_bits(l, 34));
    CHECK(ba == half_bits(l, 34));
  }
  const auto [ab20, ba20] = both_ways(20);
  CHECK(kbytes_per_s(ab20) + kbytes_per_s(ba20) == Approx(2350.0).epsilon(0.01));
}

TEST_CASE("the model's throughput table against Table 8.1", "[link][throughput][report]") {
  std::ostringstream table;
  table << "link throughput, KB/s: model vs T805 datasheet Table 8.1\n"
        << "Mbit/s |  one way  table   diff | both ways  table   diff | per dir\n";
  for (const Row& row : kTable81) {
    const double uni = kbytes_per_s(one_way(row.mbit));
    const auto [ab, ba] = both_ways(row.mbit);
    const double bi = kbytes_per_s(ab) + kbytes_per_s(ba);
    table << fmt::format("{:>6} | {:>8.1f} {:>6.0f} {:>+5.1f}% | {:>9.1f} {:>6.0f} {:>+5.1f}% | {:>7.1f}\n", row.mbit,
                         uni, row.table_uni, 100.0 * (uni / row.table_uni - 1.0), bi, row.table_bi,
                         100.0 * (bi / row.table_bi - 1.0), bi / 2);
    // Each wire must carry 11 data + 2 ack bit times per byte: no model can beat that.
    CHECK(bi / 2 <= 1e9 / (13.0 * 1e6 / row.mbit) + 1e-6);
  }
  WARN(table.str());
  SUCCEED();
}
