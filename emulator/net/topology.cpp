// Topology parser in three small stages, each stopping at the first error:
//   LineReader        splits the text into lines, checks bytes and indentation characters;
//   StatementParser   turns one line into a Statement (syntax only, expressions in postfix);
//   Parser            groups lines into PAR bodies by indentation;
//   Expander          runs the statements: evaluates expressions, expands replicators and
//                     arrays, and does the semantic checks into a Topology.
// Top-level statements are parsed and run one at a time, so memory is bounded by the largest
// PAR block plus the result. A PAR body is parsed whole before it runs, so syntax errors in a
// body are found even when its replicator count is 0.
#include "emulator/net/topology.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "emulator/t800/cost_table.hpp"

namespace t800emu::net {

std::string format_error(const SourceLocation& where, std::string_view message) {
  if (where.line <= 0) return fmt::format("{}: error: {}", where.file, message);
  if (where.column <= 0) return fmt::format("{}:{}: error: {}", where.file, where.line, message);
  return fmt::format("{}:{}:{}: error: {}", where.file, where.line, where.column, message);
}

TopologyError::TopologyError(SourceLocation where, const std::string& message)
    : std::runtime_error(format_error(where, message)), where_(std::move(where)), message_(message) {}

const NodeSpec* Topology::find_node(std::string_view name) const {
  const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const NodeSpec& n) { return n.name == name; });
  return it == nodes.end() ? nullptr : &*it;
}

const ParamSpec* Topology::find_param(std::string_view name) const {
  const auto it = std::find_if(params.begin(), params.end(), [&](const ParamSpec& p) { return p.name == name; });
  return it == params.end() ? nullptr : &*it;
}

const ConnectSpec* Topology::host_link(std::string_view node) const {
  const auto it = std::find_if(connects.begin(), connects.end(), [&](const ConnectSpec& c) { return c.to.node == kHostNode && c.from.node == node; });
  return it == connects.end() ? nullptr : &*it;
}

namespace {

namespace limits = topology_limits;

[[noreturn]] void throw_error(const std::string& file, int line, int column, const std::string& message) {
  throw TopologyError(SourceLocation{file, line, column}, message);
}

// ASCII only on purpose: std::isalpha and friends depend on the locale.
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex_digit(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool is_name_char(char c) { return is_letter(c) || is_digit(c) || c == '.' || c == '_'; }

constexpr std::array<std::string_view, 17> keywords = {
    "VAL", "IS", "NODE", "CONNECT", "TO", "SPEED", "MEMORY", "CODE", "WAIT",
    "PAR", "FOR", "PROGRAM", "PLACE", "ON", "PRIORITY", "PARAM", "HOST"};
constexpr std::array<std::string_view, 7> statement_keywords = {
    "VAL", "NODE", "CONNECT", "PAR", "PROGRAM", "PLACE", "PARAM"};
// The T800 facts the format accepts come from the one table the clock and links read too.
std::string expected_list(auto values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + fmt::format("{}", values[i]);
  }
  return out;
}
bool is_speed_grade(std::string_view mhz) {
  for (const auto& g : t800::facts::speed_grades) {
    if (g.mhz == mhz) return true;
  }
  return false;
}
std::vector<std::string_view> speed_grade_names() {
  std::vector<std::string_view> out;
  for (const auto& g : t800::facts::speed_grades) out.push_back(g.mhz);
  return out;
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

bool is_keyword(std::string_view word) { return contains(keywords, word); }

// ---------------------------------------------------------------------------------- lines

// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlong forms, surrogates
// or code points above U+10FFFF), or 0 when it is not well formed.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  auto byte = [&](std::size_t k) -> unsigned { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u; };
  auto continuation = [&](std::size_t k, unsigned low = 0x80, unsigned high = 0xBF) {
    return byte(k) >= low && byte(k) <= high;
  };
  const unsigned lead = byte(0);
  if (lead >= 0xC2 && lead <= 0xDF) return continuation(1) ? 2 : 0;
  if (lead == 0xE0) return continuation(1, 0xA0) && continuation(2) ? 3 : 0;
  if (lead == 0xED) return continuation(1, 0x80, 0x9F) && continuation(2) ? 3 : 0;
  if (lead >= 0xE1 && lead <= 0xEF) return continuation(1) && continuation(2) ? 3 : 0;
  if (lead == 0xF0) return continuation(1, 0x90) && continuation(2) && continuation(3) ? 4 : 0;
  if (lead >= 0xF1 && lead <= 0xF3) return continuation(1) && continuation(2) && continuation(3) ? 4 : 0;
  if (lead == 0xF4) return continuation(1, 0x80, 0x8F) && continuation(2) && continuation(3) ? 4 : 0;
  return 0;
}

struct Line {
  int number = 0;
  int indent = 0;         // leading spaces
  std::string_view code;  // from the first token to the comment, trailing blanks removed
};

// Checks one physical line; returns nothing for lines without code (blank or comment only).
std::optional<Line> scan_line(std::string_view raw, int number, const std::string& file) {
  if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);  // CRLF files
  if (raw.size() > limits::max_line_bytes) {
    throw_error(file, number, static_cast<int>(limits::max_line_bytes) + 1,
                fmt::format("line is longer than {} bytes", limits::max_line_bytes));
  }
  const std::size_t first = raw.find_first_not_of(" \t");
  const bool has_code = first != std::string_view::npos && raw.substr(first, 2) != "--";
  // Indentation is syntax (PAR bodies), and a tab has no agreed width.
  if (const std::size_t tab = raw.find('\t'); has_code && tab < first) {
    throw_error(file, number, static_cast<int>(tab) + 1, "tab in indentation (use spaces)");
  }
  std::size_t comment = std::string_view::npos;
  for (std::size_t i = 0; i < raw.size();) {
    const auto byte = static_cast<unsigned char>(raw[i]);
    const int column = static_cast<int>(i) + 1;
    if (byte >= 0x80) {
      const std::size_t length = utf8_length(raw, i);
      if (length == 0) throw_error(file, number, column, fmt::format("invalid UTF-8 byte 0x{:02X}", byte));
      if (comment == std::string_view::npos) throw_error(file, number, column, "non-ASCII character outside a comment");
      i += length;
      continue;
    }
    if ((byte < 0x20 && byte != '\t') || byte == 0x7F) {
      throw_error(file, number, column, fmt::format("control character 0x{:02X} is not allowed", byte));
    }
    if (comment == std::string_view::npos && raw.substr(i, 2) == "--") comment = i;
    ++i;
  }
  if (!has_code) return std::nullopt;
  std::string_view code = raw.substr(first, comment == std::string_view::npos ? comment : comment - first);
  code = code.substr(0, code.find_last_not_of(" \t") + 1);
  return Line{number, static_cast<int>(first), code};
}

// Hands out the lines that hold code, one at a time, without keeping the others.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  const Line* peek() {
    while (!current_ && offset_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', offset_), text_.size());
      const std::string_view raw = text_.substr(offset_, end - offset_);
      offset_ = end + 1;
      current_ = scan_line(raw, ++number_, file_);
    }
    return current_ ? &*current_ : nullptr;
  }
  void advance() { current_.reset(); }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t offset_ = 0;
  int number_ = 0;
  std::optional<Line> current_;
};

// --------------------------------------------------------------------------------- tokens

enum class TokenKind { word, integer, decimal, symbol, end };

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;  // points into the file text
  int column = 0;
};

std::string describe(const Token& token) {
  if (token.kind == TokenKind::end) return "end of line";
  if (token.kind == TokenKind::word && is_keyword(token.text)) return fmt::format("keyword {}", token.text);
  return fmt::format("'{}'", token.text);
}

// Splits a line's code into tokens, ending with an end token just after the last one.
std::vector<Token> tokenize(const Line& line, const std::string& file) {
  const std::string_view code = line.code;
  std::vector<Token> tokens;
  std::size_t i = 0;
  auto column_of = [&](std::size_t at) { return line.indent + 1 + static_cast<int>(at); };
  auto skip = [&](bool (*predicate)(char)) {
    while (i < code.size() && predicate(code[i])) ++i;
  };
  auto at = [&](std::size_t k, auto predicate) { return k < code.size() && predicate(code[k]); };
  while (i < code.size()) {
    const std::size_t start = i;
    const char c = code[i];
    TokenKind kind = TokenKind::symbol;
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (is_letter(c)) {
      kind = TokenKind::word;
      skip(is_name_char);
    } else if (is_digit(c) || c == '#') {
      kind = TokenKind::integer;
      if (c == '#') {
        ++i;
        skip(is_hex_digit);
        if (i == start + 1) throw_error(file, line.number, column_of(start), "expected hexadecimal digits after '#'");
      } else {
        skip(is_digit);
        if (at(i, [](char d) { return d == '.'; }) && at(i + 1, is_digit)) {
          kind = TokenKind::decimal;
          ++i;
          skip(is_digit);
        }
        const std::size_t sign = at(i + 1, [](char s) { return s == '+' || s == '-'; }) ? 1 : 0;
        if (at(i, [](char e) { return e == 'e' || e == 'E'; }) && at(i + 1 + sign, is_digit)) {
          kind = TokenKind::decimal;
          i += 1 + sign;
          skip(is_digit);
        }
      }
      // The part of a hyphenated word after its '-' (paper-2dof, a PARAM value) is a word.
      const bool joined = c != '#' && tokens.size() >= 2 && tokens.back().text == "-" && tokens.back().column == column_of(start) - 1 &&
                          tokens[tokens.size() - 2].kind == TokenKind::word &&
                          tokens[tokens.size() - 2].column + static_cast<int>(tokens[tokens.size() - 2].text.size()) == column_of(start) - 1;
      if (joined && at(i, is_name_char)) {
        kind = TokenKind::word;
        skip(is_name_char);
      } else if (at(i, is_name_char)) {  // "12ab", "1.", "#FFG": not a number and not a name
        skip(is_name_char);
        throw_error(file, line.number, column_of(start),
                    fmt::format("malformed number '{}'", code.substr(start, i - start)));
      }
    } else if (std::string_view("[]():=+-*/\\").find(c) != std::string_view::npos) {
      ++i;
    } else {
      throw_error(file, line.number, column_of(start), fmt::format("unexpected character '{}'", c));
    }
    tokens.push_back(Token{kind, code.substr(start, i - start), column_of(start)});
  }
  tokens.push_back(Token{TokenKind::end, {}, column_of(code.size())});
  return tokens;
}

// ------------------------------------------------------------------------------ statements

// Expressions are kept in postfix order: evaluating one is a loop over a small stack.
struct Term {
  enum class Op { literal, name, negate, add, subtract, multiply, divide, remainder };
  Op op = Op::literal;
  int column = 0;
  std::int64_t value = 0;  // literal
  std::string_view name;   // name
};

struct Expr {
  std::vector<Term> terms;
  int column = 0;  // of its first token
};

struct NodeRef {
  std::string_view name;
  int column = 0;
  std::optional<Expr> index;
};

struct LinkRef {
  NodeRef node;
  Expr link;
};

struct ValStmt {
  std::string_view name;
  int column = 0;
  Expr value;
};

struct NodeStmt {
  std::optional<Expr> count;  // present for [count] NODE name
  std::string_view name;
  int column = 0;
  std::string_view type = "T800";
  std::string_view speed = "20";
  MemoryKind memory = MemoryKind::onchip;
  std::optional<MemoryKind> code;  // CODE, when given
  std::optional<Expr> wait;
};

struct ConnectStmt {
  LinkRef from, to;
  std::optional<Expr> speed;
  int host_column = 0;  // of HOST, when one end is the host's link adapter (`to` is then unused)
};

struct Statement;

struct ParStmt {
  std::string_view var;
  int column = 0;
  Expr start, count;
  std::vector<Statement> body;
};

struct ProgramStmt {
  std::string_view name;
  int column = 0;
};

struct PlaceStmt {
  std::string_view process;
  int column = 0;
  std::vector<Expr> indices;
  NodeRef node;
  Priority priority = Priority::low;
};

struct ParamStmt {
  std::string_view name;
  int column = 0;
  std::string value;
  int value_column = 0;
};

struct Statement {
  int line = 0;
  int column = 0;  // of its keyword
  std::variant<ValStmt, NodeStmt, ConnectStmt, ParStmt, ProgramStmt, PlaceStmt, ParamStmt> body;
};

// Recursive descent over the tokens of one line.
class StatementParser {
 public:
  StatementParser(const Line& line, const std::string& file, bool inside_par)
      : line_(line), file_(file), inside_par_(inside_par), tokens_(tokenize(line, file)) {}

  std::size_t token_count() const { return tokens_.size(); }

  Statement parse() {
    const Token& first = peek();
    Statement statement{line_.number, first.column, {}};
    const std::string_view keyword = first.text == "[" ? "NODE" : first.text;
    if (inside_par_ && (keyword == "VAL" || keyword == "NODE" || keyword == "PROGRAM" || keyword == "PARAM")) {
      fail(first, fmt::format("{} is not allowed inside PAR (only CONNECT, PLACE and PAR are)", keyword));
    }
    if (at_symbol('[')) {
      next();
      Expr count = parse_expr();
      expect_symbol(']', "after the array size");
      expect_keyword("NODE", "after the array size");
      statement.body = parse_node(std::move(count));
    } else if (first.kind == TokenKind::word && contains(statement_keywords, first.text)) {
      next();
      if (keyword == "VAL") statement.body = parse_val();
      else if (keyword == "NODE") statement.body = parse_node(std::nullopt);
      else if (keyword == "CONNECT") statement.body = parse_connect();
      else if (keyword == "PAR") statement.body = parse_par();
      else if (keyword == "PROGRAM") statement.body = parse_program();
      else if (keyword == "PLACE") statement.body = parse_place();
      else statement.body = parse_param();
    } else {
      fail_unknown_statement(first);
    }
    if (peek().kind != TokenKind::end) {
      fail(peek(), fmt::format("unexpected {} after the end of the statement", describe(peek())));
    }
    return statement;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& token = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return token;
  }
  bool at_symbol(char c, std::size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::symbol && peek(ahead).text[0] == c;
  }
  bool at_word(std::string_view word, std::size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::word && peek(ahead).text == word;
  }
  bool at_link_marker() const { return at_symbol('[') && at_word("link", 1) && at_symbol(']', 2); }

  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    throw_error(file_, line_.number, at.column, message);
  }
  [[noreturn]] void fail_expected(std::string_view what) const {
    fail(peek(), fmt::format("expected {}, found {}", what, describe(peek())));
  }
  [[noreturn]] void fail_unknown_statement(const Token& first) const {
    std::string upper(first.text);
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; });
    if (first.kind == TokenKind::word && contains(statement_keywords, upper)) {
      fail(first, fmt::format("unknown statement {} (keywords are upper case: {})", describe(first), upper));
    }
    fail(first, fmt::format("unknown statement {} (expected VAL, NODE, CONNECT, PAR, PROGRAM, PLACE or PARAM)",
                            describe(first)));
  }

  void expect_symbol(char c, std::string_view where) {
    if (!at_symbol(c)) fail_expected(fmt::format("'{}' {}", c, where));
    next();
  }
  void expect_keyword(std::string_view keyword, std::string_view where) {
    if (!at_word(keyword)) fail_expected(fmt::format("{} {}", keyword, where));
    next();
  }
  const Token& expect_name(std::string_view what) {
    if (peek().kind != TokenKind::word || is_keyword(peek().text)) fail_expected(what);
    return next();
  }
  // VAL and replicator names: "link" would make worker[link][0] ambiguous.
  const Token& expect_value_name(std::string_view what) {
    const Token& name = expect_name(what);
    if (name.text == "link") fail(name, "'link' is reserved for link ends and cannot name a value");
    return name;
  }

  std::int64_t integer_value(const Token& token) const {
    const bool hex = token.text[0] == '#';
    std::int64_t value = 0;
    const char* end = token.text.data() + token.text.size();
    if (std::from_chars(token.text.data() + (hex ? 1 : 0), end, value, hex ? 16 : 10).ec != std::errc{}) {
      fail(token, fmt::format("integer {} does not fit in 64 bits", token.text));
    }
    return value;
  }

  // Normal precedence: * / \ bind tighter than + -, all left-associative, unary minus tightest.
  Expr parse_expr() {
    Expr expr;
    expr.column = peek().column;
    parse_sum(expr, 0);
    return expr;
  }
  void parse_sum(Expr& expr, int depth) {
    parse_product(expr, depth);
    while (at_symbol('+') || at_symbol('-')) {
      const Token& op = next();
      parse_product(expr, depth);
      expr.terms.push_back(Term{op.text[0] == '+' ? Term::Op::add : Term::Op::subtract, op.column, 0, {}});
    }
  }
  void parse_product(Expr& expr, int depth) {
    parse_factor(expr, depth);
    while (at_symbol('*') || at_symbol('/') || at_symbol('\\')) {
      const Token& op = next();
      parse_factor(expr, depth);
      const auto kind = op.text[0] == '*'   ? Term::Op::multiply
                        : op.text[0] == '/' ? Term::Op::divide
                                            : Term::Op::remainder;
      expr.terms.push_back(Term{kind, op.column, 0, {}});
    }
  }
  void parse_factor(Expr& expr, int depth) {
    const Token& token = peek();
    if (depth >= limits::max_expression_depth) {
      fail(token, fmt::format("expression is nested too deeply (limit {})", limits::max_expression_depth));
    }
    if (at_symbol('-')) {
      next();
      parse_factor(expr, depth + 1);
      expr.terms.push_back(Term{Term::Op::negate, token.column, 0, {}});
    } else if (at_symbol('(')) {
      next();
      parse_sum(expr, depth + 1);
      expect_symbol(')', "to close the parenthesis");
    } else if (token.kind == TokenKind::integer) {
      next();
      expr.terms.push_back(Term{Term::Op::literal, token.column, integer_value(token), {}});
    } else if (token.kind == TokenKind::word && !is_keyword(token.text)) {
      next();
      expr.terms.push_back(Term{Term::Op::name, token.column, 0, token.text});
    } else if (token.kind == TokenKind::decimal) {
      fail(token, fmt::format("expected an integer, found '{}'", token.text));
    } else {
      fail_expected("a number, a name or '(' in the expression");
    }
  }

  ValStmt parse_val() {
    const Token& name = expect_value_name("a name after VAL");
    expect_keyword("IS", "after the VAL name");
    Expr value = parse_expr();
    expect_symbol(':', "at the end of the VAL");
    return ValStmt{name.text, name.column, std::move(value)};
  }

  NodeStmt parse_node(std::optional<Expr> count) {
    NodeStmt node;
    node.count = std::move(count);
    const Token& name = expect_name("a processor name after NODE");
    node.name = name.text;
    node.column = name.column;
    expect_symbol(':', "after the processor name");
    bool have_type = false, have_speed = false, have_memory = false, have_code = false;
    int wait_column = 0;
    while (peek().kind != TokenKind::end) {
      const Token& attribute = next();
      auto once = [&](bool seen) {
        if (seen) fail(attribute, fmt::format("{} is given twice", attribute.text));
      };
      const bool word = attribute.kind == TokenKind::word;
      if (word && attribute.text == "SPEED") {
        once(have_speed);
        have_speed = true;
        const Token& speed = next();
        if (speed.kind != TokenKind::integer && speed.kind != TokenKind::decimal) {
          fail(speed, fmt::format("expected the processor speed in MHz after SPEED, found {}", describe(speed)));
        }
        if (!is_speed_grade(speed.text)) {
          fail(speed, fmt::format("processor speed {} MHz is not supported (expected {})", speed.text,
                                  expected_list(speed_grade_names())));
        }
        node.speed = speed.text;
      } else if (word && attribute.text == "MEMORY") {
        once(have_memory);
        have_memory = true;
        node.memory = parse_memory_kind("MEMORY");
      } else if (word && attribute.text == "CODE") {
        once(have_code);
        have_code = true;
        node.code = parse_memory_kind("CODE");
      } else if (word && attribute.text == "WAIT") {
        once(wait_column != 0);
        wait_column = attribute.column;
        node.wait = parse_expr();
      } else if (word && (attribute.text == "T800" || attribute.text == "T805")) {
        if (have_type) fail(attribute, "processor type is given twice");
        have_type = true;
        node.type = attribute.text;
      } else if (word && !is_keyword(attribute.text) && !have_type) {
        fail(attribute, fmt::format("unknown processor type '{}' (expected T800 or T805)", attribute.text));
      } else {
        fail(attribute, fmt::format("unexpected {} in the processor attributes "
                                    "(expected T800, T805, SPEED, MEMORY, CODE or WAIT)",
                                    describe(attribute)));
      }
    }
    if (node.wait && node.memory != MemoryKind::external && node.code.value_or(node.memory) != MemoryKind::external) {
      throw_error(file_, line_.number, wait_column,
                  "WAIT needs MEMORY external or CODE external (on-chip memory has no wait states)");
    }
    return node;
  }

  MemoryKind parse_memory_kind(std::string_view attribute) {
    const Token& kind = next();
    if (kind.kind == TokenKind::word && kind.text == "onchip") return MemoryKind::onchip;
    if (kind.kind == TokenKind::word && kind.text == "external") return MemoryKind::external;
    fail(kind, fmt::format("expected onchip or external after {}, found {}", attribute, describe(kind)));
  }

  NodeRef parse_node_ref() {
    const Token& name = expect_name("a processor name");
    NodeRef ref{name.text, name.column, std::nullopt};
    if (at_symbol('[') && !at_link_marker()) {
      next();
      ref.index = parse_expr();
      expect_symbol(']', "after the processor index");
    }
    return ref;
  }

  LinkRef parse_link_end() {
    LinkRef end{parse_node_ref(), {}};
    if (!at_link_marker()) fail_expected("[link][n] after the processor name");
    for (int i = 0; i < 3; ++i) next();  // [ link ]
    expect_symbol('[', "after [link]");
    end.link = parse_expr();
    expect_symbol(']', "after the link index");
    return end;
  }

  // CONNECT a[link][i] TO b[link][j], or, as the INMOS configurer writes the host's link
  // adapter, CONNECT a[link][i] TO HOST (either way round).
  ConnectStmt parse_connect() {
    ConnectStmt connect;
    const bool host_first = at_word("HOST");
    if (host_first) connect.host_column = next().column;
    else connect.from = parse_link_end();
    expect_keyword("TO", "between the two link ends");
    if (at_word("HOST")) {
      if (host_first) fail(peek(), "HOST is connected to HOST; one end must be a processor's link");
      connect.host_column = next().column;
    } else if (host_first) {
      connect.from = parse_link_end();
    } else {
      connect.to = parse_link_end();
    }
    if (at_word("SPEED")) {
      next();
      connect.speed = parse_expr();
    }
    return connect;
  }

  ParStmt parse_par() {
    ParStmt par;
    const Token& var = expect_value_name("a replicator variable after PAR");
    par.var = var.text;
    par.column = var.column;
    expect_symbol('=', "after the replicator variable");
    par.start = parse_expr();
    expect_keyword("FOR", "after the replicator start");
    par.count = parse_expr();
    return par;
  }

  ProgramStmt parse_program() {
    const Token& name = expect_name("a program name after PROGRAM");
    return ProgramStmt{name.text, name.column};
  }

  PlaceStmt parse_place() {
    PlaceStmt place;
    const Token& process = expect_name("a process name after PLACE");
    place.process = process.text;
    place.column = process.column;
    while (at_symbol('[')) {
      next();
      place.indices.push_back(parse_expr());
      expect_symbol(']', "after the process index");
    }
    expect_keyword("ON", "after the process name");
    place.node = parse_node_ref();
    if (at_word("PRIORITY")) {
      next();
      const Token& priority = next();
      if (priority.kind == TokenKind::word && priority.text == "high") {
        place.priority = Priority::high;
      } else if (priority.kind == TokenKind::word && priority.text == "low") {
        place.priority = Priority::low;
      } else {
        fail(priority, fmt::format("expected high or low after PRIORITY, found {}", describe(priority)));
      }
    }
    return place;
  }

  static bool adjacent(const Token& a, const Token& b) {
    return b.kind != TokenKind::end && b.column == a.column + static_cast<int>(a.text.size());
  }

  ParamStmt parse_param() {
    const Token& name = expect_name("a parameter name after PARAM");
    expect_symbol('=', "after the parameter name");
    ParamStmt param{name.text, name.column, {}, peek().column};
    if (peek().kind == TokenKind::word) {
      // A word may join others with '-', written without spaces: where-written, paper-2dof.
      const Token* last = &next();
      param.value = last->text;
      while (at_symbol('-') && adjacent(*last, peek())) {
        const Token& dash = next();
        const Token& part = peek();
        if ((part.kind != TokenKind::word && part.kind != TokenKind::integer) || !adjacent(dash, part)) {
          fail_expected(fmt::format("a letter or digit after '-' in the parameter value {}-", param.value));
        }
        param.value += "-";
        last = &next();
        param.value += last->text;
        while ((peek().kind == TokenKind::word || peek().kind == TokenKind::integer) && adjacent(*last, peek())) {
          last = &next();  // 2dof reads as 2 then dof
          param.value += last->text;
        }
      }
      return param;
    }
    if (at_symbol('+') || at_symbol('-')) param.value = next().text;
    const Token& number = peek();
    const bool hex = number.kind == TokenKind::integer && number.text[0] == '#';  // users parse decimal only
    if ((number.kind != TokenKind::integer && number.kind != TokenKind::decimal) || hex) {
      fail_expected("a number or a word as the parameter value");
    }
    param.value += next().text;
    return param;
  }

  const Line& line_;
  const std::string& file_;
  bool inside_par_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

// Groups lines into statements: a PAR owns the following lines indented 2 spaces more.
class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : lines_(text, file), file_(file) {}

  // The next top-level statement with its PAR body, or nothing at the end of the file.
  std::optional<Statement> next_statement() {
    const Line* line = lines_.peek();
    if (!line) return std::nullopt;
    if (line->indent != 0) {
      throw_error(file_, line->number, line->indent + 1, "unexpected indentation (expected column 1)");
    }
    block_lines_ = 0;
    block_tokens_ = 0;
    return parse_statement(0);
  }

 private:
  Statement parse_statement(int depth) {
    const Line line = *lines_.peek();
    lines_.advance();
    StatementParser parser(line, file_, depth > 0);
    Statement statement = parser.parse();
    // A PAR is held whole until it runs: bound what a huge body can take (about 40 bytes a token).
    if (++block_lines_ > limits::max_block_lines) {
      throw_error(file_, line.number, line.indent + 1,
                  fmt::format("PAR is too long (more than {} lines in one top-level PAR)", limits::max_block_lines));
    }
    block_tokens_ += static_cast<long>(parser.token_count());
    if (block_tokens_ > limits::max_block_tokens) {
      throw_error(file_, line.number, line.indent + 1,
                  fmt::format("PAR is too long (more than {} tokens in one top-level PAR)", limits::max_block_tokens));
    }
    if (auto* par = std::get_if<ParStmt>(&statement.body)) parse_body(line, *par, depth + 1);
    return statement;
  }

  void parse_body(const Line& par_line, ParStmt& par, int depth) {
    const int par_column = par_line.indent + 1;
    const int body_column = par_column + 2;
    if (depth > limits::max_par_depth) {
      throw_error(file_, par_line.number, par_column,
                  fmt::format("PAR is nested too deeply (limit {})", limits::max_par_depth));
    }
    const Line* line = lines_.peek();
    if (!line || line->indent <= par_line.indent) {
      throw_error(file_, par_line.number, par_column,
                  fmt::format("PAR has no body (expected the next lines indented to column {})", body_column));
    }
    for (; line && line->indent > par_line.indent; line = lines_.peek()) {
      if (line->indent + 1 != body_column) {
        throw_error(file_, line->number, line->indent + 1,
                    fmt::format("unexpected indentation (expected column {})", body_column));
      }
      par.body.push_back(parse_statement(depth));
    }
  }

  LineReader lines_;
  const std::string& file_;
  long block_lines_ = 0;   // in the current top-level statement
  long block_tokens_ = 0;
};

// ------------------------------------------------------------------------------- expansion

class Expander {
 public:
  explicit Expander(const std::string& file) { topology_.file = file; }

  void run(const Statement& statement) {
    spend(1, statement);
    std::visit([&](const auto& body) { execute(statement, body); }, statement.body);
  }

  Topology finish() {
    if (statements_ == 0) fail(1, 1, "file is empty (no statements)");
    if (topology_.nodes.empty()) fail(1, 1, "no NODE declared");
    if (topology_.program.empty()) fail(1, 1, "missing PROGRAM line");
    for (std::size_t i = 0; i < topology_.nodes.size(); ++i) {
      const NodeSpec& node = topology_.nodes[i];
      if (!node_has_process_[i]) {
        throw TopologyError(node.where, fmt::format("processor {} has no process placed", node.name));
      }
    }
    return std::move(topology_);
  }

 private:
  struct Value {
    std::int64_t value = 0;
    int line = 0;
  };
  struct Replicator {
    std::string_view name;
    std::int64_t value = 0;
    int line = 0;
  };
  struct NodeDecl {
    std::size_t first = 0;  // index in topology_.nodes
    std::int64_t count = 1;
    bool is_array = false;
    int line = 0;
  };
  struct End {
    std::size_t node = 0;
    int link = 0;
  };

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw_error(topology_.file, line, column, message);
  }
  SourceLocation at(int line, int column) const { return SourceLocation{topology_.file, line, column}; }

  // Bounds the work a small file can ask for, e.g. nested replicators.
  void spend(std::int64_t statements, const Statement& statement) {
    statements_ += statements;
    if (statements_ > limits::max_expanded_statements) {
      fail(statement.line, statement.column,
           fmt::format("more than {} statements after expanding replicators", limits::max_expanded_statements));
    }
  }

  std::int64_t lookup(const Term& term, int line) const {
    for (auto it = replicators_.rbegin(); it != replicators_.rend(); ++it) {
      if (it->name == term.name) return it->value;
    }
    if (const auto it = vals_.find(term.name); it != vals_.end()) return it->second.value;
    fail(line, term.column, fmt::format("unknown name {} in expression", term.name));
  }

  std::int64_t apply(const Term& term, std::int64_t a, std::int64_t b, int line) const {
    std::int64_t result = 0;
    bool overflow = false;
    switch (term.op) {
      case Term::Op::add: overflow = __builtin_add_overflow(a, b, &result); break;
      case Term::Op::subtract: overflow = __builtin_sub_overflow(a, b, &result); break;
      case Term::Op::multiply: overflow = __builtin_mul_overflow(a, b, &result); break;
      default:
        if (b == 0) fail(line, term.column, "division by zero");
        overflow = a == std::numeric_limits<std::int64_t>::min() && b == -1;
        if (!overflow) result = term.op == Term::Op::divide ? a / b : a % b;
    }
    if (overflow) fail(line, term.column, "integer overflow (the value does not fit in 64 bits)");
    return result;
  }

  // Evaluates in int64 and requires an INT32 result, like occam's INT on a T800.
  std::int64_t eval(const Expr& expr, int line) {
    stack_.clear();
    for (const Term& term : expr.terms) {
      if (++terms_ > limits::max_evaluated_terms) {
        fail(line, term.column, fmt::format("more than {} expression terms evaluated while expanding replicators",
                                            limits::max_evaluated_terms));
      }
      switch (term.op) {
        case Term::Op::literal: stack_.push_back(term.value); break;
        case Term::Op::name: stack_.push_back(lookup(term, line)); break;
        case Term::Op::negate:
          if (stack_.back() == std::numeric_limits<std::int64_t>::min()) {
            fail(line, term.column, "integer overflow (the value does not fit in 64 bits)");
          }
          stack_.back() = -stack_.back();
          break;
        default: {
          const std::int64_t b = stack_.back();
          stack_.pop_back();
          stack_.back() = apply(term, stack_.back(), b, line);
        }
      }
    }
    const std::int64_t result = stack_.back();
    if (result < std::numeric_limits<std::int32_t>::min() || result > std::numeric_limits<std::int32_t>::max()) {
      fail(line, expr.column, fmt::format("value {} is outside the INT32 range", result));
    }
    return result;
  }

  std::size_t resolve(const NodeRef& ref, int line) {
    const auto it = node_decls_.find(ref.name);
    if (it == node_decls_.end()) fail(line, ref.column, fmt::format("unknown node {}", ref.name));
    const NodeDecl& decl = it->second;
    if (!decl.is_array) {
      if (ref.index) fail(line, ref.index->column, fmt::format("node {} is not an array", ref.name));
      return decl.first;
    }
    if (!ref.index) fail(line, ref.column, fmt::format("node {} is an array; expected {}[index]", ref.name, ref.name));
    const std::int64_t index = eval(*ref.index, line);
    if (index < 0 || index >= decl.count) {
      fail(line, ref.index->column,
           fmt::format("index {} is out of range for {} (expected 0..{})", index, ref.name, decl.count - 1));
    }
    return decl.first + static_cast<std::size_t>(index);
  }

  End resolve(const LinkRef& ref, int line) {
    const std::size_t node = resolve(ref.node, line);
    const std::int64_t link = eval(ref.link, line);
    if (link < 0 || link > 3) {
      fail(line, ref.link.column, fmt::format("link index {} is out of range (expected 0..3)", link));
    }
    return End{node, static_cast<int>(link)};
  }

  void check_free(const End& end, const LinkRef& ref, int line) const {
    if (const int used_at = link_used_at_[end.node][static_cast<std::size_t>(end.link)]) {
      fail(line, ref.node.column, fmt::format("link {} of {} is already connected at line {}", end.link,
                                              topology_.nodes[end.node].name, used_at));
    }
  }

  void execute(const Statement& s, const ValStmt& val) {
    if (const auto it = vals_.find(val.name); it != vals_.end()) {
      fail(s.line, val.column, fmt::format("VAL {} is already defined at line {}", val.name, it->second.line));
    }
    const std::int64_t value = eval(val.value, s.line);
    vals_.emplace(std::string(val.name), Value{value, s.line});
  }

  void execute(const Statement& s, const NodeStmt& node) {
    std::int64_t count = 1;
    if (node.count) {
      count = eval(*node.count, s.line);
      if (count < 1 || count > limits::max_array_size) {
        fail(s.line, node.count->column,
             fmt::format("array size {} is out of range (expected 1..{})", count, limits::max_array_size));
      }
    }
    if (const auto it = node_decls_.find(node.name); it != node_decls_.end()) {
      fail(s.line, node.column, fmt::format("node {} is already declared at line {}", node.name, it->second.line));
    }
    std::int64_t wait = 0;
    if (node.wait) {
      wait = eval(*node.wait, s.line);
      if (wait < 0 || wait > t800::facts::max_wait_states) {
        fail(s.line, node.wait->column, fmt::format("WAIT {} is out of range (expected 0..{})", wait, t800::facts::max_wait_states));
      }
    }
    if (static_cast<std::size_t>(count) > limits::max_nodes - topology_.nodes.size()) {
      fail(s.line, node.column, fmt::format("more than {} processors in the network", limits::max_nodes));
    }
    spend(count - 1, s);  // each array element counts as a statement
    node_decls_.emplace(std::string(node.name),
                        NodeDecl{topology_.nodes.size(), count, node.count.has_value(), s.line});
    for (std::int64_t i = 0; i < count; ++i) {
      NodeSpec spec;
      spec.name = node.count ? fmt::format("{}[{}]", node.name, i) : std::string(node.name);
      spec.type = node.type;
      spec.speed_mhz = node.speed;
      spec.memory = node.memory;
      spec.code = node.code.value_or(node.memory);
      spec.wait_states = static_cast<int>(wait);
      spec.where = at(s.line, node.column);
      topology_.nodes.push_back(std::move(spec));
    }
    link_used_at_.resize(topology_.nodes.size(), {0, 0, 0, 0});
    node_has_process_.resize(topology_.nodes.size(), false);
  }

  void execute(const Statement& s, const ConnectStmt& connect) {
    const End from = resolve(connect.from, s.line);
    const End to = connect.host_column != 0 ? from : resolve(connect.to, s.line);
    std::int64_t speed = t800::facts::default_link_mbit_per_s;
    if (connect.speed) {
      speed = eval(*connect.speed, s.line);
      const auto& speeds = t800::facts::link_speeds_mbit_per_s;
      if (std::find(speeds.begin(), speeds.end(), speed) == speeds.end()) {
        fail(s.line, connect.speed->column,
             fmt::format("link speed {} Mbit/s is not supported (expected {})", speed, expected_list(speeds)));
      }
    }
    check_free(from, connect.from, s.line);
    if (connect.host_column != 0) {
      link_used_at_[from.node][static_cast<std::size_t>(from.link)] = s.line;
      topology_.connects.push_back(ConnectSpec{LinkEnd{topology_.nodes[from.node].name, from.link}, LinkEnd{std::string(kHostNode), 0},
                                               static_cast<int>(speed), at(s.line, s.column)});
      return;
    }
    if (from.node == to.node && from.link == to.link) {
      fail(s.line, connect.to.node.column,
           fmt::format("link {} of {} is connected to itself", to.link, topology_.nodes[to.node].name));
    }
    check_free(to, connect.to, s.line);
    link_used_at_[from.node][static_cast<std::size_t>(from.link)] = s.line;
    link_used_at_[to.node][static_cast<std::size_t>(to.link)] = s.line;
    topology_.connects.push_back(ConnectSpec{LinkEnd{topology_.nodes[from.node].name, from.link},
                                             LinkEnd{topology_.nodes[to.node].name, to.link},
                                             static_cast<int>(speed), at(s.line, s.column)});
  }

  void execute(const Statement& s, const ParStmt& par) {
    if (const auto it = vals_.find(par.var); it != vals_.end()) {
      fail(s.line, par.column,
           fmt::format("replicator variable {} is already defined as a VAL at line {}", par.var, it->second.line));
    }
    for (const Replicator& outer : replicators_) {
      if (outer.name == par.var) {
        fail(s.line, par.column,
             fmt::format("replicator variable {} is already used by an enclosing PAR at line {}", par.var, outer.line));
      }
    }
    const std::int64_t start = eval(par.start, s.line);
    const std::int64_t count = eval(par.count, s.line);
    if (count < 0) fail(s.line, par.count.column, fmt::format("replicator count {} is negative", count));
    if (start + count - 1 > std::numeric_limits<std::int32_t>::max()) {
      fail(s.line, par.start.column,
           fmt::format("replicator range {}..{} is outside the INT32 range", start, start + count - 1));
    }
    replicators_.push_back(Replicator{par.var, start, s.line});
    for (std::int64_t i = 0; i < count; ++i) {
      replicators_.back().value = start + i;  // back(): nested PARs may reallocate the vector
      for (const Statement& statement : par.body) run(statement);
    }
    replicators_.pop_back();
  }

  void execute(const Statement& s, const ProgramStmt& program) {
    if (!topology_.program.empty()) {
      fail(s.line, s.column,
           fmt::format("second PROGRAM line (the first is at line {})", topology_.program_where.line));
    }
    topology_.program = program.name;
    topology_.program_where = at(s.line, program.column);
  }

  void execute(const Statement& s, const PlaceStmt& place) {
    std::string process(place.process);
    for (const Expr& index : place.indices) process += fmt::format("[{}]", eval(index, s.line));
    const std::size_t node = resolve(place.node, s.line);
    if (const auto it = placed_at_.find(process); it != placed_at_.end()) {
      fail(s.line, place.column, fmt::format("process {} is already placed at line {}", process, it->second));
    }
    if (topology_.places.size() >= limits::max_places) {
      fail(s.line, s.column, fmt::format("more than {} processes placed", limits::max_places));
    }
    placed_at_.emplace(process, s.line);
    node_has_process_[node] = true;
    topology_.places.push_back(
        PlaceSpec{std::move(process), topology_.nodes[node].name, place.priority, at(s.line, s.column)});
  }

  void execute(const Statement& s, const ParamStmt& param) {
    if (const auto it = param_at_.find(param.name); it != param_at_.end()) {
      fail(s.line, param.column, fmt::format("PARAM {} is already set at line {}", param.name, it->second));
    }
    param_at_.emplace(std::string(param.name), s.line);
    topology_.params.push_back(ParamSpec{std::string(param.name), param.value, at(s.line, param.value_column),
                                         at(s.line, param.column)});
  }

  Topology topology_;
  std::map<std::string, Value, std::less<>> vals_;
  std::vector<Replicator> replicators_;  // innermost last
  std::map<std::string, NodeDecl, std::less<>> node_decls_;
  std::vector<std::array<int, 4>> link_used_at_;  // per node and link: line of its CONNECT, 0 if free
  std::vector<bool> node_has_process_;
  std::map<std::string, int, std::less<>> placed_at_;  // process name -> line of its PLACE
  std::map<std::string, int, std::less<>> param_at_;
  std::vector<std::int64_t> stack_;  // evaluation stack, kept to avoid reallocating
  std::int64_t statements_ = 0;
  std::int64_t terms_ = 0;
};

}  // namespace

Topology parse_topology(std::string_view text, std::string_view file_name) {
  const std::string file(file_name);
  if (text.size() > limits::max_file_bytes) {
    throw_error(file, 1, 1, fmt::format("file is larger than 16 MiB ({} bytes)", limits::max_file_bytes));
  }
  Parser parser(text, file);
  Expander expander(file);
  while (const std::optional<Statement> statement = parser.next_statement()) expander.run(*statement);
  return expander.finish();
}

Topology load_topology(const std::string& path) {
  auto file_error = [&](std::string_view what, int error) {
    return TopologyError(SourceLocation{path, 0, 0},
                         fmt::format("cannot {} file: {}", what, std::generic_category().message(error)));
  };
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw file_error("open", errno);
  // Read at most one chunk past the limit: enough for parse_topology to reject the size.
  std::string text;
  std::array<char, 65536> chunk{};
  while (text.size() <= limits::max_file_bytes) {
    const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), file.get());
    text.append(chunk.data(), n);
    if (n < chunk.size()) break;
  }
  if (std::ferror(file.get())) throw file_error("read", errno);
  return parse_topology(text, path);
}

}  // namespace t800emu::net
