// occam's usage rules for parallel processes (occam 2 Reference Manual §3.5, "Parallel"):
//  - a variable assigned (or input to) in one component of a PAR may not be used in another;
//  - a channel is used for input by at most one component, and for output by at most one.
// A list of Uses says what a process reads, writes, inputs from and outputs to. An element's
// subscript is kept as the range of values it can take (a constant; a replicator index with
// constant base and count, plus or minus a constant); two uses conflict when their ranges
// meet, and an unknown subscript stands for the whole array. Inside a replicated PAR, a
// subscript that mentions the replicator is taken as each replica's own element (not proved
// distinct: docs/occam.md, "Usage checks").
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "emulator/occam2/ast.hpp"

namespace t800emu::occam2 {

enum UseFlag : unsigned { kRead = 1, kWrite = 2, kInput = 4, kOutput = 8 };

struct Use {
  const Decl* decl = nullptr;
  const Expr* subscript = nullptr;      // the first subscript of the element used, or null
  std::optional<std::pair<std::int64_t, std::int64_t>> index;  // the values it can take, lo..hi
  unsigned flags = 0;
  Position pos;
};

// What a PROC does with its parameters (by index) and with the names declared outside it.
struct ProcUsage {
  std::vector<unsigned> formals;
  std::vector<Use> free;
};

}  // namespace t800emu::occam2
