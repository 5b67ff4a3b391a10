#pragma once
// The robot's side of the host link (`t800emu plant --connect`, and the tests' plants): it
// answers each request with the sensors at the instant asked, holding each torque from the
// instant its outputs frame gives. The emulator sends every frame in emulated-time order, so
// the robot only ever integrates forward; a frame that goes back in time is refused.
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "emulator/host/connection.hpp"
#include "emulator/host/frame.hpp"

namespace t800emu::host {

// A robot simulator as the client drives it.
class RobotSide {
 public:
  virtual ~RobotSide() = default;
  virtual Hello hello() const = 0;                    // its robot, joints, counts, period, precision
  virtual void advance_to(std::int64_t t_ps) = 0;     // integrate up to t with the torque held
  virtual void sample(std::span<double> values) = 0;  // the sensors now (hello().sample_values)
  virtual void apply(std::span<const double> outputs) = 0;  // from now on
  virtual std::vector<Metric> metrics() const { return {}; }  // over the run, sent at its end
};

struct PlantRun {
  std::uint64_t periods = 0;   // samples answered
  std::uint64_t outputs = 0;   // torque messages applied
  bool completed = false;      // the emulator said bye (else it failed: the error is thrown)
};

// Hello each way, then requests and outputs until the emulator's bye. Throws ProtocolError
// (after refusing the emulator) for a bad frame, PeerClosed if the emulator went away or
// reported an error, std::runtime_error for a hello it cannot serve.
PlantRun run_plant(Connection& connection, RobotSide& robot, std::chrono::milliseconds timeout);

}  // namespace t800emu::host
