#include "tools/app/host_plant.hpp"

#include <algorithm>

namespace t800emu::app {

host::Hello run_hello(const program::Controller& controller, const program::ParameterValues& values,
                      const program::ControllerShape& shape, double period_s) {
  host::Hello h;
  h.role = host::Role::emulator;
  h.precision_bytes = controller.precision(values) == program::Precision::real64 ? 8 : 4;
  h.period_ns = static_cast<std::uint32_t>(std::llround(period_s * 1e9));
  h.joints = static_cast<std::uint16_t>(shape.outputs.size());
  h.sample_values = static_cast<std::uint16_t>(shape.sample.size());
  h.output_values = static_cast<std::uint16_t>(shape.outputs.size());
  h.robot = values.has("robot") ? values.choice("robot") : controller.name();
  return h;
}

HostPlant::HostPlant(std::unique_ptr<host::RemotePlant> remote, bool ideal) : remote_(std::move(remote)), ideal_(ideal) {}

void HostPlant::sample(std::span<double> values) {
  const auto v = remote_->sample(samples_++, now_.ps());
  std::copy(v.begin(), v.end(), values.begin());  // RemotePlant checked the count against the hello
}

void HostPlant::hold(std::span<const double> outputs) { remote_->outputs(outputs_++, now_.ps(), outputs); }

void HostPlant::observe(program::ProgramRecord& record) const {
  for (const auto& m : remote_->finish(samples_)) record.put_metric(m.key, m.label, m.value, m.unit, m.decimals);
}

std::vector<host::Metric> PlantRobot::metrics() const {
  program::ProgramRecord record;
  plant_->observe(record);
  std::vector<host::Metric> out;
  for (const auto& m : record.metrics) {
    out.push_back(host::Metric{m.key, m.label, m.unit, static_cast<std::uint8_t>(std::clamp(m.decimals, 0, 12)), m.value});
  }
  return out;
}

}  // namespace t800emu::app
