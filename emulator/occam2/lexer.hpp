// The lexer: occam 2 source to logical lines of tokens (docs/occam.md, "Layout").
//  - `--` starts a comment to the end of the line;
//  - a line ending in an operator, `,`, `;`, `:=`, `!`, `?`, `&`, `IS`, `FROM`, `FOR`,
//    `RETYPES` or `AFTER` continues on the next line, which must be indented at least as far;
//  - `#INCLUDE "file"` is replaced by the file's lines, indented as the directive is; the file
//    is found relative to the including file; a cycle or a missing file is an error at the
//    directive.
#pragma once

#include <string>
#include <vector>

#include "emulator/occam2/diagnostics.hpp"
#include "emulator/occam2/source.hpp"
#include "emulator/occam2/token.hpp"

namespace t800emu::occam2 {

// Lexes file `file` of `files` (loading any #INCLUDEd file into `files`). Throws CompileError.
std::vector<Line> lex(FileSet& files, int file);

}  // namespace t800emu::occam2
