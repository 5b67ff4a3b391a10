#pragma once
// The sweep file, TOML (docs/planning.md): read into a Sweep with every structural error at its
// line and column (syntax, an unknown key, a wrong type, an empty range). Whether a PARAM is known
// and its values fit is the session's to say (case_run.hpp: check), at the same places.
#include <string>
#include <string_view>

#include "emulator/plan/sweep.hpp"

namespace t800emu::plan {

// `file` names the sweep in messages; topology paths are read relative to `folder`.
Sweep parse_sweep(std::string_view text, const std::string& file, const std::string& folder);

// Reads and parses a sweep file; throws net::TopologyError (line 0 when it cannot be read).
Sweep load_sweep(const std::string& path);

}  // namespace t800emu::plan
