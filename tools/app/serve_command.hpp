#pragma once
// `t800emu serve TOPOLOGY --listen ADDRESS` and `t800emu plant TOPOLOGY --connect ADDRESS`:
// the emulated network and the robot in two processes, closed across the host link
// (docs/host-protocol.md, docs/real-time.md).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/host/connection.hpp"
#include "emulator/host/pacing.hpp"
#include "emulator/host/remote_plant.hpp"
#include "emulator/session/scenario.hpp"

namespace t800emu::app {

struct ServeOptions {
  host::Endpoint listen;
  host::Pacing pacing = host::Pacing::lockstep;
  std::uint64_t clients = 1;   // runs to serve before exiting; 0: until Ctrl-C
  bool stop_on_fault = false;  // exit 1 at the first client whose run fails, instead of serving on
  bool json = false;           // each report as JSON
  host::Timeouts timeouts;
  std::chrono::milliseconds accept_poll{200};  // how often the stop flag is looked at while waiting
};

// Serves runs of `scenario` one client at a time: each run's report on stdout (a run a faulty
// plant ended: the report of its periods so far, with a warning saying why), a log on stderr. Returns the exit code: 0 when the clients asked for were served (a faulty client is
// logged and the next awaited), 1 with stop_on_fault after a failed run, 2 if it cannot listen,
// 130 when `stop` was set (Ctrl-C) — a run in progress is then ended with an error frame to its
// plant and its report up to the stop printed, marked as stopped.
int serve(const session::Registry& registry, const session::Scenario& scenario, const ServeOptions& options,
          const std::atomic<bool>& stop);

struct PlantOptions {
  host::Endpoint connect;
  std::chrono::milliseconds timeout{5000};
};

// Runs the controller's own plant for `scenario` against a serving emulator; prints the
// plant's side (periods, outputs, metrics) on stdout. Returns 0 when the run completed, 1 when
// the emulator stopped it or went away, 2 if it cannot connect or the scenario is bad.
int plant(const session::Registry& registry, const session::Scenario& scenario, const PlantOptions& options);

}  // namespace t800emu::app
