#include "occam_kernels/controllers/computed_torque.hpp"

#include <fmt/format.h>

#include "occam_kernels/controllers/compile_options.hpp"
#include "occam_kernels/controllers/planar_closed_form.hpp"
#include "occam_kernels/robot/plant_settings.hpp"

namespace t800emu::kernels {

using program::ParameterSpec;

const char* RobotController::name_of(ControlLaw law) {
  switch (law) {
    case ControlLaw::computed_torque: return "computed-torque";
    case ControlLaw::pd_gravity: return "pd-gravity";
    case ControlLaw::sliding_mode: return "sliding-mode";
    case ControlLaw::pid: return "pid";
  }
  return "";
}

std::string RobotController::doc() const {
  switch (law_) {
    case ControlLaw::computed_torque:
      return "computed torque (eq. 8 with the inverse dynamics as the model) over the recursive Newton-Euler algorithm, for any robot";
    case ControlLaw::pd_gravity: return "PD plus gravity compensation, g(q) by the Newton-Euler gravity recursion, for any robot";
    case ControlLaw::sliding_mode:
      return "sliding mode: the Newton-Euler inverse dynamics at the reference acceleration, and k sat(s/phi) with a boundary layer";
    case ControlLaw::pid: return "PID on each joint, no model (the integral carried from period to period)";
  }
  return "";
}

std::vector<ParameterSpec> RobotController::parameters() const {
  std::vector<ParameterSpec> out = {
      ParameterSpec::choice("robot", robot_names(), "paper", "the robot model (docs/kernels.md, \"Robots\")"),
  };
  if (law_ == ControlLaw::computed_torque) {
    out.push_back(ParameterSpec::choice("kernel", {"newton-euler", "closed-form"}, "newton-euler",
                                        "the inverse dynamics: the general recursive Newton-Euler, or the planar arms' closed form"));
  } else if (law_ != ControlLaw::pid) {
    out.push_back(ParameterSpec::choice("kernel", {"newton-euler"}, "newton-euler", "the model's dynamics: the general recursive Newton-Euler"));
  }
  out.push_back(ParameterSpec::choice("precision", {"REAL32", "REAL64"}, "REAL32", "the REAL type of every variable and constant"));
  out.push_back(ParameterSpec::choice("error.checks", {"on", "off"}, "on", "occam's default error mode: fpchkerr after each REAL assignment"));
  switch (law_) {
    case ControlLaw::computed_torque:
      out.push_back(ParameterSpec::number("kp", "1/s^2", 0, 1e6, "400", "position gain, every joint"));
      out.push_back(ParameterSpec::number("kv", "1/s", 0, 1e6, "40", "velocity gain, every joint"));
      break;
    case ControlLaw::pd_gravity:
    case ControlLaw::pid:
      // Times joint j's inertia at the home pose (newton_euler.hpp): the computed torque's units.
      out.push_back(ParameterSpec::number("kp", "1/s^2", 0, 1e6, "400", "position gain, every joint (times its inertia M_jj at home)"));
      out.push_back(ParameterSpec::number("kv", "1/s", 0, 1e6, "40", "velocity gain, every joint (times M_jj)"));
      if (law_ == ControlLaw::pid) out.push_back(ParameterSpec::number("ki", "1/s^3", 0, 1e6, "1000", "integral gain, every joint (times M_jj)"));
      break;
    case ControlLaw::sliding_mode:
      // Slotine and Li's Example 9.2: Lambda = 20 I.
      out.push_back(ParameterSpec::number("lambda", "1/s", 0, 1e6, "20", "the sliding surface s = (qdot - qdot_d) + lambda (q - q_d)"));
      out.push_back(ParameterSpec::number("k", "rad/s^2", 0, 1e6, "50", "the switching gain (times M_jj at home)"));
      out.push_back(ParameterSpec::number("phi", "rad/s", 1e-6, 1e6, "0.05", "the boundary layer's width"));
      break;
  }
  const auto plant = plant_parameters();
  out.insert(out.end(), plant.begin(), plant.end());
  return out;
}

RobotModel RobotController::robot(const program::ParameterValues& v) { return robot_model(v.choice("robot")); }

NewtonEulerGains RobotController::gains(const program::ParameterValues& v) const {
  NewtonEulerGains g;
  g.law = law_;
  if (law_ == ControlLaw::sliding_mode) {
    g.lambda = v.number("lambda");
    g.k = v.number("k");
    g.phi = v.number("phi");
  } else {
    g.kp = v.number("kp");
    g.kv = v.number("kv");
    if (law_ == ControlLaw::pid) g.ki = v.number("ki");
  }
  if (v.has("period.us")) g.period_s = static_cast<double>(v.count("period.us")) * 1e-6;
  return g;
}

namespace {
bool closed_form(const program::ParameterValues& v) { return v.has("kernel") && v.is("kernel", "closed-form"); }
bool has_gravity(const RobotModel& r) { return r.gravity[0] != 0 || r.gravity[1] != 0; }
}  // namespace

void RobotController::check(const program::ParameterValues& v, const net::Topology& t) const {
  if (closed_form(v) && !is_planar_arm(robot(v))) {
    const net::SourceLocation* at = v.set_at("kernel") ? v.set_at("kernel") : v.set_at("robot");
    throw net::TopologyError(at ? *at : t.program_where,
                             fmt::format("PARAM kernel = closed-form is for the planar 2-DOF arms (paper, twolink, cicese, slotine-li), "
                                         "not robot {}: use newton-euler", v.choice("robot")));
  }
}

program::ControllerShape RobotController::shape(const program::ParameterValues& v) const {
  if (closed_form(v)) return PlanarLayout(has_gravity(robot(v))).shape(name());
  return NewtonEulerLayout(robot(v).joints(), law_).shape(name());
}

program::Precision RobotController::precision(const program::ParameterValues& v) const {
  return v.is("precision", "REAL64") ? program::Precision::real64 : program::Precision::real32;
}

std::string RobotController::description(const program::ParameterValues& v) const {
  if (law_ == ControlLaw::pid) return fmt::format("{}, robot {}, pid", v.choice("precision"), v.choice("robot"));
  if (law_ == ControlLaw::computed_torque) return fmt::format("{}, robot {}, {}", v.choice("precision"), v.choice("robot"), v.choice("kernel"));
  return fmt::format("{}, robot {}, {} over {}", v.choice("precision"), v.choice("robot"), name(), v.choice("kernel"));
}

std::vector<std::pair<std::string, std::string>> RobotController::settings(const program::ParameterValues& v) const {
  std::vector<std::pair<std::string, std::string>> out = {{"precision", v.choice("precision")}, {"robot", v.choice("robot")}};
  if (law_ != ControlLaw::pid) out.emplace_back("kernel", v.choice("kernel"));
  return out;
}


std::unique_ptr<program::ControllerInstance<float>> RobotController::create_real32(occam::Process& p, t800::MemoryConfig m,
                                                                                  const program::ParameterValues& v) const {
  if (closed_form(v)) return std::make_unique<PlanarClosedForm<float>>(p, m, compile_options(v), robot(v), gains(v));
  return std::make_unique<NewtonEuler<float>>(p, m, compile_options(v), robot(v), gains(v));
}
std::unique_ptr<program::ControllerInstance<double>> RobotController::create_real64(occam::Process& p, t800::MemoryConfig m,
                                                                                   const program::ParameterValues& v) const {
  if (closed_form(v)) return std::make_unique<PlanarClosedForm<double>>(p, m, compile_options(v), robot(v), gains(v));
  return std::make_unique<NewtonEuler<double>>(p, m, compile_options(v), robot(v), gains(v));
}

std::unique_ptr<program::Plant> RobotController::plant(const program::ParameterValues& v, double) const {
  const RobotModel model = robot(v);
  return make_plant(model, home_sine(model), v);
}

}  // namespace t800emu::kernels
