#include "emulator/occam2run/console_run.hpp"

#include <fmt/format.h>

#include "emulator/occam/environment.hpp"
#include "emulator/sim/process_error.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::occam2run {

namespace {

// The program's console: ideal devices, taking no emulated time. The keyboard gives its bytes,
// then 255 for ever; screen and error collect what the program outputs.
sim::Task keyboard(occam::Process& p, ByteChannel& c, const std::string& input) {
  for (std::size_t i = 0;; ++i) {
    const std::uint8_t b = i < input.size() ? static_cast<std::uint8_t>(input[i]) : 255;
    co_await c.out(p, &b, 1);
  }
}
sim::Task sink(occam::Process& p, ByteChannel& c, std::string& out) {
  for (;;) {
    std::uint8_t b = 0;
    co_await c.in(p, &b, 1);
    out.push_back(static_cast<char>(b));
  }
}

}  // namespace

ConsoleRun run_on_console(Interpreter& program, const ConsoleSettings& settings) {
  ConsoleRun r;
  sim::Kernel kernel;
  t800::Processor cpu(kernel, "T800", settings.clock, settings.memory);
  occam::Environment console(kernel, "console");
  ByteChannel kb("keyboard", 1), screen("screen", 1), error("error", 1);
  occam::Process& kb_device = console.create("keyboard", occam::Priority::low);
  console.start(kb_device, keyboard(kb_device, kb, settings.keyboard));
  occam::Process& screen_device = console.create("screen", occam::Priority::low);
  console.start(screen_device, sink(screen_device, screen, r.screen));
  occam::Process& error_device = console.create("error", occam::Priority::low);
  console.start(error_device, sink(error_device, error, r.error));
  // The frames go before the channels and strings they use, however the run ends.
  struct Unwind {
    sim::Kernel& k;
    ~Unwind() { k.destroy_unfinished(); }
  } unwind{kernel};
  program.observe_timer_reads(settings.timer_observer);
  program.start(cpu, settings.priority, settings.compile, {&kb, &screen, &error});
  try {
    const sim::Time limit = settings.max_time_s
                                ? sim::Time::zero() + sim::Duration::ps(static_cast<std::int64_t>(*settings.max_time_s * 1e12))
                                : sim::Time::max();
    const auto outcome = kernel.run(limit);
    r.ended = cpu.processes().empty();
    if (!r.ended) {
      std::string blocked;
      for (const occam::Process* p : cpu.processes()) {
        blocked += fmt::format("\n  {} ({}): {} {}", p->name(), program.whereabouts(*p), occam::to_string(p->wait_state().kind),
                               p->wait_state().describe());
      }
      r.failure = outcome == sim::Kernel::Outcome::time_limit
                      ? fmt::format("stopped at the time bound of {} s emulated (--max-time) before the program ended:{}",
                                    *settings.max_time_s, blocked)
                      : fmt::format("deadlock at {}: every process of the program is blocked:{}", kernel.now(), blocked);
    }
  } catch (const sim::ProcessError& e) {
    if (e.internal()) throw;
    try {
      std::rethrow_exception(e.cause());
    } catch (const RunError& x) {
      r.failure = x.what();
    } catch (const std::exception& x) {
      r.failure = fmt::format("process {}: {}", e.process(), x.what());
    }
  }
  r.emulated = kernel.now() - sim::Time::zero();
  r.busy = cpu.busy();
  r.cycles = cpu.clock().cycles_in(r.emulated);
  r.speed = cpu.clock().grade();
  program.observe_timer_reads({});
  return r;
}

}  // namespace t800emu::occam2run
