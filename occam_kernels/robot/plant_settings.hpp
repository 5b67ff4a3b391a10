#pragma once
// The robot simulator's PARAMs (docs/plant.md), declared once and appended to every
// controller's parameters, and the plant they describe.
#include <memory>
#include <vector>

#include "emulator/program/controller.hpp"
#include "emulator/program/parameter.hpp"
#include "occam_kernels/robot/robot_model.hpp"

namespace t800emu::kernels {

// The controller's own sine (`trajectory = sine`): q_d,j = centre_j + amplitude_j sin(2 pi f_j t).
struct SineDefaults {
  std::vector<double> centre, amplitude, frequency_hz;
};
// home_j + 0.3 sin(2 pi (0.5 + 0.1 j) t): the Newton-Euler controllers' sine.
SineDefaults home_sine(const RobotModel& robot);

std::vector<program::ParameterSpec> plant_parameters();

// The plant for `model` (the controller's model of the robot: the plant adds the payload and
// the mass scale to it) under the PARAMs; throws net::TopologyError at the PARAM for a value
// that does not fit the robot (a list of the wrong length, a two-joint trajectory on the PUMA)
// and at file:line:column for a bad trajectory file.
std::unique_ptr<program::Plant> make_plant(const RobotModel& model, const SineDefaults& sine, const program::ParameterValues& v);

}  // namespace t800emu::kernels
