#include "emulator/occam2/lexer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace t800emu::occam2 {

namespace {

// occam 2 Reference Manual, appendix "Keywords"; BITAND, BITOR, BITNOT are the word forms of
// /\, \/ and ~.
constexpr std::array kKeywords = {
    "AFTER",  "ALT",     "AND",    "ANY",     "AT",     "BITAND",  "BITNOT", "BITOR",   "BOOL",   "BYTE",
    "CASE",   "CHAN",    "ELSE",   "FALSE",   "FOR",    "FROM",    "FUNCTION", "IF",    "INT",    "INT16",
    "INT32",  "INT64",   "IS",     "MINUS",   "MOSTNEG", "MOSTPOS", "NOT",   "OF",      "OR",     "PAR",
    "PLACE",  "PLACED",  "PLUS",   "PORT",    "PRI",    "PROC",    "PROCESSOR", "PROTOCOL", "REAL32", "REAL64",
    "RESULT", "RETYPES", "ROUND",  "SEQ",     "SIZE",   "SKIP",    "STOP",   "TIMER",   "TIMES",  "TRUE",
    "TRUNC",  "VAL",     "VALOF",  "WHILE",
};

// The longest symbols first.
constexpr std::array kSymbols2 = {":=", "::", "/\\", "\\/", "><", "<<", ">>", "<>", "<=", ">="};
constexpr std::string_view kSymbols1 = "!?&()[],;:+-*/\\~=<>";

// After these a line continues on the next (occam 2 Reference Manual §2.3: "a long statement
// may be broken after an operator, a comma, a semicolon, an assignment, IS, FROM or FOR").
bool continues(const Token& t) {
  if (t.kind == TokenKind::Symbol) {
    return t.text != ")" && t.text != "]" && t.text != ":";
  }
  if (t.kind == TokenKind::Keyword) {
    for (const char* k : {"AND", "OR", "PLUS", "MINUS", "TIMES", "AFTER", "IS", "FROM", "FOR", "RETYPES", "BITAND",
                          "BITOR"}) {
      if (t.text == k) return true;
    }
  }
  return false;
}

// Including deeper than this is taken for runaway input (a cycle is caught before).
constexpr int kMaxIncludeDepth = 32;

class Lexer {
 public:
  Lexer(FileSet& files, std::vector<Line>& out) : files_(files), diag_(files), out_(out) {}

  void file(int index, int indent_offset, int depth) {
    stack_.push_back(index);
    const std::string_view text = files_.file(index).text;
    std::size_t start = 0;
    int line_no = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++line_no;
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      physical_line(index, line_no, line, indent_offset, depth);
      if (end == text.size()) break;
      start = end + 1;
    }
    stack_.pop_back();
  }

  void finish() {
    if (open_ && !out_.empty() && !out_.back().tokens.empty()) {
      const Token& last = out_.back().tokens.back();
      diag_.error(ErrorClass::Syntax, last.pos,
                  fmt::format("the file ends after '{}', expected the rest of the line", last.text));
    }
  }

 private:
  void physical_line(int file, int line_no, std::string_view line, int indent_offset, int depth) {
    std::size_t i = 0;
    while (i < line.size() && line[i] == ' ') ++i;
    const auto pos_at = [&](std::size_t col) { return Position{file, line_no, static_cast<int>(col) + 1}; };
    if (i < line.size() && line[i] == '\t') {
      diag_.error(ErrorClass::Lexical, pos_at(i), "tab in indentation, expected spaces");
    }
    if (i == line.size() || line.substr(i, 2) == "--") return;  // blank or comment only
    const int indent = static_cast<int>(i) + indent_offset;

    if (line[i] == '#' && i + 1 < line.size() && std::isupper(static_cast<unsigned char>(line[i + 1])) &&
        is_directive(line.substr(i + 1))) {
      if (open_) {
        diag_.error(ErrorClass::Syntax, pos_at(i), "a directive inside a continued line, expected the rest of the line");
      }
      directive(file, line_no, line, i, indent, depth);
      return;
    }

    std::vector<Token> tokens;
    while (i < line.size()) {
      const char c = line[i];
      if (c == ' ') { ++i; continue; }
      if (line.substr(i, 2) == "--") break;
      tokens.push_back(token(line, i, pos_at(i)));
    }
    if (open_) {
      Line& current = out_.back();
      if (indent < current.indent && unclosed_ != nullptr) {
        diag_.error(ErrorClass::Syntax, unclosed_->pos,
                    fmt::format("'{}' is not closed, expected '{}' before the line at column {}", unclosed_->text,
                                unclosed_->text == "(" ? ")" : "]", indent + 1));
      }
      if (indent < current.indent) {
        diag_.error(ErrorClass::Syntax, tokens.front().pos,
                    fmt::format("continuation line is indented less than the line it continues, expected column {} or more",
                                current.indent + 1));
      }
      current.tokens.insert(current.tokens.end(), tokens.begin(), tokens.end());
    } else {
      out_.push_back(Line{indent, std::move(tokens)});
    }
    update_open();
  }

  void update_open() {
    const Line& l = out_.back();
    std::vector<const Token*> brackets;
    for (const Token& t : l.tokens) {
      if (t.kind != TokenKind::Symbol) continue;
      if (t.text == "(" || t.text == "[") brackets.push_back(&t);
      if ((t.text == ")" || t.text == "]") && !brackets.empty()) brackets.pop_back();
    }
    unclosed_ = brackets.empty() ? nullptr : brackets.back();
    open_ = unclosed_ != nullptr || continues(l.tokens.back());
  }

  static bool is_directive(std::string_view rest) {
    std::size_t n = 0;
    bool hex = true;
    while (n < rest.size() && std::isalpha(static_cast<unsigned char>(rest[n]))) {
      if (!std::isxdigit(static_cast<unsigned char>(rest[n]))) hex = false;
      ++n;
    }
    return !hex;
  }

  void directive(int file, int line_no, std::string_view line, std::size_t i, int indent, int depth) {
    const Position at{file, line_no, static_cast<int>(i) + 1};
    std::size_t j = i + 1;
    while (j < line.size() && std::isalpha(static_cast<unsigned char>(line[j]))) ++j;
    const std::string word(line.substr(i, j - i));
    if (word != "#INCLUDE") {
      diag_.error(ErrorClass::Unsupported, at, fmt::format("directive {} is not supported, expected #INCLUDE", word));
    }
    while (j < line.size() && line[j] == ' ') ++j;
    if (j >= line.size() || line[j] != '"') {
      diag_.error(ErrorClass::Syntax, Position{file, line_no, static_cast<int>(j) + 1},
                  "#INCLUDE needs a file name, expected a string such as \"defs.inc\"");
    }
    const Token name = token(line, j, Position{file, line_no, static_cast<int>(j) + 1});
    while (j < line.size() && line[j] == ' ') ++j;
    if (j < line.size() && line.substr(j, 2) != "--") {
      diag_.error(ErrorClass::Syntax, Position{file, line_no, static_cast<int>(j) + 1},
                  "text after the #INCLUDE file name, expected the end of the line");
    }
    if (depth >= kMaxIncludeDepth) {
      diag_.error(ErrorClass::File, at, fmt::format("#INCLUDE nested more than {} deep", kMaxIncludeDepth));
    }
    namespace fs = std::filesystem;
    fs::path target(name.text);
    if (target.is_relative()) target = fs::path(files_.file(file).path).parent_path() / target;
    const std::string path = target.lexically_normal().string();
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(target, ec);
    for (int f : stack_) {
      std::error_code ec2;
      if (fs::weakly_canonical(files_.file(f).path, ec2) == canonical && !ec && !ec2) {
        diag_.error(ErrorClass::File, at, fmt::format("#INCLUDE \"{}\" includes itself (an include cycle)", name.text));
      }
    }
    const int included = files_.load(path, at);
    this->file(included, indent, depth + 1);
  }

  Token token(std::string_view line, std::size_t& i, Position pos) {
    const char c = line[i];
    const auto uc = static_cast<unsigned char>(c);
    if (uc >= 0x80) diag_.error(ErrorClass::Lexical, pos, "non-ASCII character outside a comment");
    if (uc < 0x20 || uc == 0x7F) {
      diag_.error(ErrorClass::Lexical, pos, fmt::format("control character 0x{:02X} is not allowed", uc));
    }
    if (std::isalpha(uc)) {
      std::size_t j = i;
      while (j < line.size() && (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '.')) ++j;
      Token t{TokenKind::Name, std::string(line.substr(i, j - i)), 0, pos};
      if (is_keyword(t.text)) t.kind = TokenKind::Keyword;
      i = j;
      return t;
    }
    if (std::isdigit(uc)) return number(line, i, pos);
    if (c == '#') {
      std::size_t j = i + 1;
      std::uint64_t v = 0;
      while (j < line.size() && std::isxdigit(static_cast<unsigned char>(line[j]))) {
        if (j - i > 16) diag_.error(ErrorClass::Lexical, pos, "hexadecimal literal has more than 16 digits");
        const char d = line[j];
        v = v * 16 + static_cast<std::uint64_t>(std::isdigit(static_cast<unsigned char>(d)) ? d - '0' : (d & ~0x20) - 'A' + 10);
        ++j;
      }
      if (j == i + 1) diag_.error(ErrorClass::Lexical, pos, "'#' without hexadecimal digits, expected a literal such as #FF");
      Token t{TokenKind::Integer, std::string(line.substr(i, j - i)), v, pos};
      i = j;
      return t;
    }
    if (c == '\'' || c == '"') return quoted(line, i, pos);
    for (const char* s : kSymbols2) {
      if (line.substr(i, 2) == s) {
        i += 2;
        return Token{TokenKind::Symbol, s, 0, pos};
      }
    }
    if (kSymbols1.find(c) != std::string_view::npos) {
      ++i;
      return Token{TokenKind::Symbol, std::string(1, c), 0, pos};
    }
    diag_.error(ErrorClass::Lexical, pos, fmt::format("unexpected character '{}'", c));
  }

  Token number(std::string_view line, std::size_t& i, Position pos) {
    std::size_t j = i;
    std::uint64_t v = 0;
    bool overflow = false;
    while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) {
      const auto d = static_cast<std::uint64_t>(line[j] - '0');
      if (v > (UINT64_MAX - d) / 10) overflow = true;
      v = v * 10 + d;
      ++j;
    }
    if (j + 1 < line.size() && line[j] == '.' && std::isdigit(static_cast<unsigned char>(line[j + 1]))) {
      ++j;
      while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
      if (j < line.size() && line[j] == 'E') {
        std::size_t k = j + 1;
        if (k < line.size() && (line[k] == '+' || line[k] == '-')) ++k;
        if (k >= line.size() || !std::isdigit(static_cast<unsigned char>(line[k]))) {
          diag_.error(ErrorClass::Lexical, Position{pos.file, pos.line, static_cast<int>(k) + 1},
                      "exponent without digits, expected a literal such as 1.0E+3");
        }
        while (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) ++k;
        j = k;
      }
      Token t{TokenKind::Real, std::string(line.substr(i, j - i)), 0, pos};
      i = j;
      return t;
    }
    if (overflow) {
      diag_.error(ErrorClass::Lexical, pos, fmt::format("integer literal {} does not fit in 64 bits", line.substr(i, j - i)));
    }
    if (j < line.size() && (std::isalpha(static_cast<unsigned char>(line[j])) || line[j] == '.')) {
      diag_.error(ErrorClass::Lexical, Position{pos.file, pos.line, static_cast<int>(j) + 1},
                  fmt::format("'{}' after a number, expected a space or an operator", line[j]));
    }
    Token t{TokenKind::Integer, std::string(line.substr(i, j - i)), v, pos};
    i = j;
    return t;
  }

  // 'c' and "text" with occam's escapes (Reference Manual §2.1): *n *c *t *s *' *" ** *#hh.
  Token quoted(std::string_view line, std::size_t& i, Position pos) {
    const char quote = line[i];
    std::size_t j = i + 1;
    std::string bytes;
    for (;;) {
      if (j >= line.size()) {
        diag_.error(ErrorClass::Lexical, pos,
                    quote == '"' ? "string not closed on its line, expected '\"'" : "character literal not closed, expected '''");
      }
      const char c = line[j];
      const Position at{pos.file, pos.line, static_cast<int>(j) + 1};
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) {
        diag_.error(ErrorClass::Lexical, at, fmt::format("character 0x{:02X} in a literal, expected an escape such as *n",
                                                         static_cast<unsigned char>(c)));
      }
      if (c == quote) { ++j; break; }
      if (c == '*') {
        if (j + 1 >= line.size()) diag_.error(ErrorClass::Lexical, at, "'*' at the end of the line, expected an escape such as *n");
        const char e = line[j + 1];
        j += 2;
        switch (e) {
          case 'n': case 'N': bytes += '\n'; break;
          case 'c': case 'C': bytes += '\r'; break;
          case 't': case 'T': bytes += '\t'; break;
          case 's': case 'S': bytes += ' '; break;
          case '\'': case '"': case '*': bytes += e; break;
          case '#': {
            if (j + 1 >= line.size() || !std::isxdigit(static_cast<unsigned char>(line[j])) ||
                !std::isxdigit(static_cast<unsigned char>(line[j + 1]))) {
              diag_.error(ErrorClass::Lexical, at, "'*#' needs two hexadecimal digits, expected an escape such as *#0A");
            }
            bytes += static_cast<char>(std::stoi(std::string(line.substr(j, 2)), nullptr, 16));
            j += 2;
            break;
          }
          default:
            diag_.error(ErrorClass::Lexical, at, fmt::format("unknown escape '*{}', expected one of *n *c *t *s *' *\" ** *#hh", e));
        }
        continue;
      }
      bytes += c;
      ++j;
    }
    Token t{quote == '"' ? TokenKind::String : TokenKind::Byte, bytes, 0, pos};
    if (quote == '\'') {
      if (bytes.size() != 1) {
        diag_.error(ErrorClass::Lexical, pos, "a character literal holds one character, expected such as 'a' or '*n'");
      }
      t.value = static_cast<unsigned char>(bytes[0]);
      t.text = std::string(line.substr(i, j - i));
    }
    i = j;
    return t;
  }

  FileSet& files_;
  Diagnostics diag_;
  std::vector<Line>& out_;
  std::vector<int> stack_;
  bool open_ = false;  // the last logical line continues on the next physical line
  const Token* unclosed_ = nullptr;  // its innermost unclosed bracket, if any
};

}  // namespace

bool is_keyword(const std::string& word) {
  return std::find_if(kKeywords.begin(), kKeywords.end(), [&](const char* k) { return word == k; }) != kKeywords.end();
}

std::vector<Line> lex(FileSet& files, int file) {
  std::vector<Line> lines;
  Lexer lexer(files, lines);
  lexer.file(file, 0, 0);
  lexer.finish();
  return lines;
}

}  // namespace t800emu::occam2
