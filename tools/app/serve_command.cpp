#include "tools/app/serve_command.hpp"

#include <cstdio>
#include <optional>

#include <fmt/format.h>

#include "emulator/report/run_summary.hpp"
#include "tools/app/host_plant.hpp"

namespace t800emu::app {

namespace {

void log(const std::string& line) { fmt::print(stderr, "t800emu: serve: {}\n", line); }

void print_report(const report::RunSummary& summary, bool json) {
  const std::string text = json ? report::format_json(summary, report::Detail::full) : report::format_text(summary, report::Detail::full);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

// One client's run, to its report or its failure; false when it failed. The hellos are
// exchanged before the session is built, so a peer that is not a plant for this run costs no
// emulation.
bool serve_client(const session::Registry& registry, session::Scenario scenario, const host::Hello& hello, bool ideal,
                  host::Connection connection, const ServeOptions& options, const std::atomic<bool>& stop) {
  const std::string peer = connection.peer();
  log(fmt::format("{} connected", peer));
  std::unique_ptr<host::RemotePlant> remote;
  try {
    remote = std::make_unique<host::RemotePlant>(std::move(connection), hello, options.pacing, options.timeouts);
  } catch (const std::exception& e) {
    log(fmt::format("{}: refused: {}", peer, e.what()));
    return false;
  }
  HostPlant* host_plant = nullptr;
  scenario.plant_source = [&](const program::Controller&, const program::ParameterValues&, const program::ControllerShape&,
                              double) -> std::unique_ptr<program::Plant> {
    auto p = std::make_unique<HostPlant>(std::move(remote), ideal);
    host_plant = p.get();
    return p;
  };
  // Outlives the try block: a failed run's plant (owned by the session) is told why in the catch.
  std::unique_ptr<session::Session> session;
  try {
    session = std::make_unique<session::Session>(registry, scenario);
    session::Session& run = *session;
    // Stepped a period at a time, so that Ctrl-C is seen between periods.
    const auto period_ps = static_cast<std::int64_t>(run.period_s() * 1e12);
    sim::Time at = run.network().kernel().now();
    while (!stop.load()) {
      at = at + sim::Duration::ps(period_ps);
      if (run.advance(at) != sim::Kernel::Outcome::time_limit || at >= run.time_bound()) break;
    }
    report::RunSummary summary;
    if (stop.load()) {
      if (host_plant != nullptr) host_plant->remote().fail(host::ErrorCode::stopping, "the emulator was stopped (Ctrl-C)");
      summary = run.summary_so_far();
      summary.warnings.push_back(fmt::format("stopped by Ctrl-C after {} of {} periods; the plant's metrics are not in", summary.periods, run.periods()));
      log(fmt::format("{}: stopped after {} periods", peer, summary.periods));
    } else {
      summary = run.finish();
    }
    print_report(summary, options.json);
    const host::Pacer& pacer = host_plant->remote().pacer();
    if (pacer.pacing() == host::Pacing::realtime) {
      log(fmt::format("{}: realtime: {} periods, lag behind the host clock p50 {} us, p99 {} us, max {} us; {} overrun{} (lag > one period)",
                      peer, pacer.requests(), pacer.lag_us(0.5), pacer.lag_us(0.99), pacer.worst_lag_us(), pacer.overruns(),
                      pacer.overruns() == 1 ? "" : "s"));
    }
    if (stop.load()) return false;
    log(fmt::format("{}: run complete, {} periods", peer, summary.periods));
    return true;
  } catch (const net::TopologyError&) {
    throw;  // the scenario itself is bad: no client can fix it
  } catch (const std::exception& e) {
    std::string_view why = e.what();
    while (!why.empty() && why.back() == '\n') why.remove_suffix(1);
    if (host_plant != nullptr) host_plant->remote().fail(host::ErrorCode::failed, std::string(why));
    log(fmt::format("{}: run failed: {}", peer, why));
    // The periods done before the fault keep their report, marked with why the run ended.
    if (session) {
      report::RunSummary summary = session->summary_so_far();
      summary.warnings.push_back(fmt::format("the run ended after {} of {} periods: {}", summary.periods, session->periods(), why));
      print_report(summary, options.json);
    }
    return false;
  }
}

}  // namespace

int serve(const session::Registry& registry, const session::Scenario& scenario, const ServeOptions& options,
          const std::atomic<bool>& stop) {
  // A bad scenario is an input error before anyone connects; the hello is the same for every client.
  const session::ControllerSetup setup = session::controller_setup(registry, scenario);
  const host::Hello hello = run_hello(*setup.controller, setup.values, setup.shape, setup.period_s);
  const bool ideal = setup.values.has("plant.timing") && setup.values.is("plant.timing", "ideal");
  std::unique_ptr<host::Listener> listener;
  try {
    listener = std::make_unique<host::Listener>(options.listen);
  } catch (const std::exception& e) {
    fmt::print(stderr, "t800emu: error: {}\n", e.what());
    return 2;
  }
  log(fmt::format("listening on {} ({}, {})", host::Endpoint{options.listen.address, listener->port()}.text(), scenario.topology.file,
                  options.pacing == host::Pacing::realtime ? "realtime" : "lockstep"));
  std::uint64_t served = 0;
  while (options.clients == 0 || served < options.clients) {
    if (stop.load()) return 130;
    auto connection = listener->accept(options.accept_poll);
    if (!connection) continue;
    const bool ok = serve_client(registry, scenario, hello, ideal, std::move(*connection), options, stop);
    if (stop.load()) return 130;
    ++served;
    if (!ok && options.stop_on_fault) return 1;
  }
  return 0;
}

int plant(const session::Registry& registry, const session::Scenario& scenario, const PlantOptions& options) {
  session::ControllerSetup setup = session::controller_setup(registry, scenario);
  PlantRobot robot(setup.controller->plant(setup.values, setup.period_s), [&] {
    host::Hello h = run_hello(*setup.controller, setup.values, setup.shape, setup.period_s);
    h.role = host::Role::plant;
    return h;
  }());
  std::optional<host::Connection> connection;
  try {
    connection.emplace(host::Connection::connect(options.connect, options.timeout));
  } catch (const std::exception& e) {
    fmt::print(stderr, "t800emu: error: {}\n", e.what());
    return 2;
  }
  host::Connection& c = *connection;
  try {
    const host::PlantRun run = host::run_plant(c, robot, options.timeout);
    std::string out = fmt::format("plant: {} samples taken, {} torque messages applied\n", run.periods, run.outputs);
    for (const auto& m : robot.metrics()) out += fmt::format("{}: {:.{}f} {}\n", m.label, m.value, m.decimals, m.unit);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "t800emu: plant: {}\n", e.what());
    return 1;
  }
}

}  // namespace t800emu::app
