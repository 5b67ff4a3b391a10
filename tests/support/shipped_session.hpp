#pragma once
// Tests run scenarios through the session API with the shipped registry, as the command does.
#include <string>
#include <utility>
#include <vector>

#include "emulator/session/scenario.hpp"
#include "occam_kernels/programs/shipped.hpp"

namespace t800emu::test {

inline const session::Registry& shipped() {
  static const session::Registry registry = [] {
    session::Registry r;
    kernels::register_shipped(r);
    return r;
  }();
  return registry;
}

inline program::ParameterSetting setting(std::string name, std::string value) {
  return {std::move(name), std::move(value), {"command line"}, {"command line"}};
}

inline report::RunSummary run(net::Topology topology, std::vector<program::ParameterSetting> settings = {},
                              session::HostCounters* counters = nullptr, bool detailed_links = false) {
  return session::run(shipped(), session::Scenario{std::move(topology), std::move(settings), detailed_links, counters});
}

}  // namespace t800emu::test
