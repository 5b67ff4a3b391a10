#pragma once
// The robot being controlled (the paper's planning-level "robot simulator", Figure 2) and the
// desired trajectory. Plain double-precision C++: it runs in the environment, not on a
// transputer, and costs no emulated time.
#include <array>

#include "occam_kernels/robot/robot_parameters.hpp"

namespace t800emu::kernels {

// tau = H(q) qdd + C(q, qd) qd + g(q) for the 2-DOF arm of §2.4, evaluated directly from the
// Lagrangian (an independent derivation from the controller's expression-by-expression code).
class ArmDynamics {
 public:
  explicit ArmDynamics(const RobotParameters& p);
  std::array<double, 2> torque(std::array<double, 2> q, std::array<double, 2> qd,
                               std::array<double, 2> qdd) const;
  std::array<double, 2> acceleration(std::array<double, 2> q, std::array<double, 2> qd,
                                     std::array<double, 2> tau) const;

 private:
  struct Terms {
    double h11, h12, h22, bias1, bias2;
  };
  Terms terms(std::array<double, 2> q, std::array<double, 2> qd) const;
  // The parts of H and g(q) that depend on the parameters only, computed once (the plant
  // evaluates the dynamics four times a period).
  double a_, b_, two_b_, h22_, gravity1_, gravity2_;
};

// q_d(t) = centre + amplitude sin(2 pi f t), per joint, with its derivatives.
struct Trajectory {
  std::array<double, 2> centre{0.3, 0.6};     // rad
  std::array<double, 2> amplitude{0.5, 0.4};  // rad
  std::array<double, 2> frequency{0.5, 0.8};  // Hz
  struct Point {
    std::array<double, 2> q, qd, qdd;
  };
  Point at(double t) const;
};

class RobotPlant {
 public:
  RobotPlant(const RobotParameters& p, std::array<double, 2> q0) : dyn_{p}, q_(q0) {}
  // Integrates over dt with the torque held constant (one RK4 step).
  void step(std::array<double, 2> tau, double dt);
  std::array<double, 2> q() const { return q_; }
  std::array<double, 2> qd() const { return qd_; }

 private:
  ArmDynamics dyn_;
  std::array<double, 2> q_, qd_{0.0, 0.0};
};

}  // namespace t800emu::kernels
