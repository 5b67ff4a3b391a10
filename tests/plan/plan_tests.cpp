// The planning level's sweep model: case expansion (counts, order and values worked out by hand),
// the random draws against an independent SplitMix64, the cost and the ranking on hand-made
// results, and a small real sweep whose order follows from the T800's clock.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/plan/case_run.hpp"
#include "emulator/plan/case_set.hpp"
#include "emulator/plan/ranking.hpp"
#include "emulator/plan/sweep_file.hpp"
#include "occam_kernels/programs/shipped.hpp"

using namespace t800emu;

namespace {

plan::Sweep sweep_of(const std::string& text) { return plan::parse_sweep(text, "test.toml", ""); }

std::vector<std::string> values_of(const plan::Sweep& s, const std::string& name) {
  for (const auto& a : s.families.at(0).axes) {
    if (a.name == name) return a.values;
  }
  FAIL("no axis " << name);
  return {};
}

std::string value_in(const plan::Case& c, const std::string& name) {
  for (const auto& s : c.settings) {
    if (s.name == name) return s.value;
  }
  return "(none)";
}

// SplitMix64 as Vigna published it (prng.di.unimi.it/splitmix64.c), written out again here.
std::uint64_t reference_splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

TEST_CASE("a grid by step holds from, each step, and to") {
  const auto s = sweep_of("topologies = ['a.top']\n[param]\nkp = { from = 10, to = 50, step = 10 }\n"
                          "kv = { from = 0, to = 0.3, step = 0.1 }\nki = { from = 1, to = 2, step = 0.4 }\n");
  CHECK(values_of(s, "kp") == std::vector<std::string>{"10", "20", "30", "40", "50"});
  // 3 * 0.1 is 0.30000000000000004 in doubles: the grid reads 0.3 (12 significant digits)
  CHECK(values_of(s, "kv") == std::vector<std::string>{"0", "0.1", "0.2", "0.3"});
  CHECK(values_of(s, "ki") == std::vector<std::string>{"1", "1.4", "1.8"});  // 2.2 is past `to`
}

TEST_CASE("a grid by count spaces its values evenly, linearly or by ratio") {
  const auto s = sweep_of("topologies = ['a.top']\n[param]\nkp = { from = 0, to = 1, count = 3 }\n"
                          "kv = { from = 1, to = 100, count = 5, scale = 'log' }\nki = { from = 7, to = 9, count = 1 }\n");
  CHECK(values_of(s, "kp") == std::vector<std::string>{"0", "0.5", "1"});
  // 10^0.5 = 3.16227766016838..., 10^1.5 = 31.6227766016838..., to 12 significant digits
  CHECK(values_of(s, "kv") == std::vector<std::string>{"1", "3.16227766017", "10", "31.6227766017", "100"});
  CHECK(values_of(s, "ki") == std::vector<std::string>{"7"});
}

TEST_CASE("cases run through topologies, then the list axes with the last fastest") {
  const auto s = sweep_of("topologies = ['a.top', 'b.top']\n[param]\nx = ['p', 'q']\ny = { from = 1, to = 3, step = 1 }\nz = 5\n");
  REQUIRE(plan::case_count(s) == 12);  // 2 topologies * 2 * 3 * 1
  const auto cases = plan::expand(s);
  REQUIRE(cases.size() == 12);
  // index = topology * 6 + x * 3 + y
  CHECK(cases[4].topology == 0);
  CHECK(value_in(cases[4], "x") == "q");
  CHECK(value_in(cases[4], "y") == "2");
  CHECK(cases[11].topology == 1);
  CHECK(value_in(cases[11], "x") == "q");
  CHECK(value_in(cases[11], "y") == "3");
  CHECK(value_in(cases[6], "x") == "p");
  CHECK(value_in(cases[6], "y") == "1");
  for (const auto& c : cases) CHECK(value_in(c, "z") == "5");
  for (std::size_t i = 0; i < cases.size(); ++i) CHECK(cases[i].index == i);
}

TEST_CASE("speeds multiply the cases, processor speed slower than link speed") {
  const auto s = sweep_of("topologies = ['a.top']\ncpu_speeds = [20, 25, 17.5]\nlink_speeds = [10, 20]\n[param]\nx = ['p', 'q']\n");
  const auto cases = plan::expand(s);
  REQUIRE(cases.size() == 12);  // 3 * 2 * 2
  CHECK(cases[0].cpu_speed->value == "20");
  CHECK(cases[3].cpu_speed->value == "20");
  CHECK(cases[3].link_speed->value == "20");
  CHECK(value_in(cases[3], "x") == "q");
  CHECK(cases[4].cpu_speed->value == "25");
  CHECK(cases[8].cpu_speed->value == "17.5");
  CHECK(cases[9].link_speed->value == "10");
}

TEST_CASE("families add their cases, and a family's PARAM replaces the sweep's") {
  const auto s = sweep_of(
      "topologies = ['a.top']\n[param]\nx = ['p', 'q']\nperiods = 7\n"
      "[[family]]\nname = 'one'\n[family.param]\ny = [1, 2, 3]\n"
      "[[family]]\nname = 'two'\nsamples = 4\n[family.param]\nx = 'r'\nz = { uniform = [0, 1] }\n");
  REQUIRE(plan::case_count(s) == 6 + 4);  // one: 2 x * 3 y; two: 1 x * 4 samples
  const auto cases = plan::expand(s);
  CHECK(cases[5].family == 0);
  CHECK(value_in(cases[5], "x") == "q");
  CHECK(value_in(cases[5], "y") == "3");
  CHECK(value_in(cases[5], "periods") == "7");
  for (std::size_t i = 6; i < 10; ++i) {
    CHECK(cases[i].family == 1);
    CHECK(value_in(cases[i], "x") == "r");
    CHECK(value_in(cases[i], "y") == "(none)");
    CHECK(value_in(cases[i], "periods") == "7");
  }
  CHECK(value_in(cases[6], "z") != value_in(cases[7], "z"));  // each sample its own draw
}

TEST_CASE("a random value is drawn from the seed, the case and the axis alone") {
  std::uint64_t x = 0;
  REQUIRE(reference_splitmix(x) == 0xe220a8397b1dcdafull);  // the published first output from state 0
  plan::Axis axis;
  axis.kind = plan::Axis::Kind::uniform;
  axis.low = 10;
  axis.high = 50;
  // The draw as docs/planning.md states it: state = seed; state = next(state) ^ case;
  // state = next(state) ^ axis; u = next(state) >> 11, over 2^53.
  const auto expected = [](std::uint64_t seed, std::uint64_t index, std::uint64_t position, double lo, double hi) {
    std::uint64_t st = seed;
    st = reference_splitmix(st) ^ index;
    st = reference_splitmix(st) ^ position;
    const double u = static_cast<double>(reference_splitmix(st) >> 11) / 9007199254740992.0;
    return lo + u * (hi - lo);
  };
  CHECK(plan::draw(axis, 42, 7, 3) == expected(42, 7, 3, 10, 50));
  CHECK(plan::draw(axis, 42, 7, 3) == plan::draw(axis, 42, 7, 3));
  CHECK(plan::draw(axis, 43, 7, 3) != plan::draw(axis, 42, 7, 3));
  // Over 20 000 cases the mean is within 1% of the range of the middle: the standard error is
  // 40 / sqrt(12 * 20000) = 0.08, 1% of 40 is 0.4 (5 standard errors).
  double sum = 0, log_sum = 0;
  plan::Axis log_axis = axis;
  log_axis.kind = plan::Axis::Kind::log_uniform;
  log_axis.low = 1;
  log_axis.high = 1000;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    const double v = plan::draw(axis, 1, i, 0);
    REQUIRE(v >= 10);
    REQUIRE(v < 50);
    sum += v;
    const double w = plan::draw(log_axis, 1, i, 0);
    REQUIRE(w >= 1);
    REQUIRE(w <= 1000);
    log_sum += std::log10(w);
  }
  CHECK(std::abs(sum / 20000 - 30) < 0.4);
  // log10 of a log-uniform draw on [1, 1000] is uniform on [0, 3]: mean 1.5, standard error
  // 3 / sqrt(12 * 20000) = 0.006; within 0.03
  CHECK(std::abs(log_sum / 20000 - 1.5) < 0.03);
}

TEST_CASE("cases rank by cost, failed and cost-less cases last, ties in case order") {
  plan::Cost cost;
  cost.weights = {{"err", 1.0, {}}};
  cost.deadline_penalty = 1000;
  const auto ok = [](double err, double share) {
    plan::CaseResult r;
    r.ok = true;
    r.figures = {{"deadline_miss_share", share}, {"err", err}};
    return r;
  };
  plan::CaseResult no_err;
  no_err.ok = true;
  no_err.figures = {{"deadline_miss_share", 0}};
  const std::vector<plan::CaseResult> results = {ok(0.02, 0), ok(0.01, 0.001), plan::failed("deadlock\nblocked: x"), ok(0.015, 0),
                                                 ok(0.015, 0), no_err};
  std::vector<plan::CaseCost> costs;
  for (const auto& r : results) costs.push_back(plan::cost_of(cost, r));
  CHECK(*costs[0].value == Approx(0.02).epsilon(1e-12));
  CHECK(*costs[1].value == Approx(0.01 + 1000 * 0.001).epsilon(1e-12));  // 1.01
  CHECK_FALSE(costs[2].value.has_value());
  CHECK(results[2].failure == "deadlock");  // one line
  CHECK(costs[5].missing == "err");
  CHECK(plan::rank(costs) == std::vector<std::uint64_t>{3, 4, 0, 1, 2, 5});
}

TEST_CASE("a faster processor ranks first by latency and a missed deadline ranks last") {
  // Latency weighted 0.001 per us; a 300 us period at 20 MHz misses every deadline (the
  // controller takes about 380 us), at 30 MHz it fits (the same cycles, 2/3 of the time).
  const auto s = plan::parse_sweep("topologies = ['single-cpu.top']\ncpu_speeds = [20, 30]\n[param]\n"
                                   "controller = 'computed-torque'\nperiods = 50\n'period.us' = [1000, 300]\n"
                                   "[cost.weights]\nlatency_worst_us = 0.001\n",
                                   "test.toml", T800EMU_PLAN_EXAMPLES_DIR);
  const auto topologies = plan::load_topologies(s);
  const auto cases = plan::expand(s);
  REQUIRE(cases.size() == 4);  // (20, 1000), (20, 300), (30, 1000), (30, 300)
  session::Registry registry;
  kernels::register_shipped(registry);
  std::vector<plan::CaseResult> results;
  std::vector<plan::CaseCost> costs;
  for (const auto& c : cases) {
    results.push_back(*plan::run_case(registry, topologies, c));
    REQUIRE(results.back().ok);
    costs.push_back(plan::cost_of(s.cost, results.back()));
  }
  const double l20 = *results[0].find("latency_worst_us"), l30 = *results[2].find("latency_worst_us");
  CHECK(l20 > 300);
  CHECK(l30 < 300);
  CHECK(l30 == Approx(l20 * 20 / 30).epsilon(0.01));  // cycles at 2/3 the time; 1% for the timer and rounding
  CHECK(*results[1].find("deadline_misses") == 50);
  CHECK(*results[3].find("deadline_misses") == 0);
  CHECK(*costs[1].value == Approx(0.001 * *results[1].find("latency_worst_us") + 1000).epsilon(1e-9));
  CHECK(plan::rank(costs) == std::vector<std::uint64_t>{2, 3, 0, 1});  // 30 MHz tie kept in case order
}

TEST_CASE("bad sweep text is refused at its line and column") {
  const auto error_of = [](const std::string& text) {
    try {
      (void)sweep_of(text);
    } catch (const net::TopologyError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK(error_of("topologies = ['a.top']\nsamples = 0\n") == "test.toml:2:11: error: samples 0 is out of range (expected 1 .. 1000000)");
  CHECK(error_of("topologies = ['a.top']\n[param]\nkp = [1, [2]]\n") ==
        "test.toml:3:10: error: each value of 'kp' is a string or a number, found an array");
  CHECK(error_of("topologies = ['a.top']\n[param]\nkp = { from = 1, to = 2 }\n") ==
        "test.toml:3:6: error: the grid of 'kp' needs either step or count");
  CHECK(error_of("topologies = ['a.top']\nlink_speeds = [15]\n") ==
        "test.toml:2:16: error: link_speeds 15 Mbit/s is not supported (expected 5, 10, 20)");
  CHECK(error_of("[param]\nkp = 1\n") == "test.toml:1:1: error: the sweep names no topologies (topologies = [\"single.top\"])");
  CHECK(error_of("topologies = ['a.top']\n[param]\nkp = { uniform = [5, 5] }\nsamples = 2\n").find("test.toml:3:18: error: uniform of 'kp' is empty") == 0);
}
