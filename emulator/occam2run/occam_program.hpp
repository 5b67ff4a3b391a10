#pragma once
// PROGRAM occam: an occam 2 program configured onto a topology's network (docs/topology-format.md,
// "occam programs"). PARAM file names the source; its entry PROC's body is a PAR of PROC calls,
// each PLACEd on a node as the INMOS configurer's PROCESSOR blocks place them; a channel
// between two components on different nodes goes on a link that joins them.
#include "emulator/session/registry.hpp"

namespace t800emu::occam2run {

void register_occam_program(session::Registry& registry);

}  // namespace t800emu::occam2run
