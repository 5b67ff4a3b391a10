#pragma once
// Link numbers the model needs that t800::facts (cost_table.hpp) does not yet hold as values.
// Each is meant to move into the table; until then this is the only place that holds it.
#include <array>

namespace t800emu::link {

// §6 [DZ-links] (T805 datasheet §8): the link speeds a T800 can be strapped to. The table lists
// them only as text ("link speeds", 0, "Mbit/s", "5 10 20").
inline constexpr std::array<int, 3> kSpeedsMbitPerS = {5, 10, 20};

}  // namespace t800emu::link
