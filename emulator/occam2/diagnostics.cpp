#include "emulator/occam2/diagnostics.hpp"

#include <fmt/format.h>

namespace t800emu::occam2 {

const char* to_string(ErrorClass c) {
  switch (c) {
    case ErrorClass::File: return "file";
    case ErrorClass::Lexical: return "lexical";
    case ErrorClass::Syntax: return "syntax";
    case ErrorClass::Undeclared: return "undeclared";
    case ErrorClass::Type: return "type";
    case ErrorClass::Usage: return "usage";
    case ErrorClass::Unsupported: return "unsupported";
  }
  return "?";
}

void Diagnostics::error(ErrorClass c, Position at, const std::string& message) const {
  throw CompileError(c, at, fmt::format("{}: error: {}", files_.where(at), message));
}

}  // namespace t800emu::occam2
