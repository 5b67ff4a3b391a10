// Helpers of the occam2 tests: parse or check a source text, or get the error it raises.
#pragma once

#include <string>

#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2/lexer.hpp"
#include "emulator/occam2/parser.hpp"

namespace occam2_test {

using namespace t800emu::occam2;

// The text parsed (not checked) as "t.occ".
inline Program parsed(const std::string& text) {
  FileSet files;
  return parse_text(files, "t.occ", text);
}

inline Compilation checked(const std::string& text) { return compile_text("t.occ", text); }

struct Failure {
  ErrorClass error_class;
  std::string message;  // the whole line: t.occ:L:C: error: ...
};

// The error `text` raises when checked; a Failure with an empty message if none.
inline Failure failure(const std::string& text) {
  try {
    (void)compile_text("t.occ", text);
  } catch (const CompileError& e) {
    return Failure{e.error_class(), e.what()};
  }
  return Failure{ErrorClass::File, ""};
}

// A PROC wrapped around `body` (indented two spaces already).
inline std::string in_proc(const std::string& body) { return "PROC main (CHAN OF BYTE keyboard, screen, error)\n" + body + ":\n"; }

}  // namespace occam2_test
