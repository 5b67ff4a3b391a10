// The semantic checker: scopes, the type of every expression (occam has no implicit
// conversions), constant folding where occam needs constants (array sizes, CASE labels,
// replicated PAR counts), calls against their definitions, protocols against `!` and `?`, and
// the usage rules occam forbids (usage.hpp). It fills the AST's "checker" fields; the first
// error is thrown as a CompileError.
#pragma once

#include "emulator/occam2/ast.hpp"
#include "emulator/occam2/diagnostics.hpp"

namespace t800emu::occam2 {

void check(Program& program, const Diagnostics& diagnostics);

}  // namespace t800emu::occam2
