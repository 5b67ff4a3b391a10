#include "tools/app/progress.hpp"

#include <string>

#include <fmt/format.h>

namespace t800emu::app {

void ProgressLine::update(std::uint64_t done) {
  const Clock::time_point now = Clock::now();
  if (now - started_ < kFirstAfter || (shown_ > 0 && now - last_ < kEvery)) return;
  last_ = now;
  const double seconds = std::chrono::duration<double>(now - started_).count();
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  const std::uint64_t left = total_ > done ? total_ - done : 0;
  std::string eta = rate > 0 ? fmt::format("{:.0f} s left", static_cast<double>(left) / rate) : "time left unknown";
  const unsigned percent = total_ > 0 ? static_cast<unsigned>(100 * done / total_) : 0;
  std::string text = fmt::format("t800emu: {}/{} {} ({}%), {:.0f} {}/s, {}", done, total_, unit_, percent, rate, unit_, eta);
  const std::size_t width = text.size();
  if (text.size() < shown_) text.append(shown_ - text.size(), ' ');  // cover a longer previous line
  fmt::print(out_, "\r{}", text);
  std::fflush(out_);
  shown_ = width;
}

void ProgressLine::clear() {
  if (shown_ == 0) return;
  fmt::print(out_, "\r{}\r", std::string(shown_, ' '));
  std::fflush(out_);
  shown_ = 0;
}

}  // namespace t800emu::app
