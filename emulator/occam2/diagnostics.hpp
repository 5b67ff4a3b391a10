// The front end's one error type. The first error stops the compilation (docs/occam.md,
// "Errors"): a CompileError carries the whole message, "file:line:column: error: what, expected
// what", ready to print.
#pragma once

#include <stdexcept>
#include <string>

#include "emulator/occam2/source.hpp"

namespace t800emu::occam2 {

// The error classes of docs/occam.md; tests check that each bad program raises its class.
enum class ErrorClass {
  File,         // a file cannot be read, an #INCLUDE cycle
  Lexical,      // a character, literal or indentation the lexer refuses
  Syntax,       // the parser expected something else
  Undeclared,   // a name with no declaration in scope
  Type,         // operand, argument or protocol types that do not match, constants out of range
  Usage,        // what occam forbids: parallel assignment, shared channel ends, writing a VAL
  Unsupported,  // occam 2 that this front end does not accept (listed in docs/occam.md)
};

const char* to_string(ErrorClass c);

class CompileError : public std::runtime_error {
 public:
  CompileError(ErrorClass error_class, Position position, const std::string& formatted)
      : std::runtime_error(formatted), class_(error_class), position_(position) {}
  ErrorClass error_class() const { return class_; }
  Position position() const { return position_; }

 private:
  ErrorClass class_;
  Position position_;
};

// Builds CompileErrors with the file name of the position.
class Diagnostics {
 public:
  explicit Diagnostics(const FileSet& files) : files_(files) {}
  [[noreturn]] void error(ErrorClass c, Position at, const std::string& message) const;
  const FileSet& files() const { return files_; }

 private:
  const FileSet& files_;
};

}  // namespace t800emu::occam2
