// The whole front end in one call: read a file (and its #INCLUDEs), lex, parse and check it.
// The result keeps the files, so positions in the AST can be printed later.
#pragma once

#include <string>

#include "emulator/occam2/ast.hpp"
#include "emulator/occam2/diagnostics.hpp"
#include "emulator/occam2/source.hpp"

namespace t800emu::occam2 {

struct Compilation {
  FileSet files;
  Program program;
};

// Throws CompileError (the first error; docs/occam.md, "Errors").
Compilation compile_file(const std::string& path);
// `text` as the file `path`; #INCLUDEs are read relative to `path`'s folder.
Compilation compile_text(const std::string& path, const std::string& text);

}  // namespace t800emu::occam2
