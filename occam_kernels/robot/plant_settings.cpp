#include "occam_kernels/robot/plant_settings.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "occam_kernels/robot/robot_simulator.hpp"
#include "occam_kernels/robot/trajectory.hpp"

namespace t800emu::kernels {
namespace {

using program::ParameterSpec;

net::SourceLocation where_set(const program::ParameterValues& v, std::string_view name) {
  const net::SourceLocation* at = v.set_at(name);
  return at != nullptr ? *at : net::SourceLocation{"default", 0, 0};
}

// "0.3,0.6": one value per joint; empty gives `fallback`.
std::vector<double> joint_list(const program::ParameterValues& v, std::string_view name, std::size_t n, std::vector<double> fallback) {
  const std::string& text = v.text(name);
  if (text.empty()) return fallback;
  std::vector<double> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    std::size_t b = pos, e = end;
    while (b < e && text[b] == ' ') ++b;
    while (e > b && text[e - 1] == ' ') --e;
    double x = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + b, text.data() + e, x);
    if (b == e || ec != std::errc{} || ptr != text.data() + e || !std::isfinite(x) || std::abs(x) > 100) {
      throw net::TopologyError(where_set(v, name), fmt::format("PARAM {}: '{}' is not an angle in rad (a finite number, |q| <= 100)", name,
                                                               text.substr(b, e - b)));
    }
    out.push_back(x);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (out.size() != n) {
    throw net::TopologyError(where_set(v, name), fmt::format("PARAM {} has {} values; the robot has {} joints", name, out.size(), n));
  }
  return out;
}

std::unique_ptr<Trajectory> trajectory(const RobotModel& robot, const SineDefaults& sine, const program::ParameterValues& v) {
  const std::string& kind = v.choice("trajectory");
  const std::size_t n = robot.joints();
  if ((kind == "kelly" || kind == "slotine-li") && n != 2) {
    throw net::TopologyError(where_set(v, "trajectory"), fmt::format("PARAM trajectory = {} is for a 2-joint arm; robot {} has {} joints", kind,
                                                                     robot.name, n));
  }
  if (kind == "sine") return sine_trajectory(sine.centre, sine.amplitude, sine.frequency_hz);
  if (kind == "kelly") return kelly_trajectory();
  if (kind == "slotine-li") return slotine_li_trajectory();
  if (kind == "quintic") {
    std::vector<double> to = robot.home;
    for (double& x : to) x += 0.5;
    return quintic_trajectory(joint_list(v, "trajectory.from", n, robot.home), joint_list(v, "trajectory.to", n, to),
                              v.number("trajectory.duration.s"));
  }
  // csv: a relative name is taken from the topology file's folder when a PARAM line set it.
  const std::string& file = v.text("trajectory.file");
  if (file.empty()) throw net::TopologyError(where_set(v, "trajectory"), "PARAM trajectory = csv needs PARAM trajectory.file = <file.csv>");
  std::filesystem::path path(file);
  const net::SourceLocation at = where_set(v, "trajectory.file");
  if (path.is_relative() && at.file != "command line" && at.file != "default" && !at.file.empty()) {
    path = std::filesystem::path(at.file).parent_path() / path;
  }
  return csv_trajectory(path.string(), n);
}

}  // namespace

SineDefaults home_sine(const RobotModel& robot) {
  SineDefaults s;
  for (std::size_t j = 0; j < robot.joints(); ++j) {
    s.centre.push_back(robot.home[j]);
    s.amplitude.push_back(0.3);
    s.frequency_hz.push_back(0.5 + 0.1 * static_cast<double>(j));
  }
  return s;
}

std::vector<ParameterSpec> plant_parameters() {
  return {
      ParameterSpec::choice("plant.timing", {"emulated", "ideal"}, "emulated",
                            "torques act from the emulated instant they reach the robot, or (ideal) at their sample's instant"),
      ParameterSpec::number("plant.step.us", "us", 1, 10000, "100", "the plant's RK4 step (split where a torque arrives)"),
      ParameterSpec::number("sensor.noise.rad", "rad", 0, 10, "0", "standard deviation of the Gaussian noise on each measured angle"),
      ParameterSpec::count("sensor.encoder.counts", "", 0, 1'000'000'000, "0", "encoder counts per revolution (0: angles exact)"),
      ParameterSpec::count("plant.seed", "", 0, 4'294'967'295ull, "1", "seed of the sensors' noise"),
      ParameterSpec::number("plant.payload.kg", "kg", 0, 1e6, "0", "a point mass at the last link's tip that the controller does not know"),
      ParameterSpec::number("plant.mass.scale", "", 1e-3, 1e3, "1", "the plant's masses and inertias times this (the controller's model unscaled)"),
      ParameterSpec::number("plant.friction.viscous", "N m s/rad", 0, 1e6, "0", "viscous friction, every joint"),
      ParameterSpec::number("plant.friction.coulomb", "N m", 0, 1e6, "0", "Coulomb friction, every joint"),
      ParameterSpec::number("plant.torque.limit", "N m", 0, 1e9, "0", "torques saturate at +-this, every joint (0: no limit)"),
      ParameterSpec::number("metrics.from.s", "s", 0, 1e6, "0", "the tracking and torque metrics cover t >= this"),
      ParameterSpec::choice("trajectory", {"sine", "quintic", "kelly", "slotine-li", "csv"}, "sine",
                            "the desired trajectory (docs/plant.md)"),
      ParameterSpec::text("trajectory.from", "", "quintic: the start, rad per joint, comma-separated (default: the robot's home)"),
      ParameterSpec::text("trajectory.to", "", "quintic: the goal, rad per joint (default: home + 0.5 rad)"),
      ParameterSpec::number("trajectory.duration.s", "s", 1e-3, 1e6, "1", "quintic: the time to the goal"),
      ParameterSpec::text("trajectory.file", "", "csv: the file (t, q per joint [, qdot [, qddot]])"),
  };
}

std::unique_ptr<program::Plant> make_plant(const RobotModel& model, const SineDefaults& sine, const program::ParameterValues& v) {
  PlantOptions o;
  o.ideal = v.is("plant.timing", "ideal");
  o.step_s = v.number("plant.step.us") * 1e-6;
  o.noise_rad = v.number("sensor.noise.rad");
  o.encoder_counts = v.count("sensor.encoder.counts");
  o.seed = v.count("plant.seed");
  o.payload_kg = v.number("plant.payload.kg");
  o.mass_scale = v.number("plant.mass.scale");
  o.viscous = v.number("plant.friction.viscous");
  o.coulomb = v.number("plant.friction.coulomb");
  o.torque_limit = v.number("plant.torque.limit");
  o.window_from_s = v.number("metrics.from.s");
  return std::make_unique<RobotSimulator>(model, trajectory(model, sine, v), o);
}

}  // namespace t800emu::kernels
