#include "occam_kernels/robot_plant.hpp"

#include <cmath>
#include <numbers>

namespace t800emu::kernels {

std::array<double, 2> ArmDynamics::torque(std::array<double, 2> q, std::array<double, 2> qd,
                                          std::array<double, 2> qdd) const {
  // Planar arm, joint angles from the horizontal, gravity along -y. Centre of mass of link i at
  // distance d_i along it, inertia j_i about it; link 2 carries the load (e13)-(e15).
  const double m2 = p.m2(), d2 = p.d2(), j2 = p.j2();
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double a = p.m1 * p.d1 * p.d1 + m2 * (p.l1 * p.l1 + d2 * d2) + p.j1 + j2;
  const double b = m2 * p.l1 * d2;
  const double h11 = a + 2 * b * c2, h12 = m2 * d2 * d2 + j2 + b * c2, h22 = m2 * d2 * d2 + j2;
  // Coriolis/centripetal from the Christoffel symbols of H: only dH/dq2 is non-zero.
  const double k = -b * s2;
  const double coriolis1 = k * (2 * qd[0] * qd[1] + qd[1] * qd[1]);
  const double coriolis2 = -k * qd[0] * qd[0];
  const double grav2 = m2 * d2 * p.g * std::cos(q[0] + q[1]);
  const double grav1 = (p.m1 * p.d1 + m2 * p.l1) * p.g * std::cos(q[0]) + grav2;
  return {h11 * qdd[0] + h12 * qdd[1] + coriolis1 + grav1, h12 * qdd[0] + h22 * qdd[1] + coriolis2 + grav2};
}

std::array<double, 2> ArmDynamics::acceleration(std::array<double, 2> q, std::array<double, 2> qd,
                                                std::array<double, 2> tau) const {
  // Solve H qdd = tau - (C qd + g): bias from torque() with qdd = 0, H from unit accelerations.
  const auto bias = torque(q, qd, {0, 0});
  const auto col1 = torque(q, qd, {1, 0}), col2 = torque(q, qd, {0, 1});
  const double h11 = col1[0] - bias[0], h21 = col1[1] - bias[1];
  const double h12 = col2[0] - bias[0], h22 = col2[1] - bias[1];
  const double r1 = tau[0] - bias[0], r2 = tau[1] - bias[1];
  const double det = h11 * h22 - h12 * h21;
  return {(h22 * r1 - h12 * r2) / det, (h11 * r2 - h21 * r1) / det};
}

Trajectory::Point Trajectory::at(double t) const {
  Point pt{};
  for (int i = 0; i < 2; ++i) {
    const double w = 2 * std::numbers::pi * frequency[i];
    pt.q[i] = centre[i] + amplitude[i] * std::sin(w * t);
    pt.qd[i] = amplitude[i] * w * std::cos(w * t);
    pt.qdd[i] = -amplitude[i] * w * w * std::sin(w * t);
  }
  return pt;
}

void RobotPlant::step(std::array<double, 2> tau, double dt) {
  constexpr int kSubsteps = 4;
  const double h = dt / kSubsteps;
  using V = std::array<double, 2>;
  auto add = [](V a, V b, double s) { return V{a[0] + s * b[0], a[1] + s * b[1]}; };
  for (int i = 0; i < kSubsteps; ++i) {
    const V k1q = qd_, k1v = dyn_.acceleration(q_, qd_, tau);
    const V k2q = add(qd_, k1v, h / 2), k2v = dyn_.acceleration(add(q_, k1q, h / 2), k2q, tau);
    const V k3q = add(qd_, k2v, h / 2), k3v = dyn_.acceleration(add(q_, k2q, h / 2), k3q, tau);
    const V k4q = add(qd_, k3v, h), k4v = dyn_.acceleration(add(q_, k3q, h), k4q, tau);
    for (int j = 0; j < 2; ++j) {
      q_[j] += h / 6 * (k1q[j] + 2 * k2q[j] + 2 * k3q[j] + k4q[j]);
      qd_[j] += h / 6 * (k1v[j] + 2 * k2v[j] + 2 * k3v[j] + k4v[j]);
    }
  }
}

}  // namespace t800emu::kernels
