// t800emu-bench: how fast the emulator runs, measured on purpose (not a test).
// For each topology given (default: the embedded case study) it emulates N control periods,
// and prints emulated periods per wall second, the ratio to real time, and peak memory.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "emulator/net/topology.hpp"
#include "tools/app/run.hpp"

using namespace t800emu;

int main(int argc, char** argv) {
  std::uint64_t periods = 200'000;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--periods" && i + 1 < argc) periods = std::strtoull(argv[++i], nullptr, 10);
    else files.push_back(a);
  }
  if (files.empty()) files.push_back("");
  fmt::print("{:<34} {:>10} {:>14} {:>12} {:>11}\n", "topology", "periods", "periods/s", "x real time", "peak RSS");
  for (const auto& f : files) {
    try {
      const net::Topology t = f.empty() ? net::parse_topology(app::default_topology_text(), app::kDefaultTopologyName)
                                        : net::load_topology(f);
      app::RunOptions o;
      o.periods = periods;
      const auto start = std::chrono::steady_clock::now();
      const report::RunSummary s = app::run_topology(t, o);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rusage ru{};
      getrusage(RUSAGE_SELF, &ru);
      const double rate = static_cast<double>(s.periods) / wall;
      fmt::print("{:<34} {:>10} {:>14.0f} {:>11.0f}x {:>8} MB\n", f.empty() ? "single.top (embedded)" : f, s.periods, rate,
                 s.emulated_s / wall, ru.ru_maxrss / 1024);
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}: {}\n", f, e.what());
      return 1;
    }
  }
  return 0;
}
