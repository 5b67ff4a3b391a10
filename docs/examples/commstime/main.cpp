// commstime [TOPOLOGY] [--format json]: runs COMMSTIME through t800emu's session API and prints
// the same report `t800emu run` prints. Exit codes as t800emu's: 1 emulation error, 2 input error.
#include <cstdio>
#include <exception>
#include <string>

#include "commstime.hpp"
#include "emulator/report/run_summary.hpp"
#include "emulator/session/scenario.hpp"

namespace {
// One T800-20 with on-chip RAM; the processes at low priority, as COMMSTIME usually runs.
const char* kDefault = "NODE cpu : T800 SPEED 20 MEMORY onchip\nPROGRAM commstime\nPLACE commstime ON cpu PRIORITY low\n";
}  // namespace

int main(int argc, char** argv) {
  using namespace t800emu;
  std::string file, format = "text";
  std::vector<program::ParameterSetting> settings;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--format" && i + 1 < argc) format = argv[++i];
    else if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {  // --iterations=1000, --delta=PAR
      const auto eq = a.find('=');
      settings.push_back({a.substr(2, eq - 2), a.substr(eq + 1), {"command line"}, {"command line"}});
    } else file = a;
  }
  session::Registry registry;
  commstime::register_program(registry);
  try {
    net::Topology topology = file.empty() ? net::parse_topology(kDefault, "commstime (embedded)") : net::load_topology(file);
    const report::RunSummary r = session::run(registry, session::Scenario{std::move(topology), settings});
    const std::string text = format == "json" ? report::format_json(r) : report::format_text(r);
    std::fwrite(text.data(), 1, text.size(), stdout);
  } catch (const net::TopologyError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const session::EmulationError& e) {
    std::fprintf(stderr, "commstime: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "commstime: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
