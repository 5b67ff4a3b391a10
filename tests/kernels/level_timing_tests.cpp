// The level timing regression test: the paper's case study (topologies/single.top) run through
// the session API, its timer 0 level times against the paper's measurements (§4.3, one T800-20
// with on-chip memory: 98 / 20 / 10 / 4 us, total 132 us), and the run's determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "emulator/net/topology.hpp"
#include "emulator/report/run_summary.hpp"
#include "occam_kernels/controllers/paper_reference.hpp"
#include "tests/support/shipped_session.hpp"
#include "tools/app/default_topology.hpp"

using namespace t800emu;

namespace {

// The tolerances of the regression test, stated once.
constexpr double kTotalTolerance = 0.05;  // the four levels together: within 5% of paper::total_us
constexpr double kLevelTolerance = 0.15;  // each level: within 15% of paper::level_us ...
constexpr double kLevelFloorUs = 1.0;     // ... or one timer 0 tick (1 us), whichever is larger

const std::string kSingleTop = std::string(T800EMU_TOPOLOGY_DIR) + "/single.top";

report::RunSummary run_single() { return test::run(net::load_topology(kSingleTop)); }

double level_allowance_us(double paper_us) { return std::max(kLevelTolerance * paper_us, kLevelFloorUs); }

}  // namespace

TEST_CASE("single.top: the four levels total within 5% of the paper's 132 us", "[kernels][timing]") {
  const report::RunSummary s = run_single();
  REQUIRE(s.levels.size() == 4);
  INFO("emulated total " << s.total_timer_us << " us (timer 0 mean), paper " << kernels::paper::total_us << " us");
  CHECK(std::abs(s.total_timer_us - kernels::paper::total_us) <= kTotalTolerance * kernels::paper::total_us);
}

TEST_CASE("single.top: each level within max(15%, 1 tick) of the paper", "[kernels][timing]") {
  const report::RunSummary s = run_single();
  REQUIRE(s.levels.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const double paper = kernels::paper::level_us[i];
    const report::LevelSummary& l = s.levels[i];
    INFO("level " << l.level << ": emulated " << l.timer_us_mean << " us (timer 0 mean; exact " << l.exact_us_mean
                  << " us), paper " << paper << " us, allowed +-" << level_allowance_us(paper) << " us");
    CHECK(l.level == static_cast<int>(i) + 1);
    REQUIRE(l.reference_us.has_value());
    CHECK(*l.reference_us == paper);
    CHECK(std::abs(l.timer_us_mean - paper) <= level_allowance_us(paper));
  }
}

TEST_CASE("single.top: the run is the paper's set-up and meets its deadline", "[kernels][timing]") {
  const report::RunSummary s = run_single();
  CHECK(s.periods == 1000);
  CHECK(s.period_us == 1000.0);
  CHECK(s.description == "REAL32, trig once, parameters as VAL");
  CHECK(s.deadline_misses == 0);
  REQUIRE(s.processors.size() == 1);
  CHECK(s.processors[0].type == "T800-20");
  REQUIRE(s.reference_total_us.has_value());
  CHECK(*s.reference_total_us == kernels::paper::total_us);
}

TEST_CASE("single.top: two runs give byte-identical text and JSON reports", "[kernels][determinism]") {
  const report::RunSummary a = run_single(), b = run_single();
  CHECK(report::format_text(a) == report::format_text(b));
  CHECK(report::format_json(a) == report::format_json(b));
  CHECK(a.output_hash == b.output_hash);
}

TEST_CASE("the embedded default topology is topologies/single.top", "[kernels][timing]") {
  std::ifstream in(kSingleTop, std::ios::binary);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(std::string(app::default_topology_text()) == text.str());
}
