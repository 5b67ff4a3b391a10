#include "occam_kernels/robot/rigid_body_dynamics.hpp"

#include <cmath>
#include <stdexcept>

namespace t800emu::kernels {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
Vec3 plus(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scaled(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }

// The rotation of frame i relative to frame i-1, Rz(q) Rx(alpha), and its use both ways.
struct Rotation {
  double c, s, ca, sa;
  Vec3 apply(const Vec3& v) const {  // R v: frame i to frame i-1
    const double u = ca * v[1] - sa * v[2];
    return {c * v[0] - s * u, s * v[0] + c * u, sa * v[1] + ca * v[2]};
  }
  Vec3 inverse(const Vec3& v) const {  // R^T v: frame i-1 to frame i
    const double u = -s * v[0] + c * v[1];
    return {c * v[0] + s * v[1], ca * u + sa * v[2], -sa * u + ca * v[2]};
  }
};

// The joint rotations of a configuration, computed once for every pass of the recursion at it
// (forward dynamics makes n + 1 passes at one q).
void rotations(const RobotModel& robot, std::span<const double> q, std::vector<Rotation>& rot) {
  rot.resize(robot.joints());
  for (std::size_t i = 0; i < rot.size(); ++i) {
    const double alpha = robot.links[i].alpha;
    rot[i] = {std::cos(q[i]), std::sin(q[i]), std::cos(alpha), std::sin(alpha)};
  }
}

// One pass of the recursion at the rotations `rot`, into `tau`.
void newton_euler(const RobotModel& robot, const std::vector<Rotation>& rot, std::span<const double> qd, std::span<const double> qdd,
                  bool with_gravity, std::span<double> tau, std::vector<Vec3>& scratch) {
  const std::size_t n = robot.joints();
  scratch.resize(3 * n);
  Vec3* p = scratch.data();
  Vec3* force = p + n;
  Vec3* moment = force + n;
  Vec3 w{}, wd{}, vd = with_gravity ? scaled(-1, robot.gravity) : Vec3{};  // the base accelerates against gravity
  for (std::size_t i = 0; i < n; ++i) {
    const LinkModel& l = robot.links[i];
    p[i] = {l.a, l.d * rot[i].sa, l.d * rot[i].ca};  // frame i-1's origin to frame i's, in frame i
    const Vec3 z{0, 0, 1};
    const Vec3 w_new = rot[i].inverse(plus(w, scaled(qd[i], z)));
    wd = rot[i].inverse(plus(plus(wd, scaled(qdd[i], z)), cross(w, scaled(qd[i], z))));
    w = w_new;
    vd = plus(plus(cross(wd, p[i]), cross(w, cross(w, p[i]))), rot[i].inverse(vd));
    const Vec3 vcd = plus(plus(cross(wd, l.com), cross(w, cross(w, l.com))), vd);
    force[i] = scaled(l.mass, vcd);
    const Vec3 iw{l.inertia[0] * w[0], l.inertia[1] * w[1], l.inertia[2] * w[2]};
    const Vec3 iwd{l.inertia[0] * wd[0], l.inertia[1] * wd[1], l.inertia[2] * wd[2]};
    moment[i] = plus(iwd, cross(w, iw));
  }
  Vec3 f{}, m{};  // exerted on link i+1 by link i, in frame i+1 (none beyond the tip)
  for (std::size_t k = n; k-- > 0;) {
    const LinkModel& l = robot.links[k];
    const Vec3 f_in = k + 1 < n ? rot[k + 1].apply(f) : Vec3{};
    const Vec3 m_in = k + 1 < n ? rot[k + 1].apply(m) : Vec3{};
    // Moments about frame k-1's origin: the inertial force acts at the centre of mass, link k+1's
    // force at frame k's origin.
    const Vec3 f_new = plus(f_in, force[k]);
    m = plus(plus(plus(m_in, cross(p[k], f_new)), cross(l.com, force[k])), moment[k]);
    f = f_new;
    tau[k] = m[1] * rot[k].sa + m[2] * rot[k].ca;  // about z_{k-1}, expressed in frame k
  }
}

// M(q) column by column: the recursion with qdot = 0, qddot = e_j and no gravity.
void mass_matrix_at(const RobotModel& robot, const std::vector<Rotation>& rot, std::vector<double>& m, std::vector<Vec3>& scratch) {
  const std::size_t n = robot.joints();
  m.assign(n * n, 0.0);
  std::vector<double> zero(n, 0.0), unit(n, 0.0), column(n);
  for (std::size_t j = 0; j < n; ++j) {
    unit.assign(n, 0.0);
    unit[j] = 1;
    newton_euler(robot, rot, zero, unit, false, column, scratch);
    for (std::size_t i = 0; i < n; ++i) m[i * n + j] = column[i];
  }
}

}  // namespace

std::vector<double> inverse_dynamics(const RobotModel& robot, std::span<const double> q, std::span<const double> qd,
                                     std::span<const double> qdd, bool with_gravity) {
  const std::size_t n = robot.joints();
  if (q.size() != n || qd.size() != n || qdd.size() != n) throw std::invalid_argument("inverse_dynamics: vector length is not the joint count");
  std::vector<Rotation> rot;
  std::vector<Vec3> scratch;
  rotations(robot, q, rot);
  std::vector<double> tau(n);
  newton_euler(robot, rot, qd, qdd, with_gravity, tau, scratch);
  return tau;
}

std::vector<double> mass_matrix(const RobotModel& robot, std::span<const double> q) {
  std::vector<Rotation> rot;
  std::vector<Vec3> scratch;
  std::vector<double> m;
  rotations(robot, q, rot);
  mass_matrix_at(robot, rot, m, scratch);
  return m;
}

std::vector<double> forward_dynamics(const RobotModel& robot, std::span<const double> q, std::span<const double> qd,
                                     std::span<const double> tau) {
  const std::size_t n = robot.joints();
  std::vector<double> zero(n, 0.0), bias(n), m, rhs(n);
  std::vector<Rotation> rot;
  std::vector<Vec3> scratch;
  rotations(robot, q, rot);
  newton_euler(robot, rot, qd, zero, true, bias, scratch);
  mass_matrix_at(robot, rot, m, scratch);
  for (std::size_t i = 0; i < n; ++i) rhs[i] = tau[i] - bias[i];
  // Cholesky, M = L L^T (M is symmetric positive definite for a real arm), in place.
  for (std::size_t j = 0; j < n; ++j) {
    double d = m[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= m[j * n + k] * m[j * n + k];
    // A runtime_error: a state gone to infinity (a diverging simulation) is the program's fault,
    // not the emulator's (sim::ProcessError::internal).
    if (!(d > 0)) throw std::runtime_error("the robot's mass matrix is not positive definite: its state is no longer finite");
    m[j * n + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = m[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= m[i * n + k] * m[j * n + k];
      m[i * n + j] = s / m[j * n + j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {  // L y = rhs
    for (std::size_t k = 0; k < i; ++k) rhs[i] -= m[i * n + k] * rhs[k];
    rhs[i] /= m[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {  // L^T x = y
    for (std::size_t k = i + 1; k < n; ++k) rhs[i] -= m[k * n + i] * rhs[k];
    rhs[i] /= m[i * n + i];
  }
  return rhs;
}

}  // namespace t800emu::kernels
