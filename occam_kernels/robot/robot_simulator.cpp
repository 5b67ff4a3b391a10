#include "occam_kernels/robot/robot_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "occam_kernels/robot/rigid_body_dynamics.hpp"

namespace t800emu::kernels {

double standard_normal(std::mt19937_64& engine) {
  // 53-bit uniforms in (0, 1]: u1 never 0, so the logarithm is finite.
  const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

RobotModel plant_model(const RobotModel& model, double payload_kg, double mass_scale) {
  RobotModel r = model;
  for (auto& l : r.links) {
    l.mass *= mass_scale;
    for (double& i : l.inertia) i *= mass_scale;
  }
  if (payload_kg > 0 && !r.links.empty()) {
    // A point mass at the tip frame's origin joins the last link: the centre of mass moves
    // towards it and the inertia about the new centre gains both parts' parallel-axis terms
    // (the products of inertia that a shift in two axes adds are dropped: exact for the planar
    // arms, whose joints all turn about z, where only Izz matters).
    LinkModel& l = r.links.back();
    const double m = l.mass, total = m + payload_kg;
    const Vec3 c = l.com;
    const Vec3 cn{m * c[0] / total, m * c[1] / total, m * c[2] / total};
    const auto shift = [](const Vec3& d, int axis) {
      return axis == 0 ? d[1] * d[1] + d[2] * d[2] : axis == 1 ? d[0] * d[0] + d[2] * d[2] : d[0] * d[0] + d[1] * d[1];
    };
    const Vec3 dl{c[0] - cn[0], c[1] - cn[1], c[2] - cn[2]}, dp{-cn[0], -cn[1], -cn[2]};
    for (int a = 0; a < 3; ++a) l.inertia[a] += m * shift(dl, a) + payload_kg * shift(dp, a);
    l.mass = total;
    l.com = cn;
  }
  return r;
}

bool PlanarArm::applies(const RobotModel& r) {
  if (r.joints() != 2 || std::abs(r.gravity[2]) > 0) return false;
  for (const auto& l : r.links) {
    if (l.alpha != 0 || l.d != 0) return false;
  }
  return true;
}

PlanarArm::PlanarArm(const RobotModel& r) {
  // Link i's centre of mass from joint i, in link i's own axes: r_i = (a_i + c_ix, c_iy).
  const LinkModel &k1 = r.links[0], &k2 = r.links[1];
  l1_ = k1.a;
  m1_ = k1.mass;
  m2_ = k2.mass;
  r1x_ = k1.a + k1.com[0], r1y_ = k1.com[1];
  r2x_ = k2.a + k2.com[0], r2y_ = k2.com[1];
  const double b = m2_ * (r2x_ * r2x_ + r2y_ * r2y_) + k2.inertia[2];
  a1_ = m1_ * (r1x_ * r1x_ + r1y_ * r1y_) + k1.inertia[2] + m2_ * l1_ * l1_ + b;
  a2_ = b;
  a3_ = m2_ * l1_ * r2x_;
  a4_ = -m2_ * l1_ * r2y_;
  gx_ = r.gravity[0], gy_ = r.gravity[1];
}

void PlanarArm::acceleration(const double* q, const double* qd, const double* tau, double* qdd) const {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = c1 * c2 - s1 * s2, s12 = s1 * c2 + c1 * s2;
  const double k = a3_ * c2 + a4_ * s2, h = a3_ * s2 - a4_ * c2;  // K and -dK/dq2
  const double m11 = a1_ + 2 * k, m12 = a2_ + k, m22 = a2_;
  // Gravity: tau_g = dV/dq, V = -sum m_i g . p_i; d p / d theta = R(theta) J r, J r = (-r_y, r_x).
  const auto lift = [&](double c, double s, double rx, double ry) {  // g . (R(theta) J r)
    return gx_ * (-c * ry - s * rx) + gy_ * (-s * ry + c * rx);
  };
  const double g2 = -m2_ * lift(c12, s12, r2x_, r2y_);
  const double g1 = -m1_ * lift(c1, s1, r1x_, r1y_) - m2_ * lift(c1, s1, l1_, 0) + g2;
  const double b1 = -h * (2 * qd[0] * qd[1] + qd[1] * qd[1]) + g1;
  const double b2 = h * qd[0] * qd[0] + g2;
  const double r1 = tau[0] - b1, r2 = tau[1] - b2, det = m11 * m22 - m12 * m12;
  qdd[0] = (m22 * r1 - m12 * r2) / det;
  qdd[1] = (m11 * r2 - m12 * r1) / det;
}

double PlanarArm::energy(const double* q, const double* qd) const {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = c1 * c2 - s1 * s2, s12 = s1 * c2 + c1 * s2;
  const double k = a3_ * c2 + a4_ * s2;
  const double kinetic = 0.5 * ((a1_ + 2 * k) * qd[0] * qd[0] + 2 * (a2_ + k) * qd[0] * qd[1] + a2_ * qd[1] * qd[1]);
  const double p1x = c1 * r1x_ - s1 * r1y_, p1y = s1 * r1x_ + c1 * r1y_;
  const double p2x = c1 * l1_ + c12 * r2x_ - s12 * r2y_, p2y = s1 * l1_ + s12 * r2x_ + c12 * r2y_;
  const double potential = -(m1_ * (gx_ * p1x + gy_ * p1y) + m2_ * (gx_ * p2x + gy_ * p2y));
  return kinetic + potential;
}

RobotSimulator::RobotSimulator(const RobotModel& model, std::unique_ptr<Trajectory> trajectory, PlantOptions options)
    : model_(plant_model(model, options.payload_kg, options.mass_scale)),
      trajectory_(std::move(trajectory)),
      options_(options),
      n_(model.joints()),
      step_ps_(std::max<std::int64_t>(1, std::llround(options.step_s * 1e12))),
      random_(options.seed) {
  if (n_ > kMaxJoints || trajectory_->joints() != n_) throw std::logic_error("RobotSimulator: joints do not match");
  if (PlanarArm::applies(model_)) planar_ = std::make_unique<PlanarArm>(model_);
  // The robot starts on the trajectory, at rest.
  trajectory_->at(0, {want_q_.data(), n_}, {want_qd_.data(), n_}, {want_qdd_.data(), n_});
  q_ = want_q_;
}

void RobotSimulator::derivative(const State& q, const State& qd, State& qdd) const {
  State tau = tau_;
  for (std::size_t j = 0; j < n_; ++j) {
    // Friction opposes the motion: viscous b qdot, Coulomb tau_c sign(qdot) (sign 0 at rest).
    tau[j] -= options_.viscous * qd[j] + options_.coulomb * static_cast<double>((qd[j] > 0) - (qd[j] < 0));
  }
  if (planar_) {
    planar_->acceleration(q.data(), qd.data(), tau.data(), qdd.data());
    return;
  }
  for (std::size_t j = 0; j < n_; ++j) {
    // The general path factors M(q): a state gone to infinity fails there, before the step's check.
    if (!std::isfinite(q[j]) || !std::isfinite(qd[j])) {
      throw std::runtime_error(fmt::format("the robot diverged: joint {} is no longer finite at t = {:.6f} s (gains too high for the period, "
                                           "or torques not finite)", j + 1, time_s()));
    }
  }
  const auto a = forward_dynamics(model_, std::span<const double>(q.data(), n_), std::span<const double>(qd.data(), n_),
                                  std::span<const double>(tau.data(), n_));
  std::copy(a.begin(), a.end(), qdd.begin());
}

void RobotSimulator::rk4(double h) {
  State a1{}, a2{}, a3{}, a4{}, q2{}, v2{}, q3{}, v3{}, q4{}, v4{};
  derivative(q_, qd_, a1);
  for (std::size_t j = 0; j < n_; ++j) q2[j] = q_[j] + h / 2 * qd_[j], v2[j] = qd_[j] + h / 2 * a1[j];
  derivative(q2, v2, a2);
  for (std::size_t j = 0; j < n_; ++j) q3[j] = q_[j] + h / 2 * v2[j], v3[j] = qd_[j] + h / 2 * a2[j];
  derivative(q3, v3, a3);
  for (std::size_t j = 0; j < n_; ++j) q4[j] = q_[j] + h * v3[j], v4[j] = qd_[j] + h * a3[j];
  derivative(q4, v4, a4);
  for (std::size_t j = 0; j < n_; ++j) {
    q_[j] += h / 6 * (qd_[j] + 2 * v2[j] + 2 * v3[j] + v4[j]);
    qd_[j] += h / 6 * (a1[j] + 2 * a2[j] + 2 * a3[j] + a4[j]);
    if (!std::isfinite(q_[j]) || !std::isfinite(qd_[j])) {
      throw std::runtime_error(fmt::format("the robot diverged: joint {} is no longer finite at t = {:.6f} s (gains too high for the period, "
                                           "or torques not finite)", j + 1, time_s()));
    }
  }
}

void RobotSimulator::account(double h) {
  const double t = time_s();
  trajectory_->at(t, {want_q_.data(), n_}, {want_qd_.data(), n_}, {want_qdd_.data(), n_});
  const double w = std::min(h, t - options_.window_from_s);
  for (std::size_t j = 0; j < n_; ++j) {
    const double e = std::abs(q_[j] - want_q_[j]);
    worst_ = std::max(worst_, e);
    if (w <= 0) continue;
    err2_[j] += e * e * w;
    err_abs_[j] += e * w;
    err_max_[j] = std::max(err_max_[j], e);
    tau2_[j] += tau_[j] * tau_[j] * w;
    work_[j] += std::abs(tau_[j] * qd_[j]) * w;
  }
  if (w > 0) window_s_ += w;
}

void RobotSimulator::advance_to(sim::Time t) {
  const std::int64_t target = t.since_start().ps();
  while (now_ps_ < target) {
    // To the next multiple of the step, or to t: the steps stay on one grid, split where needed.
    const std::int64_t next = std::min(target, (now_ps_ / step_ps_ + 1) * step_ps_);
    const double h = static_cast<double>(next - now_ps_) * 1e-12;
    rk4(h);
    now_ps_ = next;
    account(h);
  }
}

void RobotSimulator::sample(std::span<double> v) {
  trajectory_->at(time_s(), {want_q_.data(), n_}, {want_qd_.data(), n_}, {want_qdd_.data(), n_});
  const double count_rad = options_.encoder_counts > 0 ? 2 * std::numbers::pi / static_cast<double>(options_.encoder_counts) : 0;
  for (std::size_t j = 0; j < n_; ++j) {
    double q = q_[j];
    if (options_.noise_rad > 0) q += options_.noise_rad * standard_normal(random_);
    if (count_rad > 0) q = std::round(q / count_rad) * count_rad;  // the encoder's nearest count
    v[j] = q;
    v[n_ + j] = want_q_[j];
    v[2 * n_ + j] = want_qd_[j];
    v[3 * n_ + j] = want_qdd_[j];
  }
}

void RobotSimulator::hold(std::span<const double> tau) {
  ++holds_;
  bool clipped = false;
  const bool in_window = time_s() >= options_.window_from_s;
  for (std::size_t j = 0; j < n_; ++j) {
    if (!std::isfinite(tau[j])) {
      throw std::runtime_error(fmt::format("the controller's torque {} is not finite in output message {} (tau{} = {})", j + 1, holds_, j + 1, tau[j]));
    }
    double x = tau[j];
    if (options_.torque_limit > 0 && std::abs(x) > options_.torque_limit) {
      x = std::copysign(options_.torque_limit, x);
      clipped = true;
    }
    if (in_window) {
      if (have_last_tau_) tv_[j] += std::abs(x - last_tau_[j]);
      tau_peak_[j] = std::max(tau_peak_[j], std::abs(x));
      last_tau_[j] = x;
    }
    tau_[j] = x;
  }
  if (in_window) {
    have_last_tau_ = true;
    ++messages_;
    if (clipped) ++saturated_;
  }
}

double RobotSimulator::energy() const { return planar_ ? planar_->energy(q_.data(), qd_.data()) : 0.0; }

void RobotSimulator::observe(program::ProgramRecord& record) const {
  const auto put = [&](const std::string& key, const std::string& label, double value, const std::string& unit, int decimals) {
    record.put_metric(key, label, value, unit, decimals);
  };
  put("worst_tracking_error_rad", "tracking: worst |q - q_d|", worst_, "rad", 6);
  const double span = window_s_ > 0 ? window_s_ : 1;
  for (std::size_t j = 0; j < n_; ++j) {
    const std::string i = std::to_string(j + 1);
    put("rms_error_" + i + "_rad", "joint " + i + ": RMS error", std::sqrt(err2_[j] / span), "rad", 6);
    put("max_error_" + i + "_rad", "joint " + i + ": max |error|", err_max_[j], "rad", 6);
    put("iae_" + i + "_rad_s", "joint " + i + ": IAE", err_abs_[j], "rad s", 6);
    put("rms_torque_" + i + "_nm", "joint " + i + ": RMS torque", std::sqrt(tau2_[j] / span), "N m", 4);
    put("peak_torque_" + i + "_nm", "joint " + i + ": peak |torque|", tau_peak_[j], "N m", 4);
    put("torque_tv_" + i + "_nm", "joint " + i + ": torque total variation", tv_[j], "N m", 4);
    put("torque_energy_" + i + "_n2m2s", "joint " + i + ": integral of torque^2", tau2_[j], "N^2 m^2 s", 4);
    put("work_" + i + "_j", "joint " + i + ": integral of |torque qdot|", work_[j], "J", 4);
  }
  put("saturation_share", "torque messages saturated", messages_ > 0 ? static_cast<double>(saturated_) / static_cast<double>(messages_) : 0.0,
      "", 4);
  put("metrics_window_s", "metrics window", window_s_, "s", 4);
}

}  // namespace t800emu::kernels
