// The run report's text where it depends on what the run measured: the reference column only
// when there is a reference figure, and a link direction that carried only acknowledges says so.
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

TEST_CASE("a report without reference figures has no paper or difference column", "[report]") {
  const std::string text = format_text(two_levels());
  CHECK(text.find("\nlevel   timer 0 (mean)   ticks     exact\n") != std::string::npos);
  CHECK(text.find("\n1          100.500 us   100..101   100.500 us\n") != std::string::npos);
  CHECK(text.find("\ntotal      120.500 us              120.500 us\n") != std::string::npos);
  CHECK(text.find("paper") == std::string::npos);
  CHECK(text.find("difference") == std::string::npos);
}

TEST_CASE("a report with reference figures shows them and the difference", "[report]") {
  RunSummary s = two_levels();
  s.levels[0].reference_us = 98;  // level 2 has none: its cells stay blank
  s.reference_total_us = 132;
  const std::string text = format_text(s);
  CHECK(text.find("\nlevel   timer 0 (mean)   ticks     exact        paper    difference (timer 0 - paper)\n") != std::string::npos);
  // 100.5 - 98 = +2.5 us, 2.5 / 98 = +2.6%; 120.5 - 132 = -11.5 us, -11.5 / 132 = -8.7%
  CHECK(text.find("\n1          100.500 us   100..101   100.500 us   98 us   +2.5 us (+2.6%)\n") != std::string::npos);
  CHECK(text.find("\ntotal      120.500 us              120.500 us  132 us   -11.5 us (-8.7%)\n") != std::string::npos);
}

TEST_CASE("a link direction that carried only acknowledges says so", "[report]") {
  RunSummary s = two_levels();
  s.links = {{"a.link0 -> b.link0", 20, 320, 0.0337}, {"b.link0 -> a.link0", 20, 0, 0.0061}, {"c.link1 -> d.link1", 20, 0, 0}};
  const std::string text = format_text(s);
  CHECK(text.find("\nlink a.link0 -> b.link0 at 20 Mbit/s: 320 bytes, busy 3.37%\n") != std::string::npos);
  CHECK(text.find("\nlink b.link0 -> a.link0 at 20 Mbit/s: 0 bytes, busy 0.61% (acknowledges only, of the bytes sent the other way)\n") !=
        std::string::npos);
  CHECK(text.find("\nlink c.link1 -> d.link1 at 20 Mbit/s: 0 bytes, busy 0.00%\n") != std::string::npos);  // unused: nothing to explain
}
