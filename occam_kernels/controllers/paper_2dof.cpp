#include "occam_kernels/controllers/paper_2dof.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "occam_kernels/controllers/operations.hpp"
#include "occam_kernels/controllers/paper_reference.hpp"
#include "occam_kernels/robot/plant_settings.hpp"
#include "occam_kernels/robot/robot_model.hpp"
#include "occam_kernels/robot/robot_plant.hpp"

namespace t800emu::kernels {

namespace {

using program::ParameterSpec;

struct RobotField {
  const char* name;
  double RobotParameters::*field;
  const char* unit;
  const char* doc;
};
const RobotField kRobotFields[] = {
    {"m1", &RobotParameters::m1, "kg", "mass of link 1"},
    {"l1", &RobotParameters::l1, "m", "length of link 1"},
    {"d1", &RobotParameters::d1, "m", "joint 1 to the centre of mass of link 1"},
    {"j1", &RobotParameters::j1, "kg m^2", "inertia of link 1 about its centre of mass"},
    {"mL2", &RobotParameters::mL2, "kg", "mass of link 2 without the load"},
    {"l2", &RobotParameters::l2, "m", "length of link 2"},
    {"dL2", &RobotParameters::dL2, "m", "joint 2 to the centre of mass of link 2 without the load"},
    {"jL2", &RobotParameters::jL2, "kg m^2", "inertia of link 2 about its centre of mass"},
    {"M", &RobotParameters::M, "kg", "load at the tip of link 2"},
    {"I", &RobotParameters::I, "kg m^2", "inertia of the load"},
    {"g", &RobotParameters::g, "m/s^2", "gravity (negative: pointing up)"},
    {"kp1", &RobotParameters::kp1, "1/s^2", "position gain of joint 1, (e3)"},
    {"kp2", &RobotParameters::kp2, "1/s^2", "position gain of joint 2, (e4)"},
    {"kv1", &RobotParameters::kv1, "1/s", "velocity gain of joint 1, (e3)"},
    {"kv2", &RobotParameters::kv2, "1/s", "velocity gain of joint 2, (e4)"},
};

std::size_t index(Variable v) { return static_cast<std::size_t>(v); }

// The controller's variables and units, by the Variable and Operation codes of operations.hpp.
template <class F>
class Instance final : public program::ControllerInstance<F> {
 public:
  Instance(occam::Process& p, t800::MemoryConfig m, const RobotParameters& r, const ControllerOptions& o)
      : c_(p, m, r, o) {
    for (int level = 1; level <= 4; ++level) {
      for (const auto& s : level_operations(level, o.trig)) ops_.push_back(s.op);
    }
  }
  t800::Workspace& workspace() override { return c_.workspace(); }
  void evaluate(std::size_t op) override { c_.evaluate(ops_[op]); }  // op < ops_.size(): the shape has them all
  F value(std::size_t v) const override { return const_cast<Controller2Dof<F>&>(c_).variable(static_cast<Variable>(v)).value(); }
  void preset(std::size_t v, F x) override { c_.variable(static_cast<Variable>(v)).preset(x); }
  void shift_history() override { c_.shift_history(); }

 private:
  Controller2Dof<F> c_;
  std::vector<Operation> ops_;
};

}  // namespace

std::string Paper2Dof::doc() const {
  return "the paper's 2-DOF computed-torque (inverse dynamics) controller, (e1)-(e21) of its section 4.1";
}

std::vector<ParameterSpec> Paper2Dof::parameters() const {
  std::vector<ParameterSpec> out{
      ParameterSpec::choice("precision", {"REAL32", "REAL64"}, "REAL32", "the REAL type of every variable and constant"),
      ParameterSpec::choice("trig", {"once", "where-written"}, "once",
                            "COS/SIN computed once in level 1 and reused, or called inside each expression"),
      ParameterSpec::choice("parameters", {"VAL", "variables"}, "VAL",
                            "robot, load and gains as occam VALs (constants) or as variables"),
      ParameterSpec::choice("error.checks", {"on", "off"}, "on", "occam's default error mode: fpchkerr after each REAL assignment"),
      ParameterSpec::choice("fpu.overlap", {"off", "on"}, "off",
                            "integer instructions run while the FPU finishes an op (a model, not sourced: docs/cost-model.md)"),
  };
  const RobotParameters defaults;
  for (const auto& f : kRobotFields) {
    // Masses, lengths, inertias and gains are physical magnitudes; only gravity may point up.
    const double lo = std::string_view(f.name) == "g" ? -1e6 : 0.0;
    out.push_back(ParameterSpec::number(f.name, f.unit, lo, 1e6, fmt::format("{}", defaults.*f.field), f.doc));
  }
  const auto plant = plant_parameters();
  out.insert(out.end(), plant.begin(), plant.end());
  return out;
}

RobotParameters Paper2Dof::robot(const program::ParameterValues& v) {
  RobotParameters r;
  for (const auto& f : kRobotFields) r.*f.field = v.number(f.name);
  return r;
}

ControllerOptions Paper2Dof::options(const program::ParameterValues& v) {
  ControllerOptions o;
  o.precision = v.is("precision", "REAL64") ? Precision::real64 : Precision::real32;
  o.trig = v.is("trig", "once") ? TrigPlacement::once : TrigPlacement::where_written;
  o.parameters_as_variables = v.is("parameters", "variables");
  o.compile.error_checks = v.is("error.checks", "on");
  o.compile.fpu_overlap = v.is("fpu.overlap", "on");
  if (v.has("period.us")) o.period_s = static_cast<double>(v.count("period.us")) * 1e-6;
  return o;
}

void Paper2Dof::check(const program::ParameterValues& v, const net::Topology& t) const {
  if (!(robot(v).m2() > 0)) {
    // d2 = (mL2 dL2 + M l2) / m2: link 2 with its load must have a mass.
    const net::SourceLocation* at = v.set_at("M") ? v.set_at("M") : v.set_at("mL2");
    throw net::TopologyError(at ? *at : t.program_where, "PARAM mL2 + M must be > 0 (link 2 with its load needs a mass)");
  }
}

program::ControllerShape Paper2Dof::shape(const program::ParameterValues& v) const {
  const TrigPlacement trig = options(v).trig;
  program::ControllerShape s;
  s.controller = kName;
  s.joints = 2;
  for (std::size_t i = 0; i < kVariables; ++i) s.variables.emplace_back(variable_name(static_cast<Variable>(i)));
  for (int level = 1; level <= 4; ++level) {
    for (const auto& spec : level_operations(level, trig)) {
      program::Operation op;
      op.name = to_string(spec.op);
      op.kind = is_library_call(spec.op) ? program::Operation::Kind::call : program::Operation::Kind::expression;
      for (Variable x : spec.inputs()) op.reads.push_back(index(x));
      for (Variable x : spec.outputs()) op.writes.push_back(index(x));
      s.operations.push_back(std::move(op));
    }
  }
  s.sample = {index(Variable::q1), index(Variable::q2), index(Variable::q1d), index(Variable::q2d),
              index(Variable::dq1d), index(Variable::dq2d), index(Variable::ddq1d), index(Variable::ddq2d)};
  s.outputs = {index(Variable::tau1), index(Variable::tau2)};
  s.history = {{index(Variable::q1), index(Variable::q1_old)}, {index(Variable::q2), index(Variable::q2_old)}};
  s.reference_level_us.assign(paper::level_us.begin(), paper::level_us.end());
  s.reference_total_us = paper::total_us;
  return s;
}

program::Precision Paper2Dof::precision(const program::ParameterValues& v) const {
  return v.is("precision", "REAL64") ? program::Precision::real64 : program::Precision::real32;
}

std::string Paper2Dof::description(const program::ParameterValues& v) const {
  return fmt::format("{}, trig {}, parameters as {}", v.choice("precision"), v.choice("trig"), v.choice("parameters"));
}

std::vector<std::pair<std::string, std::string>> Paper2Dof::settings(const program::ParameterValues& v) const {
  return {{"precision", v.choice("precision")}, {"trig", v.choice("trig")}, {"parameters", v.choice("parameters")}};
}

std::unique_ptr<program::ControllerInstance<float>> Paper2Dof::create_real32(occam::Process& p, t800::MemoryConfig m,
                                                                             const program::ParameterValues& v) const {
  return std::make_unique<Instance<float>>(p, m, robot(v), options(v));
}
std::unique_ptr<program::ControllerInstance<double>> Paper2Dof::create_real64(occam::Process& p, t800::MemoryConfig m,
                                                                              const program::ParameterValues& v) const {
  return std::make_unique<Instance<double>>(p, m, robot(v), options(v));
}

std::unique_ptr<program::Plant> Paper2Dof::plant(const program::ParameterValues& v, double) const {
  // The sine of docs/kernels.md ("The robot and the trajectory"), about (0.3, 0.6) rad.
  return make_plant(paper_arm(robot(v)), SineDefaults{{0.3, 0.6}, {0.5, 0.4}, {0.5, 0.8}}, v);
}

}  // namespace t800emu::kernels
