#pragma once
// A Timeline as Chrome trace-event JSON (the "JSON Array/Object Format" of chrome://tracing,
// which ui.perfetto.dev reads too): docs/traces.md. Deterministic: the same timeline gives the
// same bytes. Times are exact: ts and dur in microseconds with six decimals (1 ps).
#include <string>

#include "emulator/trace/recorder.hpp"

namespace t800emu::trace {

std::string chrome_trace(const Timeline& timeline);

}  // namespace t800emu::trace
