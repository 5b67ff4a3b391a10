// A link to the host's link adapter (CONNECT p[link][n] TO HOST): the environment's end of it
// costs no processor time, and its bytes are timed as any link's (t800-timing.md §6).
#include <catch2/catch.hpp>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/occam/channel.hpp"
#include "tests/support/shipped_session.hpp"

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

namespace {

report::RunSummary shipped_run(const std::string& name) {
  return test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + name), {test::setting("periods", "20")});
}

const report::LinkSummary& link_named(const report::RunSummary& s, const std::string& name) {
  for (const auto& l : s.links) {
    if (l.name == name) return l;
  }
  FAIL("no link " << name);
  throw;
}

}  // namespace

TEST_CASE("the host link variants: samples and torques cross as link bytes, and the latency grows by their wire time",
          "[networks][host]") {
  // The paper's controller, REAL32: a sample of 8 values is 32 bytes, the torques 8 bytes.
  const auto plain = shipped_run("single.top");
  const auto host = shipped_run("single-host.top");
  CHECK(link_named(host, "HOST.link0 -> cpu.link0").bytes == 20 * 32);
  CHECK(link_named(host, "cpu.link0 -> HOST.link0").bytes == 20 * 8);
  // By hand, in bit times at 20 Mbit/s (50 ns), t800-timing.md §6: the sample's last byte has
  // fully arrived 31 x 11.5 + 11 = 367.5 after its first starts (18.375 us); the torques' output
  // ends at the ack of their last byte, 7 x 11.5 + 5.5 + 2 = 88 after the first starts (4.4 us).
  // The link's in and out skip the soft channel's 2w-cycle copy: 2 x 8 + 2 x 2 = 20 cycles
  // (1.0 us) less. So 21.775 us more, less what of the sample's bytes went before the
  // controller's input began (its wake-up from the timer, under a microsecond).
  const double added = host.latency_worst_us - plain.latency_worst_us;
  CHECK(added <= 21.775 + 1e-9);
  CHECK(added >= 20.775);
  // The farm's master and the pipeline's ends take the same path.
  CHECK(shipped_run("farm3-host.top").latency_worst_us - shipped_run("farm3.top").latency_worst_us == Approx(added));
  CHECK(shipped_run("pipeline4-host.top").latency_worst_us - shipped_run("pipeline4.top").latency_worst_us == Approx(added));
}

TEST_CASE("with ideal plant timing the host link moves only the torques' timing, not their values", "[networks][host]") {
  const auto ideal = [](const std::string& name) {
    return test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + name),
                     {test::setting("periods", "20"), test::setting("plant.timing", "ideal")});
  };
  CHECK(ideal("single-host.top").output_hash == ideal("single.top").output_hash);
}

TEST_CASE("a host link on only one end of a pipeline is refused at the node without one", "[networks][host]") {
  const std::string text =
      "[2] NODE level : T800 SPEED 20\nCONNECT level[0][link][2] TO level[1][link][1] SPEED 20\n"
      "CONNECT level[0][link][0] TO HOST SPEED 20\nPROGRAM pipeline\nPAR i = 0 FOR 2\n  PLACE stage[i+1] ON level[i] PRIORITY high\n";
  try {
    (void)test::run(net::parse_topology(text, "p.top"), {test::setting("periods", "2")});
    FAIL("a pipeline whose torques have no way to the host ran");
  } catch (const net::TopologyError& e) {
    CHECK_THAT(e.what(), Catch::Contains("p.top:1:") && Catch::Contains("the torques travel over the host link, and node level[1] has none"));
  }
}
