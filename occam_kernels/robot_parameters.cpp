#include "occam_kernels/robot_parameters.hpp"

#include <utility>

namespace t800emu::kernels {

namespace {
using Field = double RobotParameters::*;
const std::pair<std::string_view, Field> kFields[] = {
    {"m1", &RobotParameters::m1},   {"l1", &RobotParameters::l1},   {"d1", &RobotParameters::d1},
    {"j1", &RobotParameters::j1},   {"mL2", &RobotParameters::mL2}, {"l2", &RobotParameters::l2},
    {"dL2", &RobotParameters::dL2}, {"jL2", &RobotParameters::jL2}, {"M", &RobotParameters::M},
    {"I", &RobotParameters::I},     {"g", &RobotParameters::g},     {"kp1", &RobotParameters::kp1},
    {"kp2", &RobotParameters::kp2}, {"kv1", &RobotParameters::kv1}, {"kv2", &RobotParameters::kv2},
};
}  // namespace

bool set_robot_parameter(RobotParameters& r, std::string_view name, double value) {
  for (const auto& [n, f] : kFields) {
    if (n == name) {
      r.*f = value;
      return true;
    }
  }
  return false;
}

bool is_robot_parameter(std::string_view name) {
  for (const auto& [n, f] : kFields) {
    if (n == name) return true;
  }
  return false;
}

double robot_parameter_minimum(std::string_view name) {
  // Masses, lengths, inertias and gains are physical magnitudes; only gravity may point up.
  return name == "g" ? -1e6 : 0.0;
}

std::vector<std::string> robot_parameter_names() {
  std::vector<std::string> out;
  for (const auto& [n, f] : kFields) out.emplace_back(n);
  return out;
}

}  // namespace t800emu::kernels
