// Simulated time (sim/time.hpp) and the processor clock (t800/clock.hpp): integer picoseconds,
// exact formatting, and the one rounding rule for speed grades that are not 20 MHz.
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "tests/core/helpers.hpp"

using namespace core_tests;
using t800emu::sim::format_us;
using t800emu::t800::Clock;

TEST_CASE("durations convert between units and do integer arithmetic", "[time]") {
  CHECK(Duration::ns(1) == Duration::ps(1'000));
  CHECK(Duration::us(1) == Duration::ns(1'000));
  CHECK(Duration::ms(1) == Duration::us(1'000));
  CHECK(Duration::us(3) + Duration::ns(500) == Duration::ps(3'500'000));
  CHECK(Duration::us(3) - Duration::us(5) == Duration::us(-2));
  CHECK(Duration::us(-2) < Duration{});
  CHECK(Duration::ns(250) * 4 == Duration::us(1));
  CHECK(Duration::us(10) / Duration::us(3) == 3);  // whole number of times, truncated
  CHECK(Duration::us(3).as_us() == Approx(3.0));
  CHECK(Duration::ms(1500).as_s() == Approx(1.5));

  Duration d = Duration::us(1);
  d += Duration::ns(1);
  CHECK(d.ps() == 1'001'000);
  d -= Duration::us(2);
  CHECK(d.ps() == -999'000);
  CHECK(Duration{}.ps() == 0);
  CHECK(Duration::max().ps() == std::numeric_limits<std::int64_t>::max());
}

TEST_CASE("time points differ by durations and order by their distance from the start", "[time]") {
  const Time t = Time::at(Duration::us(5));
  CHECK(t - Time::zero() == Duration::us(5));
  CHECK(t + Duration::ns(1) > t);
  CHECK(t - Duration::us(5) == Time::zero());
  CHECK((t + Duration::us(2)) - t == Duration::us(2));
  CHECK(Time::zero() - t == Duration::us(-5));
  CHECK(t.since_start() == Duration::us(5));
  CHECK(t.ps() == 5'000'000);
  CHECK(t.as_us() == Approx(5.0));
  CHECK(Time{} == Time::zero());
  CHECK(Time::max() > t);
  Time u = t;
  u += Duration::us(1);
  CHECK(u == at_us(6));
}

TEST_CASE("format_us prints microseconds with three decimals, rounding half away from zero", "[time]") {
  CHECK(format_us(Duration{}) == "0.000 us");
  CHECK(format_us(Duration::ps(12'345'678)) == "12.346 us");  // 12 345.678 ns -> 12 346 ns
  CHECK(format_us(Duration::ps(1'499)) == "0.001 us");        // 1.499 ns -> 1 ns
  CHECK(format_us(Duration::ps(1'500)) == "0.002 us");        // half a ns rounds up...
  CHECK(format_us(Duration::ps(-1'500)) == "-0.002 us");      // ...and away from zero below it
  CHECK(format_us(Duration::ps(-1'499)) == "-0.001 us");
  CHECK(format_us(Duration::ms(2)) == "2000.000 us");
  CHECK(format_us(Duration::ns(7)) == "0.007 us");
  CHECK(format_us(Duration::us(-3)) == "-3.000 us");
  // The extremes of int64 do not overflow: 9 223 372 036 854 775 807 ps -> ...776 ns.
  CHECK(format_us(Duration::max()) == "9223372036854.776 us");
  CHECK(format_us(Duration::ps(std::numeric_limits<std::int64_t>::min())) == "-9223372036854.776 us");
}

TEST_CASE("durations and times format through fmt with string format specs", "[time]") {
  CHECK(fmt::format("{}", Duration::us(3)) == "3.000 us");
  CHECK(fmt::format("{}", at_ns(1'250)) == "1.250 us");
  CHECK(fmt::format("[{:>10}]", Duration::us(3)) == "[  3.000 us]");
}

TEST_CASE("a 20 MHz cycle is exactly 50 000 ps and n cycles are n times that", "[time][clock]") {
  const Clock c = Clock::mhz20();
  CHECK(c.cycles(1) == Duration::ps(50'000));
  CHECK(c.cycles(0) == Duration{});
  CHECK(c.cycles(20) == Duration::us(1));
  CHECK(c.cycles(1'000'000) == Duration::ms(50));
  CHECK(c.grade() == "20");
  CHECK(c.half_multiple() == 8);
}

TEST_CASE("at 17.5 MHz cycles round once per conversion, so 7 cycles are exactly 400 000 ps", "[time][clock]") {
  const auto c = Clock::from_speed_grade("17.5");
  REQUIRE(c);
  // k = 7: n cycles = round(n x 400 000 / 7) ps.
  CHECK(c->cycles(7) == Duration::ps(400'000));        // exact: one 2.5 MHz period
  CHECK(c->cycles(1) == Duration::ps(57'143));         // 57 142.857 rounds to 57 143
  CHECK(c->cycles(2) == Duration::ps(114'286));        // 114 285.714 -> 114 286
  CHECK(c->cycles(7'000'000) == Duration::ms(400));    // no drift over a long burst
  // Summing per-cycle conversions would drift: 7 x 57 143 = 400 001 ps.
  CHECK(c->cycles(1) * 7 != c->cycles(7));
}

TEST_CASE("the speed grades are the PLL multiples of 2.5 MHz", "[time][clock]") {
  struct Grade {
    const char* mhz;
    unsigned k;             // MHz / 2.5
    std::int64_t ps_1000;   // 1000 cycles = round(1000 x 400 000 / k) ps
  };
  const Grade grade = GENERATE(Grade{"17.5", 7, 57'142'857},  // 57 142 857.14
                               Grade{"20", 8, 50'000'000},
                               Grade{"22.5", 9, 44'444'444},  // 44 444 444.44
                               Grade{"25", 10, 40'000'000},
                               Grade{"30", 12, 33'333'333},   // 33 333 333.33
                               Grade{"35", 14, 28'571'429});  // 28 571 428.57
  CAPTURE(grade.mhz);
  const auto c = Clock::from_speed_grade(grade.mhz);
  REQUIRE(c);
  CHECK(c->half_multiple() == grade.k);
  CHECK(c->grade() == grade.mhz);
  // k cycles at k x 2.5 MHz last one 2.5 MHz period, 400 000 ps.
  CHECK(c->cycles(grade.k) == Duration::ps(400'000));
  CHECK(c->cycles(1000) == Duration::ps(grade.ps_1000));
}

TEST_CASE("an unknown speed grade is refused", "[time][clock]") {
  CHECK_FALSE(Clock::from_speed_grade("19"));
  CHECK_FALSE(Clock::from_speed_grade(""));
  CHECK_FALSE(Clock::from_speed_grade("20.0"));
}

TEST_CASE("cycles_in counts the whole cycles in a duration, rounding a partial cycle up", "[time][clock]") {
  const Clock c = Clock::mhz20();
  CHECK(c.cycles_in(Duration{}) == 0);
  CHECK(c.cycles_in(Duration::ps(50'000)) == 1);
  CHECK(c.cycles_in(Duration::ps(50'001)) == 2);
  CHECK(c.cycles_in(Duration::ps(1)) == 1);
  CHECK(c.cycles_in(Duration::us(1)) == 20);
}

// The remainder of a burst that has not run at all is the burst itself. At 17.5 MHz,
// cycles(1) = 57 143 ps is a little more than one cycle (57 142.857 ps), so rounding
// 57 143 x 7 / 400 000 up would give 2 cycles; cycles_in inverts cycles() instead (the fewest
// cycles lasting at least d). processor.cpp uses cycles_in(burst_end - now) for the remainder
// of a preempted or timesliced burst; see scheduling_tests.cpp for the effect on a schedule.
TEST_CASE("the remainder of an unstarted burst is the whole burst at every speed grade", "[time][clock]") {
  const char* mhz = GENERATE("17.5", "20", "22.5", "25", "30", "35");
  CAPTURE(mhz);
  const auto c = Clock::from_speed_grade(mhz);
  REQUIRE(c);
  for (std::uint64_t n = 1; n <= 20; ++n) {
    CAPTURE(n);
    CHECK(c->cycles_in(c->cycles(n)) == n);
    // One picosecond more than n cycles needs a cycle more; one more than n - 1 cycles needs n.
    CHECK(c->cycles_in(c->cycles(n) + Duration::ps(1)) == n + 1);
    CHECK(c->cycles_in(c->cycles(n - 1) + Duration::ps(1)) == n);
  }
  // A long burst (10^9 cycles, 50 s at 20 MHz) is inverted exactly too.
  CHECK(c->cycles_in(c->cycles(1'000'000'000)) == 1'000'000'000);
}
