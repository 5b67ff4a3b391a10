#include "emulator/occam2run/console_run.hpp"

#include <fmt/format.h>

#include "emulator/occam2run/console.hpp"
#include "emulator/sim/process_error.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::occam2run {

ConsoleRun run_on_console(Interpreter& program, const ConsoleSettings& settings) {
  ConsoleRun r;
  sim::Kernel kernel;
  t800::Processor cpu(kernel, "T800", settings.clock, settings.memory);
  Console console(settings.keyboard);
  // The frames go before the channels they use, however the run ends.
  struct Unwind {
    sim::Kernel& k;
    ~Unwind() { k.destroy_unfinished(); }
  } unwind{kernel};
  program.observe_timer_reads(settings.timer_observer);
  program.start(cpu, settings.priority, settings.compile, {&console.keyboard(), &console.screen(), &console.error()});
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
  r.screen = console.screen_output();
  r.error = console.error_output();
  r.emulated = kernel.now() - sim::Time::zero();
  r.busy = cpu.busy();
  r.cycles = cpu.clock().cycles_in(r.emulated);
  r.speed = cpu.clock().grade();
  r.processes = program.process_times();
  program.observe_timer_reads({});
  return r;
}

}  // namespace t800emu::occam2run
