#include "occam_kernels/controllers/adaptive.hpp"

#include <cmath>

#include <fmt/format.h>

#include "occam_kernels/controllers/compile_options.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"
#include "occam_kernels/robot/plant_settings.hpp"

namespace t800emu::kernels {
namespace {

const std::vector<std::string> kPlanarArms = {"paper", "twolink", "cicese", "slotine-li"};

// Gravity in the arm's plane: along x (G = sin) or along y (G = cos), signed so that the true a5,
// a6 come out as the arm's (m lc g) terms; none for an arm without gravity.
struct PlaneGravity {
  bool present = false, vertical = false;  // vertical: along +-x, G(x) = sin x
  double g = 0;                            // gx for sin, -gy for cos
};
PlaneGravity plane_gravity(const RobotModel& r) {
  PlaneGravity p;
  if (r.gravity[0] != 0) p = {true, true, r.gravity[0]};
  else if (r.gravity[1] != 0) p = {true, false, -r.gravity[1]};
  return p;
}

}  // namespace

std::array<double, 6> adaptive_parameters(const RobotModel& r) {
  const LinkModel &k1 = r.links.at(0), &k2 = r.links.at(1);
  const double l1 = k1.a, lc1 = k1.com[0] + k1.a, m1 = k1.mass, i1 = k1.inertia[2];
  const double x2 = k2.com[0] + k2.a, y2 = k2.com[1], me = k2.mass, ie = k2.inertia[2];
  const double lce = std::hypot(x2, y2), delta = -std::atan2(y2, x2);
  const PlaneGravity g = plane_gravity(r);
  return {i1 + m1 * lc1 * lc1 + ie + me * lce * lce + me * l1 * l1, ie + me * lce * lce, me * l1 * lce * std::cos(delta),
          me * l1 * lce * std::sin(delta), (m1 * lc1 + me * l1) * g.g, me * lce * std::cos(delta) * g.g};
}

AdaptiveLayout::AdaptiveLayout(bool with_gravity) : gravity(with_gravity) {
  const auto var = [&](std::string name) {
    names.push_back(std::move(name));
    return names.size() - 1;
  };
  const auto pair = [&](const char* name) { return std::array<std::size_t, 2>{var(fmt::format("{}1", name)), var(fmt::format("{}2", name))}; };
  q = pair("q");
  qd = pair("qd");
  dqd = pair("dqd");
  ddqd = pair("ddqd");
  q_old = pair("q_old");
  for (std::size_t i = 0; i < 6; ++i) a_old[i] = var(fmt::format("a_old{}", i + 1));
  dq = pair("dq");
  e = pair("e");
  ed = pair("ed");
  s = pair("s");
  vr = pair("vr");
  ar = pair("ar");
  c2 = var("c2");
  s2 = var("s2");
  if (gravity) {
    g1 = var("G1");
    g12 = var("G12");
  }
  // Y11 = ar1, Y12 = ar2, Y15 = G(q1), Y16 = Y26 = G(q1 + q2): the variables themselves.
  y[0] = {ar[0], ar[1], var("Y13"), var("Y14"), g1, g12};
  y[1] = {kNone, var("Y22"), var("Y23"), var("Y24"), kNone, g12};
  tau = pair("tau");
  for (std::size_t i = 0; i < 6; ++i) a_new[i] = var(fmt::format("a{}", i + 1));

  const auto add = [&](Kind k, std::size_t i, std::string name, std::vector<std::size_t> reads, std::vector<std::size_t> writes) {
    ops.push_back({k, i, std::move(name), std::move(reads), std::move(writes)});
  };
  for (std::size_t j = 0; j < 2; ++j) add(Kind::dq, j, fmt::format("dq{}", j + 1), {q[j], q_old[j]}, {dq[j]});
  for (std::size_t j = 0; j < 2; ++j) {
    add(Kind::e, j, fmt::format("e{}", j + 1), {q[j], qd[j]}, {e[j]});
    add(Kind::ed, j, fmt::format("ed{}", j + 1), {dq[j], dqd[j]}, {ed[j]});
  }
  for (std::size_t j = 0; j < 2; ++j) {
    add(Kind::s, j, fmt::format("s{}", j + 1), {ed[j], e[j]}, {s[j]});
    add(Kind::vr, j, fmt::format("vr{}", j + 1), {dqd[j], e[j]}, {vr[j]});
    add(Kind::ar, j, fmt::format("ar{}", j + 1), {ddqd[j], ed[j]}, {ar[j]});
  }
  add(Kind::cos2, 0, "COS q2", {q[1]}, {c2});
  add(Kind::sin2, 0, "SIN q2", {q[1]}, {s2});
  if (gravity) {
    add(Kind::g1, 0, "G q1", {q[0]}, {g1});
    add(Kind::g12, 0, "G (q1 + q2)", {q[0], q[1]}, {g12});
  }
  add(Kind::y13, 0, "Y13", {ar[0], ar[1], c2, s2, dq[0], dq[1], vr[0], vr[1]}, {y[0][2]});
  add(Kind::y14, 0, "Y14", {ar[0], ar[1], c2, s2, dq[0], dq[1], vr[0], vr[1]}, {y[0][3]});
  add(Kind::y22, 0, "Y22", {ar[0], ar[1]}, {y[1][1]});
  add(Kind::y23, 0, "Y23", {ar[0], c2, s2, dq[0], vr[0]}, {y[1][2]});
  add(Kind::y24, 0, "Y24", {ar[0], c2, s2, dq[0], vr[0]}, {y[1][3]});
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<std::size_t> r = {s[j]};
    for (std::size_t i = 0; i < columns(); ++i) {
      if (y[j][i] == kNone) continue;  // Y21 = Y25 = 0
      r.push_back(y[j][i]);
      r.push_back(a_old[i]);
    }
    add(Kind::tau, j, fmt::format("tau{}", j + 1), r, {tau[j]});
  }
  for (std::size_t i = 0; i < columns(); ++i) {
    std::vector<std::size_t> r = {a_old[i], y[0][i], s[0]};
    if (y[1][i] != kNone) r.insert(r.end(), {y[1][i], s[1]});
    add(Kind::update, i, fmt::format("a{} update", i + 1), r, {a_new[i]});
  }
}

program::ControllerShape AdaptiveLayout::shape() const {
  program::ControllerShape sh;
  sh.controller = AdaptiveController::kName;
  sh.joints = 2;
  sh.variables = names;
  for (const auto& op : ops) {
    const bool call = op.kind == Kind::cos2 || op.kind == Kind::sin2 || op.kind == Kind::g1 || op.kind == Kind::g12;
    sh.operations.push_back({op.name, call ? program::Operation::Kind::call : program::Operation::Kind::expression, op.reads, op.writes});
  }
  for (const auto* group : {&q, &qd, &dqd, &ddqd}) sh.sample.insert(sh.sample.end(), group->begin(), group->end());
  sh.outputs = {tau[0], tau[1]};
  for (int j = 0; j < 2; ++j) sh.history.emplace_back(q[j], q_old[j]);
  for (std::size_t i = 0; i < columns(); ++i) sh.history.emplace_back(a_new[i], a_old[i]);
  return sh;
}

template <class F>
Adaptive<F>::Adaptive(occam::Process& p, t800::MemoryConfig memory, t800::CompileOptions compile, const RobotModel& robot,
                      const AdaptiveGains& gains)
    : layout_(plane_gravity(robot).present),
      vertical_(plane_gravity(robot).vertical),
      ws_(p, memory, compile),
      t_(ws_),
      dt_(R::val(ws_, static_cast<F>(gains.period_s))),
      lambda_(R::val(ws_, static_cast<F>(gains.lambda))),
      kd_(R::val(ws_, static_cast<F>(gains.kd))),
      two_(R::val(ws_, F{2})) {
  for (std::size_t i = 0; i < layout_.names.size(); ++i) vars_.emplace_back(ws_);
  for (const double g : gains.gamma) dt_gamma_.push_back(R::val(ws_, static_cast<F>(gains.period_s * g)));
}

template <class F>
void Adaptive<F>::evaluate(std::size_t index) {
  using Kind = AdaptiveLayout::Kind;
  const auto& L = layout_;
  const auto& op = L.ops[index];
  const std::size_t j = op.index;
  R &ar1 = v(L.ar[0]), &ar2 = v(L.ar[1]), &dq1 = v(L.dq[0]), &dq2 = v(L.dq[1]), &vr1 = v(L.vr[0]), &vr2 = v(L.vr[1]);
  R &c2 = v(L.c2), &s2 = v(L.s2);
  switch (op.kind) {
    case Kind::dq: v(L.dq[j]) = (v(L.q[j]) - v(L.q_old[j])) / dt_; break;
    case Kind::e: v(L.e[j]) = v(L.q[j]) - v(L.qd[j]); break;
    case Kind::ed: v(L.ed[j]) = v(L.dq[j]) - v(L.dqd[j]); break;
    case Kind::s: v(L.s[j]) = v(L.ed[j]) + (lambda_ * v(L.e[j])); break;
    case Kind::vr: v(L.vr[j]) = v(L.dqd[j]) - (lambda_ * v(L.e[j])); break;
    case Kind::ar: v(L.ar[j]) = v(L.ddqd[j]) - (lambda_ * v(L.ed[j])); break;
    case Kind::cos2: c2 = cos_of<F>(ws_, v(L.q[1])); break;
    case Kind::sin2: s2 = sin_of<F>(ws_, v(L.q[1])); break;
    case Kind::g1: v(L.g1) = vertical_ ? sin_of<F>(ws_, v(L.q[0])) : cos_of<F>(ws_, v(L.q[0])); break;
    case Kind::g12:
      v(L.g12) = vertical_ ? sin_of<F>(ws_, v(L.q[0]) + v(L.q[1])) : cos_of<F>(ws_, v(L.q[0]) + v(L.q[1]));
      break;
    // (2 ar1 + ar2) c2 - (dq2 vr1 + dq1 vr2 + dq2 vr2) s2, and with c2 and s2 the other way
    case Kind::y13: v(L.y[0][2]) = (((two_ * ar1) + ar2) * c2) - ((((dq2 * vr1) + (dq1 * vr2)) + (dq2 * vr2)) * s2); break;
    case Kind::y14: v(L.y[0][3]) = (((two_ * ar1) + ar2) * s2) + ((((dq2 * vr1) + (dq1 * vr2)) + (dq2 * vr2)) * c2); break;
    case Kind::y22: v(L.y[1][1]) = ar1 + ar2; break;
    case Kind::y23: v(L.y[1][2]) = (ar1 * c2) + ((dq1 * vr1) * s2); break;
    case Kind::y24: v(L.y[1][3]) = (ar1 * s2) - ((dq1 * vr1) * c2); break;
    case Kind::tau: {
      // tau_j := (Y_j1 a1 + Y_j2 a2 + ...) - kd s_j, the sum from the left as occam writes it
      bool first = true;
      for (std::size_t i = 0; i < L.columns(); ++i) {
        if (L.y[j][i] == AdaptiveLayout::kNone) continue;
        if (first) t_ = v(L.y[j][i]) * v(L.a_old[i]);
        else t_ = t_ + (v(L.y[j][i]) * v(L.a_old[i]));
        first = false;
      }
      v(L.tau[j]) = t_ - (kd_ * v(L.s[j]));
      break;
    }
    case Kind::update:
      // a_i := a_old_i - (DT gamma_i) (Y_1i s1 + Y_2i s2)
      if (L.y[1][j] == AdaptiveLayout::kNone) v(L.a_new[j]) = v(L.a_old[j]) - (dt_gamma_[j] * (v(L.y[0][j]) * v(L.s[0])));
      else v(L.a_new[j]) = v(L.a_old[j]) - (dt_gamma_[j] * ((v(L.y[0][j]) * v(L.s[0])) + (v(L.y[1][j]) * v(L.s[1]))));
      break;
  }
}

template <class F>
void Adaptive<F>::shift_history() {
  for (int j = 0; j < 2; ++j) v(layout_.q_old[j]) = v(layout_.q[j]);
  for (std::size_t i = 0; i < layout_.columns(); ++i) v(layout_.a_old[i]) = v(layout_.a_new[i]);
}

template class Adaptive<float>;
template class Adaptive<double>;

std::string AdaptiveController::doc() const {
  return "Slotine and Li's adaptive controller for the planar 2-DOF arms: regressor Y a^ - K_D s, the parameter estimates updated each period";
}

std::vector<program::ParameterSpec> AdaptiveController::parameters() const {
  using program::ParameterSpec;
  std::vector<ParameterSpec> out{
      ParameterSpec::choice("robot", kPlanarArms, "slotine-li", "the arm (planar 2-DOF: the regressor is theirs)"),
      ParameterSpec::choice("precision", {"REAL32", "REAL64"}, "REAL32", "the REAL type of every variable and constant"),
      ParameterSpec::choice("error.checks", {"on", "off"}, "on", "occam's default error mode: fpchkerr after each REAL assignment"),
      ParameterSpec::number("lambda", "1/s", 0, 1e6, "20", "the sliding surface's Lambda (Example 9.2: 20)"),
      ParameterSpec::number("kd", "N m s/rad", 0, 1e6, "100", "K_D (Example 9.2: 100)"),
      ParameterSpec::number("gamma.scale", "", 0, 1e6, "1",
                            "times Example 9.2's adaptation gains Gamma = diag(0.03, 0.05, 0.1, 0.3), and 0.3 for the two gravity terms"),
  };
  const auto plant = plant_parameters();
  out.insert(out.end(), plant.begin(), plant.end());
  return out;
}

void AdaptiveController::check(const program::ParameterValues& v, const net::Topology& t) const {
  const RobotModel r = robot_model(v.choice("robot"));
  if (plane_gravity(r).present && r.links.at(1).com[1] != 0) {
    const net::SourceLocation* at = v.set_at("robot");
    throw net::TopologyError(at ? *at : t.program_where, fmt::format("controller adaptive: robot {} moves in gravity with link 2's centre "
                                                                     "off its axis, which its gravity columns do not cover", r.name));
  }
}

AdaptiveGains AdaptiveController::gains(const program::ParameterValues& v) {
  AdaptiveGains g;
  g.lambda = v.number("lambda");
  g.kd = v.number("kd");
  for (auto& x : g.gamma) x *= v.number("gamma.scale");
  if (v.has("period.us")) g.period_s = static_cast<double>(v.count("period.us")) * 1e-6;
  return g;
}

program::ControllerShape AdaptiveController::shape(const program::ParameterValues& v) const {
  return AdaptiveLayout(plane_gravity(robot_model(v.choice("robot"))).present).shape();
}

program::Precision AdaptiveController::precision(const program::ParameterValues& v) const {
  return v.is("precision", "REAL64") ? program::Precision::real64 : program::Precision::real32;
}

std::string AdaptiveController::description(const program::ParameterValues& v) const {
  return fmt::format("{}, robot {}, adaptive", v.choice("precision"), v.choice("robot"));
}

std::vector<std::pair<std::string, std::string>> AdaptiveController::settings(const program::ParameterValues& v) const {
  return {{"precision", v.choice("precision")}, {"robot", v.choice("robot")}};
}


std::unique_ptr<program::ControllerInstance<float>> AdaptiveController::create_real32(occam::Process& p, t800::MemoryConfig m,
                                                                                      const program::ParameterValues& v) const {
  return std::make_unique<Adaptive<float>>(p, m, compile_options(v), robot_model(v.choice("robot")), gains(v));
}
std::unique_ptr<program::ControllerInstance<double>> AdaptiveController::create_real64(occam::Process& p, t800::MemoryConfig m,
                                                                                       const program::ParameterValues& v) const {
  return std::make_unique<Adaptive<double>>(p, m, compile_options(v), robot_model(v.choice("robot")), gains(v));
}

std::unique_ptr<program::Plant> AdaptiveController::plant(const program::ParameterValues& v, double) const {
  const RobotModel robot = robot_model(v.choice("robot"));
  return make_plant(robot, home_sine(robot), v);
}

}  // namespace t800emu::kernels
