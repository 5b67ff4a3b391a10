#include "program_run.hpp"

#include <exception>
#include <optional>
#include <sstream>

#include <catch2/catch.hpp>

#include "emulator/occam/environment.hpp"
#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/interpreter.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/sim/process_error.hpp"
#include "emulator/t800/processor.hpp"

namespace occam2run_test {

namespace {

using namespace t800emu;

// The console, as `t800emu run` has it: ideal devices that take no emulated time.
sim::Task keyboard_device(occam::Process& p, occam2run::ByteChannel& c, const std::string& input) {
  for (std::size_t i = 0;; ++i) {
    const std::uint8_t b = i < input.size() ? static_cast<std::uint8_t>(input[i]) : 255;
    co_await c.out(p, &b, 1);
  }
}
sim::Task sink_device(occam::Process& p, occam2run::ByteChannel& c, std::string& out) {
  for (;;) {
    std::uint8_t b = 0;
    co_await c.in(p, &b, 1);
    out.push_back(static_cast<char>(b));
  }
}

// out.int in occam, written for the tests: n in decimal, '-' first if negative. The digits come
// from the value made non-positive, so MOSTNEG INT needs no special case (x \ 10 has the sign
// of x, / truncates towards zero).
constexpr const char* kPrelude =
    "PROC out.int (VAL INT n, CHAN OF BYTE out)\n"
    "  [10]BYTE d:\n"
    "  INT k, r:\n"
    "  SEQ\n"
    "    IF\n"
    "      n < 0\n"
    "        SEQ\n"
    "          out ! '-'\n"
    "          r := n\n"
    "      TRUE\n"
    "        r := -n\n"
    "    k := 0\n"
    "    WHILE (r < 0) OR (k = 0)\n"
    "      SEQ\n"
    "        d[k] := BYTE ((INT '0') - (r \\ 10))\n"
    "        r := r / 10\n"
    "        k := k + 1\n"
    "    WHILE k > 0\n"
    "      SEQ\n"
    "        k := k - 1\n"
    "        out ! d[k]\n"
    ":\n";

std::string indented(const std::string& text, int spaces) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) out += std::string(static_cast<std::size_t>(spaces), ' ') + line + "\n";
  return out;
}

}  // namespace

Run run_source(const std::string& source, Priority priority, const std::string& keyboard) {
  Run r;
  sim::Kernel kernel;
  t800::Processor cpu(kernel, "T800", t800::Clock::mhz20());
  occam::Environment console(kernel, "console");
  occam2run::ByteChannel kb("keyboard", 1), screen("screen", 1), error("error", 1);
  // After the processor and the channels: the interpreter's contexts refer to both, so they go
  // first (and the suspended frames before them: destroy_unfinished below).
  occam2::Compilation compilation = occam2::compile_text("t.occ", source);
  std::optional<occam2run::Interpreter> interpreter;
  interpreter.emplace(compilation);

  occam::Process& kb_device = console.create("keyboard", occam::Priority::low);
  console.start(kb_device, keyboard_device(kb_device, kb, keyboard));
  occam::Process& screen_device = console.create("screen", occam::Priority::low);
  console.start(screen_device, sink_device(screen_device, screen, r.screen));
  occam::Process& error_device = console.create("error", occam::Priority::low);
  console.start(error_device, sink_device(error_device, error, r.error));
  interpreter->start(cpu, priority, t800::CompileOptions{}, {&kb, &screen, &error});
  try {
    kernel.run();
    r.ended = cpu.processes().empty();
    if (!r.ended) r.failure = "deadlock: every process of the program is blocked";
  } catch (const sim::ProcessError& e) {
    try {
      std::rethrow_exception(e.cause());
    } catch (const occam2run::RunError& x) {
      r.failure = x.what();
    } catch (const std::exception& x) {
      r.failure = "process " + e.process() + ": " + x.what();
    }
  } catch (const std::exception& e) {  // the kernel's own: reported, and the frames still destroyed
    r.failure = std::string("kernel: ") + e.what();
  }
  r.busy_cycles = cpu.clock().cycles_in(cpu.busy());
  r.end = kernel.now();
  r.end_cycles = cpu.clock().cycles_in(kernel.now() - sim::Time::zero());
  r.processes = interpreter->process_times();
  r.code_bytes = cpu.memory_use().code_bytes();
  kernel.destroy_unfinished();
  interpreter.reset();
  return r;
}

std::string source_of(const Program& p, bool with_construct, bool with_after) {
  std::string s = kPrelude;
  s += p.top;
  s += "PROC main (CHAN OF BYTE keyboard, screen, error)\n";
  s += indented(p.decls, 2);
  s += "  SEQ\n    SKIP\n";
  s += indented(p.setup, 4);
  if (with_construct) s += indented(p.construct, 4);
  if (with_after) s += indented(p.after, 4);
  s += ":\n";
  return s;
}

Run run_with_output(const Program& p, Priority priority) {
  const Run r = run_source(source_of(p, true, true), priority);
  INFO(source_of(p, true, true));
  INFO("failure: " << r.failure);
  CHECK(r.ended);
  return r;
}

std::int64_t construct_cycles(const Program& p, Priority priority) {
  const Run with = run_source(source_of(p, true, false), priority);
  const Run without = run_source(source_of(p, false, false), priority);
  INFO(source_of(p, true, false));
  INFO("with the construct: " << with.failure << ", without: " << without.failure);
  CHECK(with.ended);
  CHECK(without.ended);
  return static_cast<std::int64_t>(with.busy_cycles) - static_cast<std::int64_t>(without.busy_cycles);
}

std::string print(const std::string& e) { return "out.int (" + e + ", screen)\nscreen ! ' '\n"; }

void check_value(const Program& p, const std::string& printed, Priority priority) {
  INFO(p.top << p.setup << p.construct);
  CHECK(run_with_output(p, priority).screen == printed);
}

void check_cycles(const Program& p, std::int64_t cycles, Priority priority) {
  INFO(p.top << p.setup << p.construct);
  CHECK(construct_cycles(p, priority) == cycles);
}

void check(const Program& p, const std::string& printed, std::int64_t cycles, Priority priority) {
  check_value(p, printed, priority);
  check_cycles(p, cycles, priority);
}

void check_failure_of(const std::string& text, const std::string& failure) {
  const Run r = run_source(text);
  INFO(text);
  CHECK_FALSE(r.ended);
  CHECK(r.failure == failure);
}

}  // namespace occam2run_test
