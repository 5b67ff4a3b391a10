#pragma once
// The robot simulator of the paper's planning level (Figure 2): a robot's rigid-body dynamics
// integrated by RK4 at a fine fixed step, the torques held from the instant each arrives (zero-
// order hold) and the integration split exactly there; sensors with seeded Gaussian noise and
// encoder quantisation; optional viscous and Coulomb friction, torque limits, a payload and a
// mass scale the controller does not know; and the tracking and effort metrics of robots.md §5.
// Plain double precision in the environment: it costs no emulated time (docs/plant.md).
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "emulator/program/controller.hpp"
#include "occam_kernels/robot/robot_model.hpp"
#include "occam_kernels/robot/trajectory.hpp"

namespace t800emu::kernels {

struct PlantOptions {
  bool ideal = false;              // torques applied at their sample's instant (textbook), not on arrival
  double step_s = 1e-4;            // the RK4 step (at most; shorter where a torque arrives)
  double noise_rad = 0;            // standard deviation of the sensors' Gaussian noise
  std::uint64_t encoder_counts = 0;  // per revolution; 0: no quantisation
  std::uint64_t seed = 1;
  double payload_kg = 0;           // a point mass at the last link's tip the controller does not know
  double mass_scale = 1;           // the plant's masses and inertias times this (unknown to the controller)
  double viscous = 0;              // N m s/rad, every joint
  double coulomb = 0;              // N m, every joint
  double torque_limit = 0;         // N m, every joint; 0: none
  double window_from_s = 0;        // the metrics' window starts here
};

// The robot as the plant integrates it: `model` with the payload and the mass scale.
RobotModel plant_model(const RobotModel& model, double payload_kg, double mass_scale);

// The planar 2-DOF arms' dynamics in closed form (the plant's fast path): M(q) = [[a1 + 2K, a2 +
// K], [a2 + K, a2]], K = a3 cos q2 + a4 sin q2, the Coriolis terms of K' and gravity from the
// potential. Derived from a RobotModel whose joints are both about z (alpha = 0, d = 0).
class PlanarArm {
 public:
  static bool applies(const RobotModel& robot);
  explicit PlanarArm(const RobotModel& robot);
  void acceleration(const double* q, const double* qd, const double* tau, double* qdd) const;
  double energy(const double* q, const double* qd) const;  // kinetic + potential, J

 private:
  double a1_, a2_, a3_, a4_, l1_, m1_, m2_;
  double r1x_, r1y_, r2x_, r2y_, gx_, gy_;
};

class RobotSimulator final : public program::Plant {
 public:
  static constexpr std::size_t kMaxJoints = 6;
  RobotSimulator(const RobotModel& model, std::unique_ptr<Trajectory> trajectory, PlantOptions options);

  bool ideal_timing() const override { return options_.ideal; }
  void advance_to(sim::Time t) override;
  void sample(std::span<double> values) override;
  void hold(std::span<const double> outputs) override;
  void observe(program::ProgramRecord& record) const override;

  std::span<const double> q() const { return {q_.data(), n_}; }
  std::span<const double> qd() const { return {qd_.data(), n_}; }
  std::span<const double> torque() const { return {tau_.data(), n_}; }
  double time_s() const { return static_cast<double>(now_ps_) * 1e-12; }
  // The total mechanical energy, kinetic plus potential, for the planar arms (0 otherwise).
  double energy() const;

 private:
  using State = std::array<double, kMaxJoints>;
  void derivative(const State& q, const State& qd, State& qdd) const;
  void rk4(double h);
  void account(double h);  // the metrics over the step that just ended

  RobotModel model_;
  std::unique_ptr<PlanarArm> planar_;
  std::unique_ptr<Trajectory> trajectory_;
  PlantOptions options_;
  std::size_t n_;
  std::int64_t step_ps_;
  std::int64_t now_ps_ = 0;
  State q_{}, qd_{}, tau_{}, want_q_{}, want_qd_{}, want_qdd_{};
  std::mt19937_64 random_;
  std::uint64_t holds_ = 0;

  // Metrics over the window.
  double window_s_ = 0;
  State err2_{}, err_abs_{}, err_max_{}, tau2_{}, tau_peak_{}, tv_{}, work_{};
  State last_tau_{};
  bool have_last_tau_ = false;
  double worst_ = 0;  // over the whole run
  std::uint64_t messages_ = 0, saturated_ = 0;
};

// One standard normal deviate from two uniform ones (Box-Muller), from the engine's raw bits so
// that a seed gives the same noise on every standard library.
double standard_normal(std::mt19937_64& engine);

}  // namespace t800emu::kernels
