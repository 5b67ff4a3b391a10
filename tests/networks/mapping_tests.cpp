// Every mapping runs the same expressions in the same precision, so it must produce the single
// CPU's torques bit for bit (issue 3). The torque hash is FNV-1a over every period's torque
// bytes, so equal hashes over 200 closed-loop periods mean equal torques every period (the
// robot's path depends on them, so one wrong bit would also change every later sample). The
// plant runs with ideal timing (each period's torques applied at its sample's instant): with
// emulated timing the robot feels each mapping's own latency, so its path, and with it the
// torques, rightly differ between mappings (tests/plant).
#include <catch2/catch.hpp>

#include <string>

#include "emulator/net/topology.hpp"
#include "tests/support/shipped_session.hpp"

using namespace t800emu;

namespace {
report::RunSummary run(const std::string& file, const std::string& precision, const std::string& trig) {
  return test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + file),
                   {test::setting("periods", "200"), test::setting("precision", precision), test::setting("trig", trig),
                    test::setting("plant.timing", "ideal")});
}
}  // namespace

TEST_CASE("pipeline and farms compute the single CPU's torques, bit for bit", "[networks][torques]") {
  const auto precision = GENERATE(as<std::string>{}, "REAL32", "REAL64");
  const auto trig = GENERATE(as<std::string>{}, "once", "where-written");
  const report::RunSummary single = run("single.top", precision, trig);
  REQUIRE(single.periods == 200);
  for (const char* file : {"pipeline4.top", "farm3.top", "farm7.top", "tree7.top"}) {
    CAPTURE(file, precision, trig);
    const report::RunSummary other = run(file, precision, trig);
    CHECK(other.periods == 200);
    CHECK(other.output_hash == single.output_hash);
    CHECK(other.last_outputs == single.last_outputs);
  }
}

TEST_CASE("the two precisions give different torque bits (the identity above is not vacuous)", "[networks][torques]") {
  CHECK(run("farm3.top", "REAL32", "once").output_hash != run("farm3.top", "REAL64", "once").output_hash);
}

// The links' fast path (runs of bytes in closed form) against their packet-by-packet reference
// on whole networks: every shipped network gives the same report, to the last digit, with every
// link in the detailed mode (tests/link compares the two on random scenarios, this on the
// farms' own traffic: headers, bodies, ALTs, relays and both directions at once).
TEST_CASE("every network gives the same report with its links in the packet-by-packet mode", "[networks][links]") {
  for (const char* file : {"pipeline4.top", "farm3.top", "farm7.top", "tree7.top", "farm64.top"}) {
    CAPTURE(file);
    const net::Topology t = net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + file);
    session::HostCounters fast_counts, detailed_counts;
    const std::string a = report::format_text(test::run(t, {test::setting("periods", "50")}, &fast_counts));
    const std::string b = report::format_text(test::run(t, {test::setting("periods", "50")}, &detailed_counts, true));
    CHECK(a == b);
    CHECK(fast_counts.link_messages == detailed_counts.link_messages);
    CHECK(fast_counts.link_kernel_events < detailed_counts.link_kernel_events);
  }
}

// The same for the general Newton-Euler kernel on the 6-DOF PUMA 560, with the pipeline's six
// stages each running several levels (balanced_stages) and farms on a chain and a tree.
TEST_CASE("the PUMA 560's mappings compute the single CPU's torques, bit for bit", "[networks][torques]") {
  const auto precision = GENERATE(as<std::string>{}, "REAL32", "REAL64");
  const auto puma = [&](const char* file) {
    return test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + file),
                     {test::setting("periods", "40"), test::setting("precision", precision), test::setting("plant.timing", "ideal")});
  };
  const report::RunSummary single = puma("puma560-single.top");
  REQUIRE(single.periods == 40);
  REQUIRE(single.last_outputs.size() == 6);
  for (const char* file : {"puma560-pipeline6.top", "puma560-farm3.top", "puma560-tree15.top"}) {
    CAPTURE(file, precision);
    const report::RunSummary other = puma(file);
    CHECK(other.output_hash == single.output_hash);
    CHECK(other.last_outputs == single.last_outputs);
  }
}

// Controllers whose history is computed, not sampled: PID's integral (written in its first
// level) and the adaptive law's estimates (written in its last). The farm computes the single
// CPU's torques for both; the pipeline for PID, and it refuses the adaptive law, whose history
// would have to travel back from its last stage to its first.
TEST_CASE("controllers with a computed history: the farm and the pipeline agree with one CPU or refuse", "[networks][torques]") {
  const auto topology = [](const char* file, const char* controller) {
    net::Topology t = net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/" + file);
    std::erase_if(t.params, [](const net::ParamSpec& p) { return p.name == "trig"; });  // the closed form's option
    return std::pair{t, std::vector<program::ParameterSetting>{test::setting("periods", "60"), test::setting("controller", controller),
                                                                 test::setting("plant.timing", "ideal")}};
  };
  for (const char* controller : {"pid", "adaptive"}) {
    CAPTURE(controller);
    auto [single_t, s1] = topology("single.top", controller);
    const report::RunSummary single = test::run(single_t, s1);
    REQUIRE(single.periods == 60);
    auto [farm_t, s2] = topology("farm3.top", controller);
    const report::RunSummary farm = test::run(farm_t, s2);
    CHECK(farm.output_hash == single.output_hash);
    auto [pipe_t, s3] = topology("pipeline4.top", controller);
    if (std::string(controller) == "pid") {
      // PID has two levels: a pipeline of two.
      const net::Topology two = net::parse_topology(
          "[2] NODE stage : T800\nCONNECT stage[0][link][2] TO stage[1][link][1]\nPROGRAM pipeline\n"
          "PLACE stage[1] ON stage[0] PRIORITY high\nPLACE stage[2] ON stage[1] PRIORITY high\n",
          "pid-pipeline.top");
      CHECK(test::run(two, s3).output_hash == single.output_hash);
    } else {
      CHECK_THROWS_WITH(test::run(pipe_t, s3), Catch::Matchers::Contains("program pipeline cannot run controller adaptive: its history a_old1 := a1"));
    }
  }
}
