#pragma once
// `t800emu run FILE.occ`: runs an occam 2 program's last PROC on one emulated T800 (docs/occam.md,
// "Running"): its screen on standard output, its error channel and the emulation summary on
// standard error (or the summary as JSON with --report FILE). Exit 0 when the program ends, 1
// when it fails (a run-time error, a deadlock, the time bound), 2 for bad input or options.
#include <string_view>

namespace t800emu::app {

bool is_occam_file(std::string_view path);
int occam_run_command(int argc, char** argv);  // the arguments after `run`

}  // namespace t800emu::app
