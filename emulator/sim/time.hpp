#pragma once
// Simulated time: int64 picoseconds in strong types (architecture.md §2, style habit 1).
// A 20 MHz T800 cycle is exactly 50'000 ps; int64 ps spans about 106 days of emulated time.
#include <compare>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace t800emu::sim {

class Duration {
 public:
  constexpr Duration() = default;
  static constexpr Duration ps(std::int64_t v) { return Duration{v}; }
  static constexpr Duration ns(std::int64_t v) { return Duration{v * 1'000}; }
  static constexpr Duration us(std::int64_t v) { return Duration{v * 1'000'000}; }
  static constexpr Duration ms(std::int64_t v) { return Duration{v * 1'000'000'000}; }
  static constexpr Duration max() { return Duration{std::numeric_limits<std::int64_t>::max()}; }

  constexpr std::int64_t ps() const { return ps_; }
  constexpr double as_us() const { return static_cast<double>(ps_) / 1e6; }
  constexpr double as_s() const { return static_cast<double>(ps_) / 1e12; }

  constexpr Duration operator+(Duration o) const { return Duration{ps_ + o.ps_}; }
  constexpr Duration operator-(Duration o) const { return Duration{ps_ - o.ps_}; }
  constexpr Duration operator*(std::int64_t k) const { return Duration{ps_ * k}; }
  constexpr std::int64_t operator/(Duration o) const { return ps_ / o.ps_; }
  constexpr Duration& operator+=(Duration o) { ps_ += o.ps_; return *this; }
  constexpr Duration& operator-=(Duration o) { ps_ -= o.ps_; return *this; }
  constexpr auto operator<=>(const Duration&) const = default;

 private:
  constexpr explicit Duration(std::int64_t v) : ps_(v) {}
  std::int64_t ps_ = 0;
};

class Time {
 public:
  constexpr Time() = default;
  static constexpr Time zero() { return Time{}; }
  static constexpr Time at(Duration since_start) { return Time{since_start}; }
  static constexpr Time max() { return Time{Duration::max()}; }

  constexpr Duration since_start() const { return d_; }
  constexpr std::int64_t ps() const { return d_.ps(); }
  constexpr double as_us() const { return d_.as_us(); }

  constexpr Time operator+(Duration o) const { return Time{d_ + o}; }
  constexpr Time operator-(Duration o) const { return Time{d_ - o}; }
  constexpr Duration operator-(Time o) const { return d_ - o.d_; }
  constexpr Time& operator+=(Duration o) { d_ += o; return *this; }
  constexpr auto operator<=>(const Time&) const = default;

 private:
  constexpr explicit Time(Duration d) : d_(d) {}
  Duration d_;
};

// Microseconds with three decimals ("12.345 us"): exact, from the integer, so reports are
// byte-identical across machines and never depend on floating-point printing.
std::string format_us(Duration d);

}  // namespace t800emu::sim

template <>
struct fmt::formatter<t800emu::sim::Duration> : fmt::formatter<std::string> {
  auto format(t800emu::sim::Duration d, fmt::format_context& ctx) const {
    return fmt::formatter<std::string>::format(t800emu::sim::format_us(d), ctx);
  }
};
template <>
struct fmt::formatter<t800emu::sim::Time> : fmt::formatter<std::string> {
  auto format(t800emu::sim::Time t, fmt::format_context& ctx) const {
    return fmt::formatter<std::string>::format(t800emu::sim::format_us(t.since_start()), ctx);
  }
};
