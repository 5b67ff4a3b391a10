#pragma once
// COMMSTIME (P. H. Welch), the classic occam benchmark of channel communication and process
// switching, as a t800emu program a user registers: four processes on one T800 in a ring,
//
//   prefix --> delta --> consume        delta copies each value to consume and to succ;
//     ^          |                      succ adds one and feeds prefix, which started the ring
//     +-- succ <-+                      with 0
//
// and consume times `iterations` values with the timer. Each iteration is four communications
// on soft channels. `delta = SEQ` outputs to its two channels in turn; `delta = PAR` in a PAR
// of two outputs (two startp and endp a value). Written with the kernel SDK: no instruction or
// workspace slot is named here.
#include "emulator/session/registry.hpp"

namespace commstime {

// Registers PROGRAM commstime: PLACE commstime ON <node> [PRIORITY high|low];
// PARAM iterations (default 1000), PARAM delta = SEQ | PAR.
void register_program(t800emu::session::Registry& registry);

}  // namespace commstime
