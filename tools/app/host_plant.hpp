#pragma once
// The two ends of the host link as the command line builds them (docs/host-protocol.md):
// `serve`'s plant, which forwards the environment's calls across TCP, and `plant --connect`'s
// robot, the controller's own plant answering them. Both describe the run with the same hello,
// so a plant built for another run is refused at the start.
#include <memory>

#include "emulator/host/plant_client.hpp"
#include "emulator/host/remote_plant.hpp"
#include "emulator/program/controller.hpp"

namespace t800emu::app {

// What both ends say about a run: the robot (PARAM robot, or the controller's name for one
// with a single robot), joints, counts, period and precision.
host::Hello run_hello(const program::Controller& controller, const program::ParameterValues& values,
                      const program::ControllerShape& shape, double period_s);

// The plant behind the host link: each environment call becomes a frame. It owns the
// connection's emulator side; `observe` ends the conversation and reports the plant's metrics.
class HostPlant final : public program::Plant {
 public:
  HostPlant(std::unique_ptr<host::RemotePlant> remote, bool ideal);
  bool ideal_timing() const override { return ideal_; }
  void advance_to(sim::Time t) override { now_ = t; }
  void sample(std::span<double> values) override;
  void hold(std::span<const double> outputs) override;
  void observe(program::ProgramRecord& record) const override;

  host::RemotePlant& remote() { return *remote_; }

 private:
  std::unique_ptr<host::RemotePlant> remote_;
  bool ideal_;
  sim::Time now_;
  std::uint64_t samples_ = 0, outputs_ = 0;
};

// The controller's own plant on the robot's side of the link.
class PlantRobot final : public host::RobotSide {
 public:
  PlantRobot(std::unique_ptr<program::Plant> plant, host::Hello hello) : plant_(std::move(plant)), hello_(std::move(hello)) {}
  host::Hello hello() const override { return hello_; }
  void advance_to(std::int64_t t_ps) override { plant_->advance_to(sim::Time::at(sim::Duration::ps(t_ps))); }
  void sample(std::span<double> values) override { plant_->sample(values); }
  void apply(std::span<const double> outputs) override { plant_->hold(outputs); }
  std::vector<host::Metric> metrics() const override;

 private:
  std::unique_ptr<program::Plant> plant_;
  host::Hello hello_;
};

}  // namespace t800emu::app
