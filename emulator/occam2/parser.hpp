// The parser: logical lines (lexer.hpp) to the AST (ast.hpp), by hand-written recursive
// descent, one function per production of the occam 2 Reference Manual's syntax
// (docs/occam.md says why not a generator). Indentation is the block structure: the
// components of a construct sit two columns to the right of it.
#pragma once

#include <string>
#include <vector>

#include "emulator/occam2/ast.hpp"
#include "emulator/occam2/diagnostics.hpp"
#include "emulator/occam2/token.hpp"

namespace t800emu::occam2 {

// Parses a whole file's lines. Throws CompileError at the first syntax error.
Program parse(const std::vector<Line>& lines, const Diagnostics& diagnostics);

// Parses `text` as the file `path` (the root file of a new FileSet is added from the text, and
// #INCLUDEs are read from disk).
Program parse_text(FileSet& files, const std::string& path, const std::string& text);

}  // namespace t800emu::occam2
