// libFuzzer harness for a whole, tiny run: parse the bytes as a topology and, when they parse,
// emulate one control period with a 10 ms bound. Input errors are TopologyError, emulation
// failures (deadlock, time bound, a failing process) are EmulationError; anything else, or a
// crash, sanitizer report, leak or hang, is a bug. The topology harness (topology_fuzz.cpp)
// explores the parser much faster; this one reaches the network builder and the programs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "emulator/net/topology.hpp"
#include "emulator/session/scenario.hpp"
#include "occam_kernels/programs/shipped.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const t800emu::net::Topology topology = t800emu::net::parse_topology(text, "fuzz.top");
    static const t800emu::session::Registry registry = [] {
      t800emu::session::Registry r;
      t800emu::kernels::register_shipped(r);
      return r;
    }();
    const t800emu::session::Scenario scenario{topology,
                                              {{"periods", "1", {"fuzz"}, {"fuzz"}}, {"max.time.s", "0.01", {"fuzz"}, {"fuzz"}}}};
    (void)t800emu::session::run(registry, scenario);
  } catch (const t800emu::net::TopologyError&) {
  } catch (const t800emu::session::EmulationError&) {
  }
  return 0;
}
