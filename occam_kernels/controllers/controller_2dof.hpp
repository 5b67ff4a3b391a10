#pragma once
// The paper's 2-DOF inverse-dynamics controller, expressions (e1)-(e21) of §4.1, grouped in
// the four levels of §4.2, as the C++ transliteration of an occam program: every expression is
// written as the paper writes it, and the costed types charge what the T800 would spend.
// (e7) and (e13)-(e15) are off-line. See docs/kernels.md for the readings (options) offered.
#include <array>
#include <cstdint>
#include <string>

#include "emulator/t800/costed.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/controllers/operations.hpp"
#include "occam_kernels/robot/robot_parameters.hpp"

namespace t800emu::kernels {

enum class Precision { real32, real64 };
enum class TrigPlacement {
  once,           // COS q2, SIN q2, COS q1, COS (q1+q2) computed once, in level 1, and reused
  where_written,  // each expression calls the library where the paper writes the function
};
const char* to_string(Precision p);
const char* to_string(TrigPlacement t);

struct ControllerOptions {
  Precision precision = Precision::real32;
  TrigPlacement trig = TrigPlacement::once;
  bool parameters_as_variables = false;  // default: robot, load and gains are occam VALs
  t800::CompileOptions compile{};        // error mode
  double period_s = 1e-3;                // Delta T of (e1)-(e2)
};

// What the sensors and the trajectory planner give each period (one message).
template <class F>
struct Sample {
  F q1, q2;            // q(k), joint positions
  F q1d, q2d;          // desired positions
  F dq1d, dq2d;        // desired velocities
  F ddq1d, ddq2d;      // desired accelerations
};
template <class F>
struct Torques {
  F tau1, tau2;
};

// The controller's workspace: its variables in declaration order (docs/cost-model.md: slot
// allocation), and the four levels.
template <class F>
class Controller2Dof {
 public:
  using R = t800::Real<F>;
  Controller2Dof(occam::Process& p, t800::MemoryConfig memory, const RobotParameters& robot,
                 const ControllerOptions& options);

  // The sample arrives by channel input straight into the variables.
  void take_sample(const Sample<F>& s);
  // One unit of work (operations.hpp), and a level: its units in the order written.
  void evaluate(Operation op);
  void level(int n);
  void level1() { level(1); }  // (e1) (e2) (e5) (e6) (e12)
  void level2() { level(2); }  // (e3) (e4) (e8) (e9) (e10) (e11)
  void level3() { level(3); }  // (e16) (e17) (e18) (e19)
  void level4() { level(4); }  // (e20) (e21)
  // q(k-1) := q(k), at the end of the period, outside the timed levels.
  void shift_history();
  Torques<F> torques() const { return {tau1.value(), tau2.value()}; }
  t800::Workspace& workspace() { return ws; }

  // For the farm mapping: a per-period variable by name.
  R& variable(Variable v);

 private:
  R parameter(double v);
  Fp<F> cos_of(const R& x);
  Fp<F> sin_of(const R& x);
  Fp<F> cos_of(Fp<F> x);

  ControllerOptions options;
  t800::Workspace ws;

 public:
  // Inputs, in the order of the sample message.
  R q1, q2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d;
  R q1_old, q2_old;
  // Level results.
  R dq1, dq2, c1, c2, s2, c12, h11, h12, h21, g2;
  R a1, a2, c11, c12v, c21, g1;
  R A1, A2, B1, B2;
  R tau1, tau2;
  // Off-line values and parameters (VALs unless parameters_as_variables).
  R DT, m1, l1, d1, j1, m2, d2, j2, g, kp1, kp2, kv1, kv2, h22, two;
};

}  // namespace t800emu::kernels
