// t800emu-bench: how fast the emulator runs, and whether its memory stays flat, measured on
// purpose (not a test).
//
//   t800emu-bench [--periods N] [TOPOLOGY...]   emulate N control periods of each topology
//                                                (default: the embedded case study); print
//                                                periods per wall second, the ratio to real
//                                                time, peak memory, kernel events a period (in
//                                                brackets those of links) and link messages a
//                                                period
//   t800emu-bench --soak N [--every K] [TOPOLOGY] one run of N periods, stopped every K periods
//                                                (default N/10) to print the resident memory:
//                                                flat if nothing accumulates per period
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/session/scenario.hpp"
#include "occam_kernels/programs/shipped.hpp"
#include "tools/app/default_topology.hpp"

using namespace t800emu;

namespace {

bool parse_count(const char* text, std::uint64_t& value) {
  const std::string s(text);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc{} && end == s.data() + s.size() && value > 0;
}

net::Topology load(const std::string& file) {
  return file.empty() ? net::parse_topology(app::default_topology_text(), app::kDefaultTopologyName)
                      : net::load_topology(file);
}

double megabytes(long bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

// Resident set now, from /proc/self/statm (pages), and the peak so far (getrusage, KiB).
long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}
long peak_resident_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss * 1024;
}

// Besides the speed, what each period costs the host: kernel events (of which link events) and
// link messages, which do not depend on the load.
int speed(const session::Registry& registry, std::uint64_t periods, const std::vector<std::string>& files) {
  fmt::print("{:<34} {:>8} {:>11} {:>12} {:>9} {:>15} {:>10}\n", "topology", "periods", "periods/s", "x real time",
             "peak RSS", "events/period", "link msgs");
  for (const auto& f : files) {
    session::HostCounters c;
    session::Scenario scenario{load(f), {{"periods", std::to_string(periods), {"command line"}, {"command line"}}}, false, &c};
    const auto start = std::chrono::steady_clock::now();
    const report::RunSummary s = session::run(registry, scenario);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(s.periods) / wall;
    const double n = s.periods > 0 ? static_cast<double>(s.periods) : 1.0;
    fmt::print("{:<34} {:>8} {:>11.0f} {:>11.0f}x {:>6.0f} MB {:>7.0f} ({:>5.0f}) {:>10.1f}\n",
               f.empty() ? "single.top (embedded)" : f, s.periods, rate, s.emulated_s / wall,
               megabytes(peak_resident_bytes()), static_cast<double>(c.kernel_events) / n,
               static_cast<double>(c.link_kernel_events) / n, static_cast<double>(c.link_messages) / n);
  }
  return 0;
}

// One network, run to successive time limits: the program, its channels and coroutine frames
// live for the whole run, so whatever a period leaves behind adds up between the samples.
// Settings are the defaults (REAL32, trig once, parameters as VAL) with the topology's
// PARAM period.us, as the shipped topologies use.
int soak(const session::Registry& registry, std::uint64_t periods, std::uint64_t every, const std::string& file) {
  const session::Scenario scenario{load(file), {{"periods", std::to_string(periods), {"command line"}, {"command line"}}}};
  session::Session run(registry, scenario);
  net::Network& network = run.network();
  const auto period_ps = static_cast<std::int64_t>(run.period_s() * 1e12 + 0.5);

  fmt::print("soak: {} - {} periods of {} us, a sample every {} periods\n",
             file.empty() ? "single.top (embedded)" : file, periods, period_ps / 1'000'000, every);
  fmt::print("{:>12} {:>14} {:>12} {:>14} {:>10}\n", "periods", "emulated s", "RSS", "peak RSS", "wall s");
  const auto start = std::chrono::steady_clock::now();
  auto sample = [&] {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("{:>12} {:>14.3f} {:>9.1f} MB {:>11.1f} MB {:>10.1f}\n", run.record().periods,
               network.kernel().now().since_start().as_s(), megabytes(resident_bytes()),
               megabytes(peak_resident_bytes()), wall);
    std::fflush(stdout);
  };
  sample();
  for (std::uint64_t done = every;; done += every) {
    // A little past the K-th period's start, so that period has been recorded.
    const auto limit = sim::Time::at(sim::Duration::ps(static_cast<std::int64_t>(done) * period_ps + period_ps / 2));
    const sim::Kernel::Outcome outcome = run.advance(limit);
    sample();
    if (outcome == sim::Kernel::Outcome::finished) return 0;
    if (outcome != sim::Kernel::Outcome::time_limit) {
      fmt::print(stderr, "soak: the emulation stopped early (deadlock or stop) at {}\n", network.kernel().now());
      return 1;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t periods = 200'000, soak_periods = 0, every = 0;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::uint64_t* value = a == "--periods" ? &periods : a == "--soak" ? &soak_periods : a == "--every" ? &every : nullptr;
    if (value) {
      if (i + 1 >= argc || !parse_count(argv[++i], *value)) {
        fmt::print(stderr, "t800emu-bench: {} needs a whole number above 0\n", a);
        return 2;
      }
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) files.push_back("");
  session::Registry registry;
  kernels::register_shipped(registry);
  try {
    if (soak_periods > 0) {
      if (files.size() != 1) {
        fmt::print(stderr, "t800emu-bench: --soak takes one topology\n");
        return 2;
      }
      return soak(registry, soak_periods, every > 0 ? every : std::max<std::uint64_t>(soak_periods / 10, 1), files[0]);
    }
    return speed(registry, periods, files);
  } catch (const std::exception& e) {
    fmt::print(stderr, "t800emu-bench: {}\n", e.what());
    return 1;
  }
}
