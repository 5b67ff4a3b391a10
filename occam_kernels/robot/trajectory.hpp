#pragma once
// Desired joint trajectories q_d(t), with their first and second derivatives, for the plant's
// sample message (PARAM trajectory, docs/plant.md): a sine about a pose, a point-to-point
// quintic, Kelly's benchmark for the CICESE arm and Slotine and Li's Example 9.2 (robots.md
// sections 1 and 2), and a CSV file of knots. Plain double precision in the environment.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "emulator/net/topology.hpp"

namespace t800emu::kernels {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual std::size_t joints() const = 0;
  // q_d(t), qdot_d(t), qddot_d(t); t in seconds from the run's start. Spans of joints() values.
  virtual void at(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const = 0;
};

// q_d,j(t) = centre_j + amplitude_j sin(2 pi frequency_j t).
std::unique_ptr<Trajectory> sine_trajectory(std::vector<double> centre, std::vector<double> amplitude,
                                            std::vector<double> frequency_hz);
// From `from` to `to` in `duration` s with zero velocity and acceleration at both ends
// (q = from + (to - from)(10 s^3 - 15 s^4 + 6 s^5), s = t / duration), then held.
std::unique_ptr<Trajectory> quintic_trajectory(std::vector<double> from, std::vector<double> to, double duration_s);
// Kelly, Santibanez and Loria's benchmark (robots.md section 1):
// q_d,i = b_i (1 - e^(-alpha_i t^3)) + c_i (1 - e^(-alpha_i t^3)) sin(omega_i t).
std::unique_ptr<Trajectory> kelly_trajectory();
// Slotine and Li's Example 9.2: q_d1 = 30 deg (1 - cos 2 pi t), q_d2 = 45 deg (1 - cos 2 pi t).
std::unique_ptr<Trajectory> slotine_li_trajectory();

// A CSV file of knots, one a line: t, q_1..q_n [, qdot_1..qdot_n [, qddot_1..qddot_n]].
// Blank lines and lines starting with '#' are skipped; a first line whose first field is not a
// number is a header. Between knots: with q only, the natural cubic spline through them (qdot and
// qddot its derivatives); with q and qdot, the cubic Hermite interpolant; with all three, the
// quintic Hermite one. Before the first knot the first is held, after the last the last (at
// rest). Throws net::TopologyError at file:line:column for a malformed file.
std::unique_ptr<Trajectory> csv_trajectory(const std::string& path, std::size_t joints);

}  // namespace t800emu::kernels
