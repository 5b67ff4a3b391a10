// libFuzzer harness for the topology parser (docs/reliability.md, "Fuzzing").
// Any byte string must either parse or throw TopologyError; anything else (another exception,
// a crash, a sanitizer report, a leak, a hang past -timeout) is a bug. Built by the fuzz preset:
//   cmake --preset fuzz && cmake --build build/fuzz --target topology_fuzz
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "emulator/net/topology.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const t800emu::net::Topology topology = t800emu::net::parse_topology(text, "fuzz.top");
    // A parsed topology keeps the promises the network builder relies on.
    if (topology.nodes.empty() || topology.program.empty()) __builtin_trap();
    for (const auto& place : topology.places) {
      if (topology.find_node(place.node) == nullptr) __builtin_trap();
    }
    for (const auto& connect : topology.connects) {
      const bool to_host = connect.to.node == t800emu::net::kHostNode;
      if (topology.find_node(connect.from.node) == nullptr || (!to_host && topology.find_node(connect.to.node) == nullptr)) {
        __builtin_trap();
      }
      if (connect.from.link < 0 || connect.from.link > 3 || connect.to.link < 0 || connect.to.link > 3) {
        __builtin_trap();
      }
    }
  } catch (const t800emu::net::TopologyError& e) {
    // Every message names the file and says "error:".
    if (std::string_view(e.what()).substr(0, 9) != "fuzz.top:") __builtin_trap();
  }
  return 0;
}
