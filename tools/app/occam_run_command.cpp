#include "tools/app/occam_run_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/console_run.hpp"
#include "tools/app/atomic_file.hpp"
#include "tools/app/number_text.hpp"

namespace t800emu::app {

namespace {

constexpr int kOk = 0, kProgramFailed = 1, kUsageError = 2;

struct Options {
  std::string file;
  occam::Priority priority = occam::Priority::low;
  std::string speed = "20";
  bool external = false;
  int wait = 0;
  // A program that never ends (a loop with no way out) stops here, as a failure: 100 s of
  // emulated time, minutes of T800 work, where the shipped programs take milliseconds.
  std::optional<double> max_time_s = 100.0;
  std::string report;
};

[[noreturn]] void usage(const std::string& what) { throw std::invalid_argument(what); }

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& i, std::string_view name) -> std::string {
    if (i + 1 >= argc) usage(fmt::format("{} needs a value", name));
    return argv[++i];
  };
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--priority") {
      const std::string v = value(i, a);
      if (v == "low") o.priority = occam::Priority::low;
      else if (v == "high") o.priority = occam::Priority::high;
      else usage(fmt::format("--priority '{}': expected low or high", v));
    } else if (a == "--speed") {
      o.speed = value(i, a);
      if (!t800::Clock::from_speed_grade(o.speed)) usage(fmt::format("--speed '{}': expected 17.5, 20, 22.5, 25, 30 or 35 (MHz)", o.speed));
    } else if (a == "--memory") {
      const std::string v = value(i, a);
      if (v == "onchip") o.external = false;
      else if (v == "external") o.external = true;
      else usage(fmt::format("--memory '{}': expected onchip or external", v));
    } else if (a == "--wait") {
      const std::string v = value(i, a);
      double n = -1;
      if (parse_real(v, n) != NumberText::ok || n != std::floor(n) || n < 0 || n > t800::facts::max_wait_states) {
        usage(fmt::format("--wait '{}': expected wait states 0 to {}", v, t800::facts::max_wait_states));
      }
      o.wait = static_cast<int>(n);
    } else if (a == "--max-time") {
      const std::string v = value(i, a);
      double s = -1;
      if (parse_real(v, s) != NumberText::ok || !(s > 0) || s > 1e6) {
        usage(fmt::format("--max-time '{}': expected seconds of emulated time, > 0", v));
      }
      o.max_time_s = s;
    } else if (a == "--report") {
      o.report = value(i, a);
    } else if (!a.empty() && a[0] == '-') {
      usage(fmt::format("{} is not an option of run FILE.occ (docs/occam.md: --priority, --speed, --memory, --wait, --max-time, --report)", a));
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      usage(fmt::format("run takes one occam file, got '{}' too", a));
    }
  }
  if (o.file.empty()) usage("run needs an occam file");
  if (o.wait > 0 && !o.external) usage("--wait needs --memory external (on-chip memory has no wait states)");
  return o;
}

// The summary's per-process time: one line for each place processes start, in source order,
// then what the processor did outside their code (each started PAR branch's endp).
template <class Share>
void print_process_times(const occam2::FileSet& files, const std::vector<occam2run::ProcessTime>& times, const t800::Clock& clock,
                         Share share, sim::Duration busy) {
  std::size_t where_width = 0, name_width = 0;
  std::vector<std::string> wheres;
  std::uint64_t sum = 0;
  for (const occam2run::ProcessTime& p : times) {
    wheres.push_back(files.where(p.at));
    where_width = std::max(where_width, wheres.back().size());
    name_width = std::max(name_width, p.name.size());
    sum += p.cycles;
  }
  fmt::print(stderr, "t800emu: CPU time of each process, by where it starts (% of the emulated time):\n");
  for (std::size_t i = 0; i < times.size(); ++i) {
    const occam2run::ProcessTime& p = times[i];
    const double us = clock.cycles(p.cycles).as_us();
    fmt::print(stderr, "t800emu:   {:<{}}  {:<{}}  {:>7} {:<9}  {:>14.3f} us  {:5.1f}%\n", wheres[i], where_width, p.name, name_width,
               p.instances, p.instances == 1 ? "process" : "processes", us, 100.0 * share(us));
  }
  const sim::Duration own = clock.cycles(sum);
  if (busy > own) {
    const double us = (busy - own).as_us();
    fmt::print(stderr, "t800emu:   {:<{}}  {:>14.3f} us  {:5.1f}%\n", "the started PAR branches' endp (no process's code)",
               where_width + name_width + 21, us, 100.0 * share(us));
  }
}

}  // namespace

bool is_occam_file(std::string_view path) { return path.size() > 4 && path.substr(path.size() - 4) == ".occ"; }

int occam_run_command(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "t800emu: error: {}\n", e.what());
    return kUsageError;
  }
  std::optional<occam2::Compilation> compilation;
  std::optional<occam2run::Interpreter> interpreter;
  try {
    compilation.emplace(occam2::compile_file(o.file));
    interpreter.emplace(*compilation);
  } catch (const occam2::CompileError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kUsageError;
  }
  AtomicFile report;
  if (!o.report.empty()) {
    std::string error;
    if (!report.open(o.report, error)) {
      fmt::print(stderr, "t800emu: error: cannot write {}: {}\n", o.report, error);
      return kUsageError;
    }
  }
  occam2run::ConsoleSettings settings;
  settings.keyboard.assign(std::istreambuf_iterator<char>(std::cin), {});
  settings.priority = o.priority;
  settings.clock = *t800::Clock::from_speed_grade(o.speed);
  settings.memory = o.external ? t800::MemoryConfig::external(o.wait) : t800::MemoryConfig::onchip();
  settings.max_time_s = o.max_time_s;
  const occam2run::ConsoleRun r = occam2run::run_on_console(*interpreter, settings);
  std::fwrite(r.screen.data(), 1, r.screen.size(), stdout);
  std::fflush(stdout);
  std::fwrite(r.error.data(), 1, r.error.size(), stderr);

  const double t_us = r.emulated.as_us();
  const double busy_us = r.busy.as_us();
  fmt::print(stderr, "t800emu: {}: {} on one T800-{} ({} memory{}), {} priority\n", o.file, r.failure.empty() ? "ended" : "failed",
             r.speed, o.external ? "external" : "on-chip", o.external ? fmt::format(", {} wait states", o.wait) : "",
             occam::to_string(o.priority));
  fmt::print(stderr, "t800emu: emulated time {:.3f} us ({} cycles), processor busy {:.3f} us ({:.1f}%)\n", t_us, r.cycles, busy_us,
             t_us > 0 ? 100.0 * busy_us / t_us : 0.0);
  const t800::Clock clock = *t800::Clock::from_speed_grade(r.speed);
  const auto share = [&](double us) { return t_us > 0 ? us / t_us : 0.0; };
  print_process_times(compilation->files, r.processes, clock, share, r.busy);
  if (!r.failure.empty()) fmt::print(stderr, "t800emu: {}\n", r.failure);
  if (!o.report.empty()) {
    nlohmann::ordered_json j;
    j["program"] = o.file;
    j["ended"] = r.failure.empty();
    if (!r.failure.empty()) j["failure"] = r.failure;
    j["speed_mhz"] = r.speed;
    j["memory"] = o.external ? "external" : "onchip";
    j["wait_states"] = o.wait;
    j["priority"] = occam::to_string(o.priority);
    j["emulated_us"] = t_us;
    j["cycles"] = r.cycles;
    j["busy_us"] = busy_us;
    j["utilisation"] = t_us > 0 ? busy_us / t_us : 0.0;
    nlohmann::ordered_json processes = nlohmann::ordered_json::array();
    for (const occam2run::ProcessTime& p : r.processes) {
      const double us = clock.cycles(p.cycles).as_us();
      processes.push_back({{"process", p.name},
                           {"at", compilation->files.where(p.at)},
                           {"instances", p.instances},
                           {"cycles", p.cycles},
                           {"cpu_us", us},
                           {"share", share(us)}});
    }
    j["processes"] = std::move(processes);
    report.write(j.dump(2) + "\n");
    std::string why;
    if (!report.commit(why)) {
      fmt::print(stderr, "t800emu: error: cannot write {}: {}\n", o.report, why);
      return kUsageError;
    }
  }
  return r.failure.empty() ? kOk : kProgramFailed;
}

}  // namespace t800emu::app
