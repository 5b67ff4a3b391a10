#include "occam_kernels/robot/trajectory.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

namespace t800emu::kernels {
namespace {

constexpr double kPi = std::numbers::pi;

class Sine final : public Trajectory {
 public:
  Sine(std::vector<double> c, std::vector<double> a, std::vector<double> f) : c_(std::move(c)), a_(std::move(a)), f_(std::move(f)) {}
  std::size_t joints() const override { return c_.size(); }
  void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const override {
    for (std::size_t j = 0; j < c_.size(); ++j) {
      const double w = 2 * kPi * f_[j], s = std::sin(w * t), c = std::cos(w * t);
      q[j] = c_[j] + a_[j] * s;
      qd[j] = a_[j] * w * c;
      qdd[j] = -a_[j] * w * w * s;
    }
  }

 private:
  std::vector<double> c_, a_, f_;
};

class Quintic final : public Trajectory {
 public:
  Quintic(std::vector<double> from, std::vector<double> to, double d) : from_(std::move(from)), to_(std::move(to)), d_(d) {}
  std::size_t joints() const override { return from_.size(); }
  void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const override {
    const double s = std::clamp(t / d_, 0.0, 1.0);
    const bool moving = t > 0 && t < d_;
    const double p = s * s * s * (10 - 15 * s + 6 * s * s);
    const double dp = moving ? 30 * s * s * (1 - s) * (1 - s) / d_ : 0.0;
    const double ddp = moving ? 60 * s * (1 - s) * (1 - 2 * s) / (d_ * d_) : 0.0;
    for (std::size_t j = 0; j < from_.size(); ++j) {
      const double span = to_[j] - from_[j];
      q[j] = from_[j] + span * p;
      qd[j] = span * dp;
      qdd[j] = span * ddp;
    }
  }

 private:
  std::vector<double> from_, to_;
  double d_;
};

class Kelly final : public Trajectory {
 public:
  std::size_t joints() const override { return 2; }
  void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const override {
    static constexpr double b[2] = {kPi / 4, kPi / 3}, c[2] = {kPi / 9, kPi / 6}, w[2] = {2, 1}, alpha[2] = {2.0, 1.8};
    for (int i = 0; i < 2; ++i) {
      const double x = std::exp(-alpha[i] * t * t * t);
      const double e = 1 - x, de = 3 * alpha[i] * t * t * x, dde = (6 * alpha[i] * t - 9 * alpha[i] * alpha[i] * t * t * t * t) * x;
      const double s = std::sin(w[i] * t), co = std::cos(w[i] * t);
      const double f = b[i] + c[i] * s, df = c[i] * w[i] * co, ddf = -c[i] * w[i] * w[i] * s;
      q[i] = f * e;
      qd[i] = df * e + f * de;
      qdd[i] = ddf * e + 2 * df * de + f * dde;
    }
  }
};

class SlotineLi final : public Trajectory {
 public:
  std::size_t joints() const override { return 2; }
  void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const override {
    static constexpr double amplitude[2] = {kPi / 6, kPi / 4};  // 30 and 45 degrees
    const double w = 2 * kPi, s = std::sin(w * t), c = std::cos(w * t);
    for (int i = 0; i < 2; ++i) {
      q[i] = amplitude[i] * (1 - c);
      qd[i] = amplitude[i] * w * s;
      qdd[i] = amplitude[i] * w * w * c;
    }
  }
};

// Per joint and knot interval, q(t) = sum c_k (t - t_i)^k, k = 0..5.
class Knots final : public Trajectory {
 public:
  Knots(std::vector<double> t, std::size_t joints, std::vector<std::array<double, 6>> coef, std::vector<double> last_q)
      : t_(std::move(t)), n_(joints), coef_(std::move(coef)), last_(std::move(last_q)) {}
  std::size_t joints() const override { return n_; }
  void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const override {
    if (t_.size() == 1 || t >= t_.back()) {  // the last knot, held at rest
      for (std::size_t j = 0; j < n_; ++j) q[j] = last_[j], qd[j] = 0, qdd[j] = 0;
      return;
    }
    t = std::max(t, t_.front());  // before the first knot: the first, as it starts
    // The interval, found from the last one used: the plant asks in increasing time.
    if (cursor_ >= t_.size() - 1 || t < t_[cursor_]) cursor_ = 0;
    while (cursor_ + 2 < t_.size() && t >= t_[cursor_ + 1]) ++cursor_;
    const double x = t - t_[cursor_];
    for (std::size_t j = 0; j < n_; ++j) {
      const auto& c = coef_[cursor_ * n_ + j];
      q[j] = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
      qd[j] = c[1] + x * (2 * c[2] + x * (3 * c[3] + x * (4 * c[4] + x * 5 * c[5])));
      qdd[j] = 2 * c[2] + x * (6 * c[3] + x * (12 * c[4] + x * 20 * c[5]));
    }
  }

 private:
  std::vector<double> t_;
  std::size_t n_;
  std::vector<std::array<double, 6>> coef_;
  std::vector<double> last_;
  mutable std::size_t cursor_ = 0;
};

// Natural cubic spline slopes at the knots (second derivatives M_0 = M_n = 0).
std::vector<double> spline_slopes(const std::vector<double>& t, const std::vector<double>& y, std::vector<double>& second) {
  const std::size_t n = t.size();
  second.assign(n, 0.0);
  std::vector<double> slope(n, 0.0);
  if (n == 2) {
    slope[0] = slope[1] = (y[1] - y[0]) / (t[1] - t[0]);
    return slope;
  }
  // Thomas algorithm on h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}).
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    diag[i] = 2 * (h0 + h1);
    rhs[i] = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
  }
  for (std::size_t i = 2; i + 1 < n; ++i) {
    const double m = (t[i] - t[i - 1]) / diag[i - 1];
    diag[i] -= m * (t[i] - t[i - 1]);
    rhs[i] -= m * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    second[i] = (rhs[i] - (i + 2 < n ? (t[i + 1] - t[i]) * second[i + 1] : 0.0)) / diag[i];
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    slope[i] = (y[i + 1] - y[i]) / h - h * (2 * second[i] + second[i + 1]) / 6;
  }
  const double h = t[n - 1] - t[n - 2];
  slope[n - 1] = (y[n - 1] - y[n - 2]) / h + h * (second[n - 2] + 2 * second[n - 1]) / 6;
  return slope;
}

// The quintic on [0, h] matching q, qdot, qddot at both ends (a cubic when the accelerations are
// those of the cubic Hermite, which the caller does not supply: `with_acc` false).
std::array<double, 6> hermite(double h, double q0, double v0, double a0, double q1, double v1, double a1, bool with_acc) {
  if (!with_acc) {
    const double d = (q1 - q0) / h;
    return {q0, v0, (3 * d - 2 * v0 - v1) / h, (v0 + v1 - 2 * d) / (h * h), 0, 0};
  }
  const double dq = q1 - q0 - v0 * h - a0 * h * h / 2, dv = v1 - v0 - a0 * h, da = a1 - a0;
  return {q0,
          v0,
          a0 / 2,
          (10 * dq - 4 * dv * h + 0.5 * da * h * h) / (h * h * h),
          (-15 * dq + 7 * dv * h - da * h * h) / (h * h * h * h),
          (6 * dq - 3 * dv * h + 0.5 * da * h * h) / (h * h * h * h * h)};
}

}  // namespace

std::unique_ptr<Trajectory> sine_trajectory(std::vector<double> centre, std::vector<double> amplitude, std::vector<double> frequency_hz) {
  return std::make_unique<Sine>(std::move(centre), std::move(amplitude), std::move(frequency_hz));
}
std::unique_ptr<Trajectory> quintic_trajectory(std::vector<double> from, std::vector<double> to, double duration_s) {
  return std::make_unique<Quintic>(std::move(from), std::move(to), duration_s);
}
std::unique_ptr<Trajectory> kelly_trajectory() { return std::make_unique<Kelly>(); }
std::unique_ptr<Trajectory> slotine_li_trajectory() { return std::make_unique<SlotineLi>(); }

std::unique_ptr<Trajectory> csv_trajectory(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw net::TopologyError({path, 0, 0}, "cannot open the trajectory file");
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
  std::size_t width = 0;
  std::string line;
  int number = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t lead = line.find_first_not_of(" \t");
    if (lead == std::string::npos || line[lead] == '#') continue;
    std::vector<double> fields;
    std::size_t pos = 0;
    bool header = false;
    while (true) {
      const std::size_t comma = line.find(',', pos);
      const std::size_t end = comma == std::string::npos ? line.size() : comma;
      std::size_t b = pos, e = end;
      while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
      while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
      const int column = static_cast<int>(b) + 1;
      double v = 0;
      const auto [ptr, ec] = std::from_chars(line.data() + b, line.data() + e, v);
      if (b == e || ec != std::errc{} || ptr != line.data() + e || !std::isfinite(v)) {
        if (first && fields.empty()) {
          header = true;
          break;
        }
        throw net::TopologyError({path, number, column},
                                 fmt::format("'{}' is not a finite number", line.substr(b, e - b)));
      }
      fields.push_back(v);
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    first = false;
    if (header) continue;
    if (width == 0) {
      width = fields.size();
      if (width != 1 + n && width != 1 + 2 * n && width != 1 + 3 * n) {
        throw net::TopologyError({path, number, 1},
                                 fmt::format("{} fields: a {}-joint trajectory takes t and q ({}), t, q and qdot ({}) or t, q, qdot and qddot ({})",
                                             fields.size(), n, 1 + n, 1 + 2 * n, 1 + 3 * n));
      }
    } else if (fields.size() != width) {
      throw net::TopologyError({path, number, 1}, fmt::format("{} fields where the first row has {}", fields.size(), width));
    }
    if (fields[0] < 0) throw net::TopologyError({path, number, 1}, "time before 0");
    if (!times.empty() && !(fields[0] > times.back())) {
      throw net::TopologyError({path, number, 1}, fmt::format("time {} is not after the previous row's {}", fields[0], times.back()));
    }
    times.push_back(fields[0]);
    rows.push_back(std::move(fields));
  }
  if (times.empty()) throw net::TopologyError({path, 0, 0}, "the trajectory file has no rows");
  const std::size_t k = times.size();
  const bool has_v = width >= 1 + 2 * n, has_a = width == 1 + 3 * n;
  std::vector<std::array<double, 6>> coef((k > 1 ? k - 1 : 1) * n);
  std::vector<double> last(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> y(k), v(k), a(k, 0.0), second;
    for (std::size_t i = 0; i < k; ++i) {
      y[i] = rows[i][1 + j];
      if (has_v) v[i] = rows[i][1 + n + j];
      if (has_a) a[i] = rows[i][1 + 2 * n + j];
    }
    last[j] = y[k - 1];
    if (k == 1) {
      coef[j] = {y[0], 0, 0, 0, 0, 0};
      continue;
    }
    if (!has_v) v = spline_slopes(times, y, second);
    for (std::size_t i = 0; i + 1 < k; ++i) {
      coef[i * n + j] = hermite(times[i + 1] - times[i], y[i], v[i], a[i], y[i + 1], v[i + 1], a[i + 1], has_a);
    }
  }
  return std::make_unique<Knots>(std::move(times), n, std::move(coef), std::move(last));
}

}  // namespace t800emu::kernels
