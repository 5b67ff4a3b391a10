// t800emu compare: the speedup column and the conclusion, on runs whose numbers are given.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "emulator/report/comparison.hpp"

using namespace t800emu::report;

namespace {
RunSummary run(const char* topology, double latency_us, std::uint64_t misses) {
  RunSummary s;
  s.topology = topology;
  s.latency_worst_us = latency_us;
  s.periods = 100;
  s.deadline_misses = misses;
  return s;
}
}  // namespace

TEST_CASE("speedup is the first run's worst latency over each run's", "[networks][compare]") {
  const auto c = compare({run("topologies/a.top", 150, 0), run("b.top", 300, 0), run("c.top", 75, 0)});
  REQUIRE(c.size() == 3);
  CHECK(c[0].speedup == 1.0);
  CHECK(c[1].speedup == 0.5);
  CHECK(c[2].speedup == 2.0);
  CHECK(conclusion(c) == "all meet their deadline; fastest is c.top (75.0 us worst latency), 2.00x faster than a.top (150.0 us)");
}

TEST_CASE("the conclusion names who meets and who misses the deadline", "[networks][compare]") {
  const auto c = compare({run("single.top", 140, 0), run("farm7.top", 1150, 100), run("tree7.top", 1100, 3)});
  CHECK(conclusion(c) ==
        "single.top meets the deadline, farm7.top and tree7.top miss it; fastest is single.top (140.0 us worst latency), "
        "7.86x faster than tree7.top (1100.0 us)");
  const auto none = compare({run("x.top", 2000, 1), run("y.top", 3000, 1)});
  CHECK_THAT(conclusion(none), Catch::StartsWith("none meets its deadline; fastest is x.top"));
}

TEST_CASE("compare JSON: one object per topology with the fields issue 3 names", "[networks][compare]") {
  const auto j = nlohmann::json::parse(format_comparison_json(compare({run("a.top", 100, 0), run("b.top", 400, 2)})));
  REQUIRE(j["topologies"].size() == 2);
  for (const char* key : {"topology", "processors", "latency_us", "speedup", "deadline_misses"}) {
    CAPTURE(key);
    CHECK(j["topologies"][0].contains(key));
  }
  CHECK(j["topologies"][1]["speedup"] == 0.25);
  CHECK(j["topologies"][1]["deadline_misses"] == 2);
  CHECK(j["conclusion"].get<std::string>().find("fastest is a.top") != std::string::npos);
}
