#pragma once
// The 2-DOF manipulator of the paper's §2.4/§4.1: robot, load and gain parameters.
// The paper gives no numbers; the defaults are a plausible planar arm of about a metre and are
// documented in docs/kernels.md. They are inputs: a topology's PARAM lines override them (declared in
// controllers/paper_2dof.cpp).

namespace t800emu::kernels {

struct RobotParameters {
  // link 1
  double m1 = 10.0;   // kg
  double l1 = 0.5;    // m, length
  double d1 = 0.25;   // m, joint 1 to centre of mass
  double j1 = 0.21;   // kg m^2, about the centre of mass
  // link 2 without load (e13-e15 combine it with the load)
  double mL2 = 5.0;   // kg
  double l2 = 0.4;    // m
  double dL2 = 0.2;   // m
  double jL2 = 0.067; // kg m^2
  // load at the tip of link 2
  double M = 1.0;     // kg
  double I = 0.001;   // kg m^2
  double g = 9.81;    // m/s^2
  // PD gains of (e3)-(e4)
  double kp1 = 400.0, kp2 = 400.0;  // 1/s^2
  double kv1 = 40.0, kv2 = 40.0;    // 1/s

  // (e13)-(e15): the loaded second link, computed off-line.
  double m2() const { return M + mL2; }
  double d2() const { return (mL2 * dL2 + M * l2) / m2(); }
  double j2() const {
    const double a = l2 - d2(), b = d2() - dL2;
    return jL2 + I + M * a * a + mL2 * b * b;
  }
};

}  // namespace t800emu::kernels
