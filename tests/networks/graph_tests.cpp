// The precedence graph found by the tool (the paper's §4.2 method) and what the mappings
// derive from it: the levels, the pipeline's hop messages, and the level table of a pipeline
// whose stages read different timers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "emulator/net/topology.hpp"
#include "emulator/program/precedence_graph.hpp"
#include "occam_kernels/programs/pipeline.hpp"
#include "tests/support/shipped_session.hpp"

using namespace t800emu;

namespace {

const std::string kTopologies = std::string(T800EMU_TOPOLOGY_DIR) + "/";

session::GraphResult graph_of(const std::string& trig) {
  return session::graph(test::shipped(), session::Scenario{net::load_topology(kTopologies + "single.top"), {test::setting("trig", trig)}});
}

// The level of each named operation, as the tool found it.
std::vector<std::vector<std::string>> level_names(const session::GraphResult& g) {
  std::vector<std::vector<std::string>> out;
  for (const auto& level : g.graph.levels) {
    auto& names = out.emplace_back();
    for (std::size_t op : level.operations) names.push_back(g.shape.operations[op].name);
  }
  return out;
}

}  // namespace

TEST_CASE("the 2-DOF controller's levels, found from reads and writes, are the paper's four (trig once)", "[networks][graph]") {
  // §4.2: level 1 (e1) (e2) (e5) (e6) (e12), level 2 (e3) (e4) (e8)-(e11), level 3 (e16)-(e19),
  // level 4 (e20) (e21). Computed once, the library calls are nodes of their own that take the
  // level of their operand q (level 1) and do not add one: (e5) uses COS q2 and stays in level 1.
  const auto g = graph_of("once");
  using V = std::vector<std::string>;
  const std::vector<V> paper = {{"e1", "e2", "COS q2", "SIN q2", "COS q1", "COS (q1+q2)", "e5", "e6", "e12"},
                                {"e3", "e4", "e8", "e9", "e10", "e11"},
                                {"e16", "e17", "e18", "e19"},
                                {"e20", "e21"}};
  CHECK(level_names(g) == paper);
  for (const auto& op : g.shape.operations) {
    CAPTURE(op.name);
    CHECK((op.kind == program::Operation::Kind::call) == (op.name.rfind("COS", 0) == 0 || op.name.rfind("SIN", 0) == 0));
  }
}

TEST_CASE("the 2-DOF controller's levels are the paper's four with the library called where written", "[networks][graph]") {
  // The calls are inside the expressions: (e5) reads q2 itself, (e11) reads q1.
  const auto g = graph_of("where-written");
  using V = std::vector<std::string>;
  CHECK(level_names(g) == std::vector<V>{{"e1", "e2", "e5", "e6", "e12"},
                                         {"e3", "e4", "e8", "e9", "e10", "e11"},
                                         {"e16", "e17", "e18", "e19"},
                                         {"e20", "e21"}});
}

TEST_CASE("the graph's cycles add up and its critical path is a chain of dependencies", "[networks][graph]") {
  const auto g = graph_of("once");
  std::uint64_t sum = 0;
  for (const auto& level : g.graph.levels) sum += level.cycles;
  CHECK(sum == g.graph.total_cycles);
  REQUIRE(g.graph.critical_path.size() >= 2);
  std::uint64_t path = 0;
  for (std::size_t i = 0; i < g.graph.critical_path.size(); ++i) {
    const std::size_t op = g.graph.critical_path[i];
    path += g.graph.cycles[op];
    CHECK(g.graph.cycles[op] > 0);
    if (i > 0) {
      const auto& deps = g.graph.depends_on[op];
      CHECK(std::find(deps.begin(), deps.end(), g.graph.critical_path[i - 1]) != deps.end());
    }
  }
  CHECK(path == g.graph.critical_path_cycles);
  CHECK(g.graph.critical_path_cycles < g.graph.total_cycles);
  // The paper's level 1 is its longest (98 of 132 us): the library calls are there.
  CHECK(g.graph.levels[0].cycles > g.graph.levels[1].cycles + g.graph.levels[2].cycles + g.graph.levels[3].cycles);
}

TEST_CASE("levels on a made-up controller: an expression after a call stays at the call's level", "[networks][graph]") {
  program::ControllerShape s;
  s.controller = "toy";
  s.variables = {"x", "c", "y", "z", "w"};
  s.sample = {0};
  using K = program::Operation::Kind;
  s.operations = {{"COS x", K::call, {0}, {1}},   // level 1 (reads an input)
                  {"y", K::expression, {1}, {2}},  // level 1 (after a call)
                  {"z", K::expression, {2}, {3}},  // level 2
                  {"w", K::expression, {0, 3}, {4}}};  // level 3
  const std::uint64_t cycles[] = {100, 10, 20, 5};
  const auto g = program::precedence_graph(s, cycles);
  CHECK(g.level_of == std::vector<int>{1, 1, 2, 3});
  CHECK(g.critical_path == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(g.critical_path_cycles == 135);
  CHECK(g.parallelism() == Approx(1.0));
}

TEST_CASE("pipeline hops carry every value a later level reads, derived from the reads and writes", "[networks][pipeline]") {
  const auto g = graph_of("once");
  std::vector<std::vector<std::size_t>> levels;
  for (const auto& level : g.graph.levels) levels.push_back(level.operations);
  const auto hops = kernels::pipeline_hops(g.shape, levels);
  REQUIRE(hops.size() == 3);
  const auto names = [&](const std::vector<std::size_t>& hop) {
    std::vector<std::string> out;
    for (std::size_t v : hop) out.push_back(g.shape.variables[v]);
    return out;
  };
  using V = std::vector<std::string>;
  // Level 2 reads the sample (e3, e4), dq1, dq2, s2, g2, c1; levels 3 and 4 read h11, h12, h21,
  // g2 and later g1. The history (q.old) stays on stage 1.
  CHECK(names(hops[0]) == V{"q1", "q2", "q1d", "q2d", "dq1d", "dq2d", "ddq1d", "ddq2d", "dq1", "dq2", "c1", "s2", "h11", "h12", "h21", "g2"});
  CHECK(names(hops[1]) == V{"dq1", "dq2", "h11", "h12", "h21", "g2", "a1", "a2", "c11", "c12v", "c21", "g1"});
  CHECK(names(hops[2]) == V{"g2", "g1", "A1", "A2", "B1", "B2"});
}

TEST_CASE("a pipeline whose stages run at different priorities reads each level with its own stage's timer", "[networks][pipeline]") {
  // Before: every level was scaled by stage[1]'s timer, so with stage[1] low, level 2 (timer 0,
  // about 19 ticks of 1 us) read as 19 ticks of 64 us.
  std::string text = "[4] NODE level : T800\nPAR i = 0 FOR 3\n  CONNECT level[i][link][2] TO level[i+1][link][1] SPEED 20\n"
                     "PROGRAM pipeline\nPLACE stage[1] ON level[0] PRIORITY low\nPLACE stage[2] ON level[1] PRIORITY high\n"
                     "PLACE stage[3] ON level[2] PRIORITY low\nPLACE stage[4] ON level[3] PRIORITY high\nPARAM periods = 50\n";
  const report::RunSummary s = test::run(net::parse_topology(text, "mixed.top"));
  REQUIRE(s.levels.size() == 4);
  CHECK(s.level_timer == "mixed");
  const std::vector<std::string> timers = {"timer 1", "timer 0", "timer 1", "timer 0"};
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i, s.levels[i].timer_us_mean, s.levels[i].exact_us_mean);
    CHECK(s.levels[i].timer == timers[i]);
    const double tick_us = timers[i] == "timer 1" ? 64 : 1;
    CHECK(std::abs(s.levels[i].timer_us_mean - s.levels[i].exact_us_mean) <= tick_us);
  }
  CHECK(report::format_text(s).find("(read with timer 1)") != std::string::npos);
}

TEST_CASE("at low priority the period is kept in timer 1 ticks, reported and judged as kept", "[networks][period]") {
  // 1000 us is 15.6 ticks of 64 us: the program waits 16, a period of 1024 us (before: the
  // header said 1000 us and deadlines were judged against it).
  const std::string base = "NODE cpu : T800\nPROGRAM single\nPLACE controller ON cpu PRIORITY low\nPARAM periods = 20\n";
  const report::RunSummary a = test::run(net::parse_topology(base + "PARAM period.us = 1000\n", "low.top"));
  CHECK(a.period_us == 1024);
  REQUIRE(a.warnings.size() == 1);
  CHECK_THAT(a.warnings[0], Catch::Contains("a period of 1024 us"));
  CHECK_THAT(report::format_text(a), Catch::Contains("20 periods of 1024 us") && Catch::Contains("warning: period.us = 1000"));
  CHECK(a.emulated_s > 20 * 1024e-6);
  // 150 us rounds to 2 ticks, 128 us: less than the controller's 140 us of work, so every
  // period misses (before: "met", judged against 150 us).
  const report::RunSummary b = test::run(net::parse_topology(base + "PARAM period.us = 150\n", "low.top"));
  CHECK(b.period_us == 128);
  CHECK(b.latency_worst_us > 128);
  CHECK(b.deadline_misses == b.periods);
  // A period the timer keeps exactly (1024 us = 16 ticks) gives no warning.
  CHECK(test::run(net::parse_topology(base + "PARAM period.us = 1024\n", "low.top")).warnings.empty());
}
