#pragma once
// The progress line of a long run on a terminal: "t800emu: 41230/100000 periods (41%), 9120
// periods/s, 6 s left", rewritten in place at most four times a second, shown only once a run
// has taken a second (short runs print nothing) and cleared at the end. The caller decides
// whether stderr is a terminal; wall-clock time never reaches the report.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>

namespace t800emu::app {

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;
  // `unit` names what is counted: "periods" for a run, "cases" for a sweep.
  ProgressLine(std::FILE* out, std::uint64_t total, std::string unit = "periods")
      : out_(out), total_(total), unit_(std::move(unit)), started_(Clock::now()) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { clear(); }

  void update(std::uint64_t done);
  void clear();

  static constexpr std::chrono::milliseconds kFirstAfter{1000}, kEvery{250};

 private:
  std::FILE* out_;
  std::uint64_t total_;
  std::string unit_;
  Clock::time_point started_, last_{};
  std::size_t shown_ = 0;  // characters on the line now
};

}  // namespace t800emu::app
