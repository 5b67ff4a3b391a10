#pragma once
// The kernel SDK: everything a kernel needs to charge its occam's code without naming an
// instruction or a workspace slot (docs/cost-model.md, "The kernel SDK: integers and control
// flow"). REAL32/REAL64 arithmetic is costed.hpp.
#include "emulator/t800/condition.hpp"      // BOOL, comparisons, AND OR NOT
#include "emulator/t800/control_flow.hpp"   // IF (when), WHILE, SEQ FOR, CASE
#include "emulator/t800/costed.hpp"         // REAL32, REAL64
#include "emulator/t800/costed_array.hpp"   // [N]INT, [N]BYTE, subscripts, abbreviations
#include "emulator/t800/costed_int.hpp"     // INT, BYTE, their operators
#include "emulator/t800/costed_int64.hpp"   // INT64
#include "emulator/t800/run_time_error.hpp"
