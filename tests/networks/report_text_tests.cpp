// The run report's text where it depends on what the run measured: a link direction that carried
// only acknowledges says so.
#include <catch2/catch.hpp>

#include <string>

#include "emulator/report/run_summary.hpp"

using namespace t800emu::report;

namespace {
RunSummary two_levels() {
  RunSummary s;
  s.version = "test";
  s.topology = "t.top";
  s.program = "p";
  s.periods = 10;
  s.levels = {{1, 100.5, 100, 101, 100.5, std::nullopt, "timer 0"}, {2, 20, 20, 20, 20, std::nullopt, "timer 0"}};
  s.total_timer_us = 120.5;
  s.total_exact_us = 120.5;
  return s;
}
}  // namespace

TEST_CASE("a link direction that carried only acknowledges says so", "[report]") {
  RunSummary s = two_levels();
  s.links = {{"a.link0 -> b.link0", 20, 320, 0.0337}, {"b.link0 -> a.link0", 20, 0, 0.0061}, {"c.link1 -> d.link1", 20, 0, 0}};
  const std::string text = format_text(s);
  CHECK(text.find("\nlink a.link0 -> b.link0 at 20 Mbit/s: 320 bytes, busy 3.37%\n") != std::string::npos);
  CHECK(text.find("\nlink b.link0 -> a.link0 at 20 Mbit/s: 0 bytes, busy 0.61% (acknowledges only, of the bytes sent the other way)\n") !=
        std::string::npos);
  CHECK(text.find("\nlink c.link1 -> d.link1 at 20 Mbit/s: 0 bytes, busy 0.00%\n") != std::string::npos);  // unused: nothing to explain
}
