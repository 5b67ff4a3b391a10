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

namespace {
// Where each column of the table's header and rows begins: the offsets of "program" and of the
// latency in the line, found by what they hold, not by the formatter's widths.
std::vector<std::string> table_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    const auto end = text.find('\n', at);
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return {lines.begin() + 2, lines.begin() + 2 + 1 + 3};  // the header and the three rows
}
}  // namespace

TEST_CASE("the compare table keeps its columns aligned when a file name is longer than the column", "[networks][compare]") {
  auto a = run("topologies/a-single-cpu-topology-with-a-long-name.top", 150, 0);
  auto b = run("b.top", 300, 0);
  auto c = run("c.top", 75, 0);
  a.program = "single";
  b.program = "pipeline";
  c.program = "farm";
  const auto lines = table_lines(format_comparison_text(compare({a, b, c})));
  const auto program_at = lines[0].find("program");
  REQUIRE(program_at != std::string::npos);
  // The long name, two spaces, then the program column (the header's "program" at the same offset).
  CHECK(program_at == std::string("a-single-cpu-topology-with-a-long-name.top").size() + 2);
  CHECK(lines[1].substr(program_at - 2, 8) == "  single");
  CHECK(lines[2].substr(program_at - 2, 10) == "  pipeline");
  CHECK(lines[3].substr(program_at - 2, 6) == "  farm");
  // Every row is as long as the header: the right-aligned columns end where theirs do.
  for (std::size_t i = 1; i < lines.size(); ++i) {
    CAPTURE(lines[i]);
    CHECK(lines[i].size() == lines[0].size());
  }
}

TEST_CASE("the compare table of short names keeps its usual layout", "[networks][compare]") {
  auto a = run("single.top", 140.45, 0);
  a.program = "single";
  const auto text = format_comparison_text(compare({a, run("farm7.top", 1160.775, 1000)}));
  // 15 characters of name, two spaces; 8 of program, two spaces (the table of README.md)
  CHECK(text.find("\ntopology         program    cpus  latency (us)") != std::string::npos);
  CHECK(text.find("\nsingle.top       single        0       140.450") != std::string::npos);
}

TEST_CASE("equal worst latencies are a tie, not a speedup of 1.00x", "[networks][compare]") {
  const auto two = compare({run("farm7.top", 1160.775, 100), run("farm64.top", 1160.775, 100)});
  CHECK(conclusion(two) == "none meets its deadline; fastest is a tie between farm7.top and farm64.top (1160.8 us worst latency)");
  const auto three = compare({run("x.top", 200, 0), run("y.top", 100, 0), run("z.top", 100, 0)});
  CHECK(conclusion(three) ==
        "all meet their deadline; fastest is a tie between y.top and z.top (100.0 us worst latency), 2.00x faster than x.top (200.0 us)");
}
