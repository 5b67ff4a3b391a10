#pragma once
// `t800emu check FILE.occ`: parse and check an occam 2 program (docs/occam.md). Nothing on
// standard output; exit 0 when the program is correct, else the first error on standard error
// as file:line:column: error: ..., exit 2.

namespace t800emu::app {

int check_command(int argc, char** argv);  // the arguments after `check`

}  // namespace t800emu::app
