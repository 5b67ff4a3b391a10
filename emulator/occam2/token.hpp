// Tokens of occam 2 (occam 2 Reference Manual, appendix: keywords and symbols).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/occam2/source.hpp"

namespace t800emu::occam2 {

enum class TokenKind {
  Name,     // letters, digits and dots, starting with a letter: "out.string"
  Keyword,  // a reserved word in upper case: SEQ, INT, AFTER...
  Integer,  // 42, #FF
  Real,     // 2.5, 1.0E+3
  Byte,     // 'c', '*n'
  String,   // "text" with escapes decoded
  Symbol,   // := ! ? & ( ) [ ] , ; : :: + - * / \ /\ \/ >< ~ << >> = <> < > <= >=
};

struct Token {
  TokenKind kind;
  std::string text;      // keyword, name or symbol spelling; the literal as written; a string's bytes
  std::uint64_t value = 0;  // Integer and Byte literals
  Position pos;

  bool is(TokenKind k, const char* t) const { return kind == k && text == t; }
  bool is_keyword(const char* t) const { return is(TokenKind::Keyword, t); }
  bool is_symbol(const char* t) const { return is(TokenKind::Symbol, t); }
};

// One logical line: its indentation (0-based column of its first token) and its tokens,
// continuation lines already joined. #INCLUDEd lines carry their own file's positions and the
// directive's indentation added to their own.
struct Line {
  int indent = 0;
  std::vector<Token> tokens;
};

bool is_keyword(const std::string& word);

}  // namespace t800emu::occam2
