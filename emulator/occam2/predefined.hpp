// The names every occam 2 program may use without declaring them: the compiler's predefined
// FUNCTIONs (occam 2 Reference Manual, appendices K and L: ABS, SQRT, LONGADD...) and the
// INMOS maths library (occam 2 Toolset, "Mathematical libraries": SIN, COS, DSIN, DCOS...).
// Each is a Decl of kind Predefined with its signature; the costing pass charges the C++
// maths library's sequences for the ones t800-timing.md §7 costs.
#pragma once

#include <vector>

#include "emulator/occam2/ast.hpp"

namespace t800emu::occam2 {

std::vector<DeclPtr> predefined_decls();

}  // namespace t800emu::occam2
