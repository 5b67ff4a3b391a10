#include "emulator/host/plant_client.hpp"

#include <vector>

#include <fmt/format.h>

namespace t800emu::host {

namespace {

[[noreturn]] void refuse(Connection& c, ErrorCode code, const std::string& why) {
  const ProtocolError fault(code, why);
  c.refuse(fault);
  throw fault;
}

Frame receive(Connection& c, std::chrono::milliseconds timeout) {
  try {
    return c.receive(timeout);
  } catch (const ProtocolError& e) {
    c.refuse(e);
    throw;
  }
}

}  // namespace

PlantRun run_plant(Connection& c, RobotSide& robot, std::chrono::milliseconds timeout) {
  const Hello mine = robot.hello();
  c.send(mine, timeout);
  const Frame first = receive(c, timeout);
  if (const auto* e = std::get_if<Error>(&first)) {
    c.close();
    throw PeerClosed(fmt::format("the emulator refused the plant ({}): {}", name_of(e->code), e->text));
  }
  const auto* theirs = std::get_if<Hello>(&first);
  if (theirs == nullptr || theirs->role != Role::emulator) refuse(c, ErrorCode::out_of_order, "the emulator's first frame is not its hello");
  if (theirs->version != kProtocolVersion) {
    refuse(c, ErrorCode::version, fmt::format("the emulator speaks protocol version {}, this plant {}", theirs->version, kProtocolVersion));
  }
  PlantRun run;
  std::vector<double> sensors(mine.sample_values);
  std::int64_t now = 0;
  auto advance = [&](std::int64_t t, std::string_view frame) {
    if (t < now) refuse(c, ErrorCode::out_of_order, fmt::format("a {} frame at {} ps, before the last at {} ps", frame, t, now));
    robot.advance_to(t);
    now = t;
  };
  for (;;) {
    Frame f = receive(c, timeout);
    if (const auto* q = std::get_if<Request>(&f)) {
      if (q->period != run.periods) refuse(c, ErrorCode::out_of_order, fmt::format("a request for period {} where {} was next", q->period, run.periods));
      advance(q->emulated_ps, "request");
      robot.sample(sensors);
      c.send(Sample{q->period, sensors}, timeout);
      ++run.periods;
    } else if (const auto* o = std::get_if<Outputs>(&f)) {
      if (o->period >= run.periods) refuse(c, ErrorCode::out_of_order, fmt::format("outputs for period {}, whose sample was not asked for", o->period));
      if (o->values.size() != mine.output_values) {
        refuse(c, ErrorCode::mismatch, fmt::format("outputs of {} values, the plant takes {}", o->values.size(), mine.output_values));
      }
      advance(o->emulated_ps, "outputs");
      robot.apply(o->values);
      ++run.outputs;
    } else if (const auto* b = std::get_if<Bye>(&f)) {
      (void)b;
      for (const Metric& m : robot.metrics()) c.send(m, timeout);
      c.send(Bye{run.periods}, timeout);
      c.close();
      run.completed = true;
      return run;
    } else if (const auto* e = std::get_if<Error>(&f)) {
      c.close();
      throw PeerClosed(fmt::format("the emulator stopped the run ({}): {}", name_of(e->code), e->text));
    } else {
      refuse(c, ErrorCode::out_of_order, "a hello or metric frame from the emulator during the run");
    }
  }
}

}  // namespace t800emu::host
