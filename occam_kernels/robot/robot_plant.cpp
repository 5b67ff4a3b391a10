#include "occam_kernels/robot/robot_plant.hpp"

#include <cmath>
#include <numbers>

namespace t800emu::kernels {

// H(q), and the bias C(q, qd) qd + g(q), for the planar arm: joint angles from the
// horizontal, gravity along -y, centre of mass of link i at d_i along it with inertia j_i
// about it; link 2 carries the load (e13)-(e15). Derived from the Lagrangian independently of
// the controller's expression-by-expression code.
ArmDynamics::ArmDynamics(const RobotParameters& p) {
  const double m2 = p.m2(), d2 = p.d2(), j2 = p.j2();
  a_ = p.m1 * p.d1 * p.d1 + m2 * (p.l1 * p.l1 + d2 * d2) + p.j1 + j2;
  b_ = m2 * p.l1 * d2;
  two_b_ = 2 * b_;
  h22_ = m2 * d2 * d2 + j2;
  gravity1_ = (p.m1 * p.d1 + m2 * p.l1) * p.g;
  gravity2_ = m2 * d2 * p.g;
}

ArmDynamics::Terms ArmDynamics::terms(std::array<double, 2> q, std::array<double, 2> qd) const {
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  // Coriolis/centripetal from the Christoffel symbols of H: only dH/dq2 is non-zero.
  const double k = -b_ * s2;
  const double grav2 = gravity2_ * std::cos(q[0] + q[1]);
  const double grav1 = gravity1_ * std::cos(q[0]) + grav2;
  return {a_ + two_b_ * c2, h22_ + b_ * c2, h22_,
          k * (2 * qd[0] * qd[1] + qd[1] * qd[1]) + grav1, -k * qd[0] * qd[0] + grav2};
}

std::array<double, 2> ArmDynamics::torque(std::array<double, 2> q, std::array<double, 2> qd,
                                          std::array<double, 2> qdd) const {
  const Terms t = terms(q, qd);
  return {t.h11 * qdd[0] + t.h12 * qdd[1] + t.bias1, t.h12 * qdd[0] + t.h22 * qdd[1] + t.bias2};
}

std::array<double, 2> ArmDynamics::acceleration(std::array<double, 2> q, std::array<double, 2> qd,
                                                std::array<double, 2> tau) const {
  // Solve H qdd = tau - (C qd + g).
  const Terms t = terms(q, qd);
  const double r1 = tau[0] - t.bias1, r2 = tau[1] - t.bias2;
  const double det = t.h11 * t.h22 - t.h12 * t.h12;
  return {(t.h22 * r1 - t.h12 * r2) / det, (t.h11 * r2 - t.h12 * r1) / det};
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
  constexpr int kSubsteps = 1;  // omega dt ~ 0.02 for the default gains: one RK4 step is ample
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
