// A link to the host's link adapter (CONNECT p[link][n] TO HOST): the environment's end of it
// costs no processor time, and its bytes are timed as any link's (t800-timing.md §6).
#include <catch2/catch.hpp>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/occam/channel.hpp"

using namespace t800emu;

namespace {

using Word = occam::Channel<std::int32_t>;

sim::Task host_sends(occam::Process& p, Word& c) { co_await c.out(p, 7); }

sim::Task cpu_receives(occam::Process& p, Word& c, std::int32_t& got, sim::Time& at) {
  co_await c.in(p, got);
  at = p.now();
}

}  // namespace

TEST_CASE("a word from the host arrives over the adapter's link at link timing", "[networks][host]") {
  const auto t = net::parse_topology("NODE a : T800\nCONNECT a[link][0] TO HOST SPEED 20\nPROGRAM p\nPLACE c ON a\n", "h.top");
  net::Network net(t);
  Word sensors{"sensors"}, unused{"unused"};
  REQUIRE(net.join(sensors, "HOST", "a"));
  CHECK_FALSE(net.join(unused, "HOST", "a"));  // one channel per direction of a link
  REQUIRE(net.connections().size() == 1);
  link::Link& l = *net.connections().front().link;
  CHECK(l.name() == "a.link0 <-> HOST.link0");
  occam::Process& host = net.environment().create("host", occam::Priority::high);
  net.environment().start(host, host_sends(host, sensors));
  occam::Process& cpu = net.processor("a")->create("controller", occam::Priority::high);
  std::int32_t got = 0;
  sim::Time at;
  net.processor("a")->start(cpu, cpu_receives(cpu, sensors, got, at));
  REQUIRE(net.kernel().run() == sim::Kernel::Outcome::finished);
  CHECK(got == 7);
  CHECK(l.bytes(link::Side::b) == 4);  // the host is the far end: side b
  // Bytes start every 11.5 bit times (one way, t800-timing.md §6); the last one's 11-bit data
  // packet ends at 3 x 11.5 + 11 = 45.5 bit times = 2275 ns at 20 Mbit/s. The input then
  // resumes on the processor: at 2275 ns or later, and not a microsecond later.
  CHECK(at.since_start().ps() >= 2'275'000);
  CHECK(at.since_start().ps() < 3'275'000);
}
