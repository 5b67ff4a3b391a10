#pragma once
// The paper's first distribution (§4.4): one transputer per level, intermediate values
// forwarded over links. Each stage runs the same controller code for its own level; hop k
// (stage k to stage k+1) carries, in one message, every value that a later level reads and
// that stage k has: the sample, the history and what levels 1..k wrote (derived from the
// operations' reads and writes, docs/kernels.md).
#include <cstddef>
#include <vector>

#include "emulator/program/controller.hpp"

namespace t800emu::kernels {

// The variables hop k carries (k = 1 .. levels-1), by index, in variable order.
std::vector<std::vector<std::size_t>> pipeline_hops(const program::ControllerShape& shape,
                                                    const std::vector<std::vector<std::size_t>>& levels);

}  // namespace t800emu::kernels
