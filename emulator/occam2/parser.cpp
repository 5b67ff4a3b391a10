#include "emulator/occam2/parser.hpp"

#include <fmt/format.h>

#include "emulator/occam2/lexer.hpp"

namespace t800emu::occam2 {

namespace {

using types::Prim;

// Deeper nesting (of constructs, parentheses and types together) than this is refused, so
// hostile input cannot exhaust the stack (docs/occam.md, "Limits").
constexpr int kMaxDepth = 200;

bool is_primitive_keyword(const Token& t, Prim* prim = nullptr) {
  if (t.kind != TokenKind::Keyword) return false;
  static const std::pair<const char*, Prim> kPrims[] = {
      {"BOOL", Prim::Bool},   {"BYTE", Prim::Byte},     {"INT", Prim::Int},       {"INT16", Prim::Int16},
      {"INT32", Prim::Int32}, {"INT64", Prim::Int64},   {"REAL32", Prim::Real32}, {"REAL64", Prim::Real64}};
  for (const auto& [word, p] : kPrims) {
    if (t.text == word) {
      if (prim != nullptr) *prim = p;
      return true;
    }
  }
  return false;
}

bool dyadic_op(const Token& t, Op* op) {
  static const std::pair<const char*, Op> kSymbols[] = {
      {"+", Op::Add},     {"-", Op::Sub},    {"*", Op::Mul}, {"/", Op::Div},  {"\\", Op::Rem}, {"/\\", Op::BitAnd},
      {"\\/", Op::BitOr}, {"><", Op::Xor},   {"<<", Op::Shl}, {">>", Op::Shr}, {"=", Op::Eq},   {"<>", Op::Ne},
      {"<", Op::Lt},      {">", Op::Gt},     {"<=", Op::Le}, {">=", Op::Ge}};
  static const std::pair<const char*, Op> kWords[] = {{"PLUS", Op::Plus},     {"MINUS", Op::Minus}, {"TIMES", Op::Times},
                                                      {"AND", Op::And},       {"OR", Op::Or},       {"AFTER", Op::After},
                                                      {"BITAND", Op::BitAnd}, {"BITOR", Op::BitOr}};
  if (t.kind == TokenKind::Symbol) {
    for (const auto& [s, o] : kSymbols) {
      if (t.text == s) { *op = o; return true; }
    }
  } else if (t.kind == TokenKind::Keyword) {
    for (const auto& [s, o] : kWords) {
      if (t.text == s) { *op = o; return true; }
    }
  }
  return false;
}

bool monadic_op(const Token& t, Op* op) {
  if (t.is_symbol("-")) { *op = Op::Neg; return true; }
  if (t.is_keyword("MINUS")) { *op = Op::ModNeg; return true; }
  if (t.is_keyword("NOT")) { *op = Op::Not; return true; }
  if (t.is_symbol("~") || t.is_keyword("BITNOT")) { *op = Op::BitNot; return true; }
  return false;
}

class Parser {
 public:
  Parser(const std::vector<Line>& lines, const Diagnostics& diag) : lines_(lines), diag_(diag) {}

  Program program() {
    Program p;
    while (has_line()) {
      if (indent() != 0) indentation_error(0);
      if (!spec_starts()) {
        diag_.error(ErrorClass::Syntax, peek().pos,
                    fmt::format("{} at the top level, expected a declaration such as PROC, FUNCTION, PROTOCOL or VAL",
                                found()));
      }
      p.specs.push_back(spec(0));
    }
    return p;
  }

 private:
  // ------------------------------------------------------------------- lines and tokens
  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) {
        parser.diag_.error(ErrorClass::Unsupported, parser.peek().pos,
                           fmt::format("nesting deeper than {} levels, expected a shallower program", kMaxDepth));
      }
    }
    ~DepthGuard() { --parser.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& parser;
  };

  bool has_line() const { return li_ < lines_.size(); }
  int indent() const { return lines_[li_].indent; }
  bool at_eol() const { return !has_line() || ti_ >= lines_[li_].tokens.size(); }

  const Token& peek(std::size_t k = 0) {
    if (has_line() && ti_ + k < lines_[li_].tokens.size()) return lines_[li_].tokens[ti_ + k];
    // A sentinel just past the last token of the line (or of the file).
    end_token_ = Token{TokenKind::Symbol, "", 0, {}};
    const std::vector<Token>* tokens = nullptr;
    if (has_line()) {
      tokens = &lines_[li_].tokens;
    } else if (!lines_.empty()) {
      tokens = &lines_.back().tokens;
    }
    if (tokens != nullptr && !tokens->empty()) {
      const Token& last = tokens->back();
      end_token_.pos = last.pos;
      end_token_.pos.column += last.kind == TokenKind::String ? 1 : static_cast<int>(last.text.size());
      if (last.kind == TokenKind::String) end_token_.pos = last.pos;
    }
    return end_token_;
  }

  std::string found() {
    if (!has_line()) return "the end of the file";
    if (at_eol()) return "the end of the line";
    const Token& t = peek();
    if (t.kind == TokenKind::String) return "a string";
    return fmt::format("'{}'", t.text);
  }

  [[noreturn]] void expected(const std::string& what) {
    diag_.error(ErrorClass::Syntax, peek().pos, fmt::format("unexpected {}, expected {}", found(), what));
  }

  Token next() {
    Token t = peek();
    if (!at_eol()) ++ti_;
    return t;
  }

  bool accept_symbol(const char* s) {
    if (!at_eol() && peek().is_symbol(s)) { ++ti_; return true; }
    return false;
  }
  bool accept_keyword(const char* s) {
    if (!at_eol() && peek().is_keyword(s)) { ++ti_; return true; }
    return false;
  }
  Token expect_symbol(const char* s, const std::string& what = "") {
    if (at_eol() || !peek().is_symbol(s)) expected(what.empty() ? fmt::format("'{}'", s) : what);
    return next();
  }
  Token expect_keyword(const char* s) {
    if (at_eol() || !peek().is_keyword(s)) expected(s);
    return next();
  }
  Token expect_name(const std::string& what) {
    if (at_eol() || peek().kind != TokenKind::Name) {
      if (!at_eol() && peek().kind == TokenKind::Keyword) {
        diag_.error(ErrorClass::Syntax, peek().pos,
                    fmt::format("'{}' is a reserved word, expected {}", peek().text, what));
      }
      expected(what);
    }
    return next();
  }

  void end_line() {
    if (!at_eol()) expected("the end of the line");
    ++li_;
    ti_ = 0;
  }

  [[noreturn]] void indentation_error(int want) {
    diag_.error(ErrorClass::Syntax, peek().pos,
                fmt::format("line indented to column {}, expected column {}", indent() + 1, want + 1));
  }

  // The single process of a WHILE, a choice, an alternative..., indented to `at`.
  ProcessPtr body(int at, const Token& owner) {
    if (!has_line() || indent() < at) {
      diag_.error(ErrorClass::Syntax, owner.pos,
                  fmt::format("{} has no process under it, expected a process indented to column {}", owner_name(owner),
                              at + 1));
    }
    if (indent() != at) indentation_error(at);
    return process(at);
  }

  static std::string owner_name(const Token& t) {
    if (t.kind == TokenKind::Keyword) return t.text;
    return fmt::format("'{}'", t.text);
  }

  // The end of a PROC, FUNCTION or PROTOCOL: a ':' on its own line at the declaration's column.
  void closing_colon(int at, const Token& owner) {
    if (!has_line() || indent() < at) {
      diag_.error(ErrorClass::Syntax, owner.pos,
                  fmt::format("{} is not closed, expected ':' on a line at column {}", owner_name(owner), at + 1));
    }
    if (indent() != at) indentation_error(at);
    expect_symbol(":", fmt::format("':' closing the {} at line {}", owner_name(owner), owner.pos.line));
    end_line();
  }

  // ------------------------------------------------------------------------------- types
  TypeSyntaxPtr type(bool allow_open) {
    DepthGuard guard(*this);
    auto t = std::make_shared<TypeSyntax>();
    t->pos = peek().pos;
    while (!at_eol() && peek().is_symbol("[")) {
      next();
      if (accept_symbol("]")) {
        if (!allow_open) {
          diag_.error(ErrorClass::Syntax, t->pos, "an open array type '[]' is allowed only for a parameter, expected a size such as [10]");
        }
        t->dims.push_back(nullptr);
      } else {
        t->dims.push_back(expression());
        expect_symbol("]", "']' closing the array size");
      }
    }
    Prim p{};
    if (!at_eol() && is_primitive_keyword(peek(), &p)) {
      next();
      t->base = p;
    } else if (accept_keyword("CHAN")) {
      expect_keyword("OF");
      t->base = Prim::Chan;
      t->protocol = channel_protocol();
    } else if (accept_keyword("TIMER")) {
      t->base = Prim::Timer;
    } else if (!at_eol() && peek().is_keyword("PORT")) {
      diag_.error(ErrorClass::Unsupported, peek().pos, "PORT is not supported, expected a type such as INT or CHAN OF INT");
    } else {
      expected("a type such as INT, REAL32, [4]BYTE or CHAN OF INT");
    }
    return t;
  }

  std::unique_ptr<ProtocolSyntax> channel_protocol() {
    auto p = std::make_unique<ProtocolSyntax>();
    p->pos = peek().pos;
    if (!at_eol() && peek().is_keyword("ANY")) {
      diag_.error(ErrorClass::Unsupported, peek().pos, "CHAN OF ANY is not supported, expected a protocol such as INT or a PROTOCOL name");
    }
    if (!at_eol() && peek().kind == TokenKind::Name) {
      p->name = next().text;
      return p;
    }
    p->items.push_back(protocol_item());
    return p;
  }

  ProtocolItemSyntax protocol_item() {
    ProtocolItemSyntax item;
    item.type = type(false);
    if (accept_symbol("::")) {
      if (at_eol() || !peek().is_symbol("[") || !peek(1).is_symbol("]")) {
        expected("'[]' and the element type of a counted array, such as INT::[]BYTE");
      }
      item.counted_element = type(true);
    }
    return item;
  }

  // ------------------------------------------------------------------- specifications
  // Whether the current line starts a specification (a declaration, abbreviation or definition).
  bool spec_starts() {
    if (at_eol()) return false;
    const Token& t = peek();
    if (is_primitive_keyword(t)) return true;
    if (t.is_keyword("VAL") || t.is_keyword("PROC") || t.is_keyword("PROTOCOL") || t.is_keyword("CHAN") ||
        t.is_keyword("TIMER") || t.is_keyword("PLACE")) {
      return true;
    }
    if (t.kind == TokenKind::Name && peek(1).is_keyword("IS")) return true;
    if (t.is_symbol("[")) {  // `[4]INT x:` rather than `[a FROM 0 FOR 2] := b`
      const auto& tokens = lines_[li_].tokens;
      int depth = 0;
      for (std::size_t i = ti_; i < tokens.size(); ++i) {
        if (tokens[i].is_symbol("[")) ++depth;
        if (tokens[i].is_symbol("]") && --depth == 0) {
          if (i + 1 >= tokens.size()) return false;
          const Token& after = tokens[i + 1];
          return is_primitive_keyword(after) || after.is_symbol("[") || after.is_keyword("CHAN") ||
                 after.is_keyword("TIMER");
        }
      }
    }
    return false;
  }

  DeclPtr new_decl(DeclKind kind, const Token& name, const Spec* spec) {
    auto d = std::make_unique<Decl>();
    d->kind = kind;
    d->name = name.text;
    d->pos = name.pos;
    d->spec = spec;
    return d;
  }

  SpecPtr spec(int at) {
    DepthGuard guard(*this);
    auto s = std::make_unique<Spec>();
    const Token first = peek();
    s->pos = first.pos;
    if (first.is_keyword("PLACE")) {
      diag_.error(ErrorClass::Unsupported, first.pos, "PLACE is not supported, expected a declaration without placement");
    }
    if (accept_keyword("PROC")) {
      proc(*s, at, first);
      return s;
    }
    if (accept_keyword("PROTOCOL")) {
      protocol(*s, at, first);
      return s;
    }
    if (accept_keyword("VAL")) {
      s->is_val = true;
      if (!(peek().kind == TokenKind::Name && peek(1).is_keyword("IS"))) s->type = type(true);
      const Token name = expect_name("the name being abbreviated");
      if (accept_keyword("RETYPES")) {
        s->kind = SpecKind::Retypes;
      } else {
        expect_keyword("IS");
        s->kind = SpecKind::Abbreviation;
      }
      s->names.push_back(new_decl(s->kind == SpecKind::Retypes ? DeclKind::Retypes : DeclKind::ValAbbreviation, name, s.get()));
      s->names.back()->is_val = true;
      s->value = expression();
      expect_symbol(":", "':' at the end of the abbreviation");
      end_line();
      return s;
    }
    if (peek().kind == TokenKind::Name && peek(1).is_keyword("IS")) {
      const Token name = next();
      next();
      s->kind = SpecKind::Abbreviation;
      s->names.push_back(new_decl(DeclKind::Abbreviation, name, s.get()));
      s->value = expression();
      expect_symbol(":", "':' at the end of the abbreviation");
      end_line();
      return s;
    }
    TypeSyntaxPtr t = type(true);  // `[]INT v IS ...:`; a declaration's open `[]` is refused by the checker
    if (!at_eol() && (peek().is_keyword("FUNCTION") || peek().is_symbol(","))) {
      s->results.push_back(t);
      while (accept_symbol(",")) s->results.push_back(type(false));
      function(*s, at, first);
      return s;
    }
    s->type = t;
    const Token name = expect_name("a name to declare");
    if (accept_keyword("IS") || (peek().is_keyword("RETYPES") && accept_keyword("RETYPES"))) {
      const bool retypes = lines_[li_].tokens[ti_ - 1].is_keyword("RETYPES");
      s->kind = retypes ? SpecKind::Retypes : SpecKind::Abbreviation;
      s->names.push_back(new_decl(retypes ? DeclKind::Retypes : DeclKind::Abbreviation, name, s.get()));
      s->value = expression();
      expect_symbol(":", "':' at the end of the abbreviation");
      end_line();
      return s;
    }
    s->kind = SpecKind::Declaration;
    const DeclKind kind = t->base == Prim::Chan ? DeclKind::Channel : t->base == Prim::Timer ? DeclKind::Timer : DeclKind::Variable;
    s->names.push_back(new_decl(kind, name, s.get()));
    while (accept_symbol(",")) s->names.push_back(new_decl(kind, expect_name("a name to declare after ','"), s.get()));
    expect_symbol(":", "':' at the end of the declaration");
    end_line();
    return s;
  }

  std::vector<Formal> formals() {
    std::vector<Formal> out;
    expect_symbol("(", "'(' and the parameters");
    if (accept_symbol(")")) return out;
    for (;;) {
      Formal f;
      f.pos = peek().pos;
      if (!out.empty() && peek().kind == TokenKind::Name && (peek(1).is_symbol(",") || peek(1).is_symbol(")"))) {
        f.is_val = out.back().is_val;  // `VAL INT x, y`: y is a VAL INT too
        f.type = out.back().type;
      } else {
        f.is_val = accept_keyword("VAL");
        f.type = type(true);
      }
      const Token name = expect_name("a parameter name");
      f.decl = new_decl(DeclKind::Formal, name, nullptr);
      f.decl->is_val = f.is_val;
      f.decl->index = static_cast<int>(out.size());
      out.push_back(std::move(f));
      if (accept_symbol(")")) break;
      expect_symbol(",", "',' or ')' in the parameter list");
    }
    return out;
  }

  void proc(Spec& s, int at, const Token& first) {
    s.kind = SpecKind::Proc;
    const Token name = expect_name("the PROC's name");
    s.names.push_back(new_decl(DeclKind::Proc, name, &s));
    s.formals = formals();
    end_line();
    s.body = body(at + 2, first);
    closing_colon(at, first);
  }

  void function(Spec& s, int at, const Token& first) {
    s.kind = SpecKind::Function;
    const Token fn = expect_keyword("FUNCTION");
    const Token name = expect_name("the FUNCTION's name");
    s.names.push_back(new_decl(DeclKind::Function, name, &s));
    s.formals = formals();
    if (accept_keyword("IS")) {  // INT FUNCTION f(VAL INT x) IS x + 1 :
      s.result_values = expression_list();
      expect_symbol(":", "':' at the end of the FUNCTION");
      end_line();
      return;
    }
    end_line();
    const int inner = at + 2;
    while (has_line() && indent() == inner && !peek().is_keyword("VALOF") && spec_starts()) {
      s.valof_specs.push_back(spec(inner));
    }
    if (!has_line() || indent() != inner || !peek().is_keyword("VALOF")) {
      if (has_line() && indent() > inner) indentation_error(inner);
      if (has_line() && indent() == inner) expected("VALOF");
      diag_.error(ErrorClass::Syntax, fn.pos, fmt::format("FUNCTION has no body, expected VALOF at column {}", inner + 1));
    }
    const Token valof = next();
    end_line();
    s.body = body(inner + 2, valof);
    if (!has_line() || indent() != inner + 2 || !peek().is_keyword("RESULT")) {
      if (has_line() && indent() == inner + 2) expected("RESULT");
      diag_.error(ErrorClass::Syntax, valof.pos,
                  fmt::format("VALOF has no RESULT, expected RESULT at column {} after its process", inner + 3));
    }
    next();
    s.result_values = expression_list();
    end_line();
    closing_colon(at, first);
  }

  std::vector<ProtocolItemSyntax> protocol_items() {
    std::vector<ProtocolItemSyntax> items;
    items.push_back(protocol_item());
    while (accept_symbol(";")) items.push_back(protocol_item());
    return items;
  }

  void protocol(Spec& s, int at, const Token& first) {
    s.kind = SpecKind::Protocol;
    const Token name = expect_name("the PROTOCOL's name");
    s.names.push_back(new_decl(DeclKind::Protocol, name, &s));
    if (accept_keyword("IS")) {
      s.protocol_items = protocol_items();
      expect_symbol(":", "':' at the end of the PROTOCOL");
      end_line();
      return;
    }
    end_line();
    s.tagged = true;
    if (!has_line() || indent() != at + 2 || !peek().is_keyword("CASE")) {
      if (has_line() && indent() == at + 2) expected("CASE (a tagged protocol) or IS on the PROTOCOL line");
      diag_.error(ErrorClass::Syntax, first.pos, fmt::format("PROTOCOL has no body, expected CASE at column {}", at + 3));
    }
    const Token case_token = next();
    end_line();
    while (has_line() && indent() >= at + 4) {
      if (indent() != at + 4) indentation_error(at + 4);
      TagSyntax tag;
      tag.pos = peek().pos;
      tag.name = expect_name("a tag name").text;
      if (accept_symbol(";")) tag.items = protocol_items();
      end_line();
      s.tags.push_back(std::move(tag));
    }
    if (s.tags.empty()) {
      diag_.error(ErrorClass::Syntax, case_token.pos, fmt::format("CASE protocol has no tags, expected tags at column {}", at + 5));
    }
    closing_colon(at, first);
  }

  // --------------------------------------------------------------------------- processes
  ProcessPtr make(ProcessKind kind, Position pos) {
    auto p = std::make_unique<Process>();
    p->kind = kind;
    p->pos = pos;
    return p;
  }

  ProcessPtr process(int at) {
    DepthGuard guard(*this);
    if (spec_starts()) {
      auto p = make(ProcessKind::Scoped, peek().pos);
      while (has_line() && indent() == at && spec_starts()) p->specs.push_back(spec(at));
      if (!has_line() || indent() != at) {
        if (has_line() && indent() > at) indentation_error(at);
        diag_.error(ErrorClass::Syntax, p->specs.back()->pos,
                    fmt::format("declaration is not followed by a process, expected a process at column {}", at + 1));
      }
      p->body.push_back(process(at));
      return p;
    }
    const Token first = peek();
    if (first.is_keyword("SKIP") || first.is_keyword("STOP")) {
      next();
      end_line();
      return make(first.text == "SKIP" ? ProcessKind::Skip : ProcessKind::Stop, first.pos);
    }
    if (first.is_keyword("PRI")) {
      next();
      if (!at_eol() && peek().is_keyword("PAR")) return construct(at, ProcessKind::Par, first, true);
      if (!at_eol() && peek().is_keyword("ALT")) return construct(at, ProcessKind::Alt, first, true);
      expected("PAR or ALT after PRI");
    }
    if (first.is_keyword("SEQ")) return construct(at, ProcessKind::Seq, first, false);
    if (first.is_keyword("PAR")) return construct(at, ProcessKind::Par, first, false);
    if (first.is_keyword("ALT")) return construct(at, ProcessKind::Alt, first, false);
    if (first.is_keyword("IF")) return construct(at, ProcessKind::If, first, false);
    if (first.is_keyword("WHILE")) {
      next();
      auto p = make(ProcessKind::While, first.pos);
      p->values.push_back(expression());
      end_line();
      p->body.push_back(body(at + 2, first));
      return p;
    }
    if (first.is_keyword("CASE")) return case_process(at, first);
    if (first.is_keyword("VALOF")) {
      diag_.error(ErrorClass::Unsupported, first.pos, "VALOF outside a FUNCTION is not supported, expected a FUNCTION definition");
    }
    if (first.kind == TokenKind::Name || first.is_symbol("[")) return simple(at);
    expected("a process (SKIP, STOP, SEQ, PAR, IF, ALT, WHILE, CASE, an assignment, an input, an output or a PROC call)");
  }

  std::optional<Replicator> replicator() {
    if (at_eol() || peek().kind != TokenKind::Name || !peek(1).is_symbol("=")) return std::nullopt;
    Replicator r;
    const Token name = next();
    r.pos = name.pos;
    next();
    r.index = new_decl(DeclKind::Replicator, name, nullptr);
    r.index->is_val = true;
    r.base = expression();
    expect_keyword("FOR");
    r.count = expression();
    return r;
  }

  ProcessPtr construct(int at, ProcessKind kind, const Token& first, bool priority) {
    const Token keyword = next();  // SEQ, PAR, ALT or IF (after PRI)
    auto p = make(kind, first.pos);
    p->priority = priority;
    p->replicator = replicator();
    end_line();
    const int inner = at + 2;
    if (!has_line() || indent() < inner) {
      diag_.error(ErrorClass::Syntax, keyword.pos,
                  fmt::format("{} has no {} under it, expected {} indented to column {}", keyword.text,
                              kind == ProcessKind::If ? "choice" : kind == ProcessKind::Alt ? "alternative" : "process",
                              kind == ProcessKind::If ? "a condition" : kind == ProcessKind::Alt ? "a guard" : "a process",
                              inner + 1));
    }
    while (has_line() && indent() >= inner) {
      if (indent() != inner) indentation_error(inner);
      if (p->replicator && kind != ProcessKind::Seq && kind != ProcessKind::Par &&
          (kind == ProcessKind::If ? !p->choices.empty() : !p->alternatives.empty())) {
        expected(fmt::format("one {} under a replicated {}", kind == ProcessKind::If ? "choice" : "alternative", keyword.text));
      }
      if (p->replicator && (kind == ProcessKind::Seq || kind == ProcessKind::Par) && !p->body.empty()) {
        expected(fmt::format("one process under a replicated {} (use a SEQ for several)", keyword.text));
      }
      switch (kind) {
        case ProcessKind::If: p->choices.push_back(choice(inner)); break;
        case ProcessKind::Alt: p->alternatives.push_back(alternative(inner)); break;
        default: p->body.push_back(process(inner)); break;
      }
    }
    return p;
  }

  Choice choice(int at) {
    DepthGuard guard(*this);
    Choice c;
    c.pos = peek().pos;
    while (has_line() && indent() == at && spec_starts()) c.specs.push_back(spec(at));
    if (!has_line() || indent() != at) expected("a choice after the declarations");
    if (peek().is_keyword("IF")) {
      c.process = process(at);
      return c;
    }
    const Token first = peek();
    c.condition = expression();
    end_line();
    c.process = body(at + 2, first);
    return c;
  }

  ProcessPtr case_process(int at, const Token& first) {
    next();
    auto p = make(ProcessKind::Case, first.pos);
    p->values.push_back(expression());
    end_line();
    const int inner = at + 2;
    if (!has_line() || indent() < inner) {
      diag_.error(ErrorClass::Syntax, first.pos, fmt::format("CASE has no options, expected options indented to column {}", inner + 1));
    }
    while (has_line() && indent() >= inner) {
      if (indent() != inner) indentation_error(inner);
      Option o;
      o.pos = peek().pos;
      while (has_line() && indent() == inner && spec_starts()) o.specs.push_back(spec(inner));
      if (!has_line() || indent() != inner) expected("a CASE option after the declarations");
      const Token label = peek();
      if (accept_keyword("ELSE")) {
        o.is_else = true;
      } else {
        o.labels = expression_list();
      }
      end_line();
      o.process = body(inner + 2, label);
      p->options.push_back(std::move(o));
    }
    return p;
  }

  // Whether the current line has `&` outside brackets: an ALT guard with a precondition.
  bool has_precondition() {
    const auto& tokens = lines_[li_].tokens;
    int depth = 0;
    for (std::size_t i = ti_; i < tokens.size(); ++i) {
      if (tokens[i].is_symbol("(") || tokens[i].is_symbol("[")) ++depth;
      if (tokens[i].is_symbol(")") || tokens[i].is_symbol("]")) --depth;
      if (depth == 0 && tokens[i].is_symbol("&")) return true;
    }
    return false;
  }

  Alternative alternative(int at) {
    DepthGuard guard(*this);
    Alternative a;
    a.pos = peek().pos;
    while (has_line() && indent() == at && spec_starts()) a.specs.push_back(spec(at));
    if (!has_line() || indent() != at) expected("an alternative after the declarations");
    if (peek().is_keyword("ALT") || (peek().is_keyword("PRI") && peek(1).is_keyword("ALT"))) {
      a.guard_kind = GuardKind::Nested;
      a.process = process(at);
      return a;
    }
    const Token first = peek();
    if (has_precondition()) {
      a.precondition = expression();
      expect_symbol("&");
    }
    if (!at_eol() && peek().is_keyword("SKIP")) {
      next();
      a.guard_kind = GuardKind::Skip;
    } else {
      const Token chan = peek();
      if (at_eol() || (chan.kind != TokenKind::Name && !chan.is_symbol("["))) {
        expected("a guard: an input 'c ? x', a timeout 'tim ? AFTER t' or SKIP");
      }
      ExprPtr channel = operand();
      const Token q = expect_symbol("?", "'?' in an input guard (an ALT guard is an input, a timeout or SKIP)");
      a.guard = input_rest(at, std::move(channel), chan.pos);
      a.guard_kind = a.guard->kind == ProcessKind::Delay       ? GuardKind::Timer
                     : a.guard->kind == ProcessKind::CaseInput ? GuardKind::CaseInput
                                                               : GuardKind::Input;
      (void)q;
      if (a.guard_kind == GuardKind::CaseInput) return a;  // its variants carry the processes
    }
    if (a.guard_kind != GuardKind::CaseInput) end_line();
    a.process = body(at + 2, first);
    return a;
  }

  // After `c ?`: AFTER t, CASE (variants on the next lines), or the items. Leaves the line
  // unfinished except for CASE, which consumes its variants.
  ProcessPtr input_rest(int at, ExprPtr channel, Position pos) {
    if (accept_keyword("AFTER")) {
      auto p = make(ProcessKind::Delay, pos);
      p->channel = std::move(channel);
      p->values.push_back(expression());
      return p;
    }
    if (!at_eol() && peek().is_keyword("CASE")) {
      const Token c = next();
      auto p = make(ProcessKind::CaseInput, pos);
      p->channel = std::move(channel);
      if (!at_eol()) {
        diag_.error(ErrorClass::Unsupported, peek().pos,
                    "the one-line tagged input 'c ? CASE tag' is not supported, expected the variants on the following lines");
      }
      end_line();
      const int inner = at + 2;
      if (!has_line() || indent() < inner) {
        diag_.error(ErrorClass::Syntax, c.pos, fmt::format("'? CASE' has no variants, expected tags indented to column {}", inner + 1));
      }
      while (has_line() && indent() >= inner) {
        if (indent() != inner) indentation_error(inner);
        Variant v;
        v.pos = peek().pos;
        while (has_line() && indent() == inner && spec_starts()) v.specs.push_back(spec(inner));
        if (!has_line() || indent() != inner) expected("a variant after the declarations");
        const Token tag = expect_name("a tag of the channel's protocol");
        v.tag = tag.text;
        while (accept_symbol(";")) v.items.push_back(io_item());
        end_line();
        v.process = body(inner + 2, tag);
        p->variants.push_back(std::move(v));
      }
      return p;
    }
    auto p = make(ProcessKind::Input, pos);
    p->channel = std::move(channel);
    p->items.push_back(io_item());
    while (accept_symbol(";")) p->items.push_back(io_item());
    return p;
  }

  IoItem io_item() {
    IoItem item;
    item.value = expression();
    if (accept_symbol("::")) item.array = expression();
    return item;
  }

  ProcessPtr simple(int at) {
    const Token first = peek();
    if (first.kind == TokenKind::Name && peek(1).is_symbol("(")) {
      next();
      auto p = make(ProcessKind::Call, first.pos);
      p->name = first.text;
      p->values = arguments();
      end_line();
      return p;
    }
    ExprPtr target = operand();
    if (accept_symbol("!")) {
      auto p = make(ProcessKind::Output, first.pos);
      p->channel = std::move(target);
      p->items.push_back(io_item());
      while (accept_symbol(";")) p->items.push_back(io_item());
      end_line();
      return p;
    }
    if (accept_symbol("?")) {
      ProcessPtr p = input_rest(at, std::move(target), first.pos);
      if (p->kind != ProcessKind::CaseInput) end_line();
      return p;
    }
    auto p = make(ProcessKind::Assign, first.pos);
    p->targets.push_back(std::move(target));
    while (accept_symbol(",")) p->targets.push_back(operand());
    expect_symbol(":=", p->targets.size() > 1 ? "':=' after the variables" : "':=', '!', '?' or '(' after the name");
    p->values = expression_list();
    end_line();
    return p;
  }

  std::vector<ExprPtr> arguments() {
    std::vector<ExprPtr> args;
    expect_symbol("(");
    if (accept_symbol(")")) return args;
    args.push_back(expression());
    while (accept_symbol(",")) args.push_back(expression());
    expect_symbol(")", "',' or ')' in the argument list");
    return args;
  }

  // ------------------------------------------------------------------------- expressions
  ExprPtr make_expr(ExprKind kind, Position pos) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->pos = pos;
    return e;
  }

  std::vector<ExprPtr> expression_list() {
    std::vector<ExprPtr> list;
    list.push_back(expression());
    while (accept_symbol(",")) list.push_back(expression());
    return list;
  }

  // occam 2 has no operator precedence: an expression is an operand, a monadic operator and
  // its operand, one dyadic operator between two operands, or a conversion (Reference Manual
  // §4). `a + b * c` must be written `a + (b * c)`.
  ExprPtr expression() {
    DepthGuard guard(*this);
    if (at_eol()) expected("an expression");
    const Token first = peek();
    Prim prim{};
    if (is_primitive_keyword(first, &prim)) {  // conversion: REAL32 ROUND x
      auto e = make_expr(ExprKind::Conversion, first.pos);
      e->target = type(false);
      if (accept_keyword("ROUND")) {
        e->mode = ConversionMode::Round;
      } else if (accept_keyword("TRUNC")) {
        e->mode = ConversionMode::Trunc;
      }
      e->operands.push_back(operand());
      no_second_operator(*e);
      return e;
    }
    if (first.is_keyword("MOSTPOS") || first.is_keyword("MOSTNEG")) {
      next();
      auto e = make_expr(first.text == "MOSTPOS" ? ExprKind::MostPos : ExprKind::MostNeg, first.pos);
      e->target = type(false);
      no_second_operator(*e);
      return e;
    }
    bool monadic = false;
    ExprPtr e = monadic_or_operand(&monadic);
    Op op{};
    if (!at_eol() && dyadic_op(peek(), &op)) {
      if (monadic) {
        diag_.error(ErrorClass::Syntax, peek().pos,
                    fmt::format("operator '{}' after a monadic operator's operand: occam has no precedence, expected "
                                "parentheses such as '({} x) {} y'",
                                peek().text, e->kind == ExprKind::Size ? "SIZE" : to_string(e->op), peek().text));
      }
      const Token op_token = next();
      auto d = make_expr(ExprKind::Dyadic, op_token.pos);
      d->op = op;
      d->operands.push_back(std::move(e));
      d->operands.push_back(monadic_or_operand());
      no_second_operator(*d);
      return d;
    }
    return e;
  }

  void no_second_operator(const Expr& e) {
    Op op{};
    if (!at_eol() && dyadic_op(peek(), &op)) {
      diag_.error(ErrorClass::Syntax, peek().pos,
                  fmt::format("operator '{}' after {}: occam has no operator precedence, expected parentheses around "
                              "each operation",
                              peek().text,
                              e.kind == ExprKind::Dyadic       ? fmt::format("'{}'", to_string(e.op))
                              : e.kind == ExprKind::Conversion ? std::string("a conversion")
                                                               : std::string(e.kind == ExprKind::MostPos ? "MOSTPOS" : "MOSTNEG")));
    }
  }

  // `*monadic` tells whether a monadic operator (or SIZE) was applied, unparenthesised.
  ExprPtr monadic_or_operand(bool* monadic = nullptr) {
    const Token t = peek();
    Op op{};
    if (monadic != nullptr) *monadic = !at_eol() && (monadic_op(t, &op) || t.is_keyword("SIZE"));
    if (!at_eol() && monadic_op(t, &op)) {
      DepthGuard guard(*this);
      next();
      auto e = make_expr(ExprKind::Monadic, t.pos);
      e->op = op;
      e->operands.push_back(monadic_or_operand());
      return e;
    }
    if (!at_eol() && t.is_keyword("SIZE")) {
      DepthGuard guard(*this);
      next();
      auto e = make_expr(ExprKind::Size, t.pos);
      e->operands.push_back(operand());
      return e;
    }
    return operand();
  }

  // A literal's optional `(TYPE)`: 2.5(REAL32), 10(BYTE).
  void literal_type(Expr& e) {
    if (!at_eol() && peek().is_symbol("(") && is_primitive_keyword(peek(1)) && peek(2).is_symbol(")")) {
      next();
      e.target = type(false);
      next();
    }
  }

  ExprPtr operand() {
    DepthGuard guard(*this);
    if (at_eol()) expected("an operand");
    const Token t = peek();
    ExprPtr e;
    if (t.kind == TokenKind::Integer || t.kind == TokenKind::Real || t.kind == TokenKind::Byte) {
      next();
      e = make_expr(ExprKind::Literal, t.pos);
      e->literal = t.kind == TokenKind::Integer ? LiteralKind::Integer : t.kind == TokenKind::Real ? LiteralKind::Real : LiteralKind::Byte;
      e->text = t.text;
      e->value = t.value;
      literal_type(*e);
    } else if (t.kind == TokenKind::String) {
      next();
      e = make_expr(ExprKind::String, t.pos);
      e->text = t.text;
    } else if (t.is_keyword("TRUE") || t.is_keyword("FALSE")) {
      next();
      e = make_expr(ExprKind::Literal, t.pos);
      e->literal = LiteralKind::Bool;
      e->text = t.text;
      e->value = t.text == "TRUE" ? 1 : 0;
    } else if (t.is_symbol("(")) {
      next();
      if (!at_eol() && peek().is_keyword("VALOF")) {
        diag_.error(ErrorClass::Unsupported, peek().pos, "a VALOF in an expression is not supported, expected a FUNCTION call");
      }
      e = expression();
      expect_symbol(")", "')' closing the '(' at column " + std::to_string(t.pos.column));
    } else if (t.is_symbol("[")) {
      next();
      ExprPtr first = expression();
      if (!at_eol() && (peek().is_keyword("FROM") || peek().is_keyword("FOR"))) {
        e = make_expr(ExprKind::Slice, t.pos);
        e->operands.push_back(std::move(first));
        e->operands.push_back(accept_keyword("FROM") ? expression() : nullptr);
        e->operands.push_back(accept_keyword("FOR") ? expression() : nullptr);
        expect_symbol("]", "']' closing the slice");
      } else {
        e = make_expr(ExprKind::Table, t.pos);
        e->operands.push_back(std::move(first));
        while (accept_symbol(",")) e->operands.push_back(expression());
        expect_symbol("]", "',' or ']' in the table");
      }
    } else if (t.kind == TokenKind::Name) {
      next();
      if (!at_eol() && peek().is_symbol("(")) {
        e = make_expr(ExprKind::Call, t.pos);
        e->text = t.text;
        e->operands = arguments();
      } else {
        e = make_expr(ExprKind::Name, t.pos);
        e->text = t.text;
      }
    } else {
      expected("an operand (a name, a literal, a table or a parenthesised expression)");
    }
    while (!at_eol() && peek().is_symbol("[")) {
      const Token open = next();
      auto s = make_expr(ExprKind::Subscript, open.pos);
      s->operands.push_back(std::move(e));
      s->operands.push_back(expression());
      expect_symbol("]", "']' closing the subscript");
      e = std::move(s);
    }
    return e;
  }

  const std::vector<Line>& lines_;
  const Diagnostics& diag_;
  std::size_t li_ = 0;
  std::size_t ti_ = 0;
  int depth_ = 0;
  Token end_token_;
};

}  // namespace

const char* to_string(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Rem: return "\\";
    case Op::Plus: return "PLUS";
    case Op::Minus: return "MINUS";
    case Op::Times: return "TIMES";
    case Op::BitAnd: return "/\\";
    case Op::BitOr: return "\\/";
    case Op::Xor: return "><";
    case Op::Shl: return "<<";
    case Op::Shr: return ">>";
    case Op::And: return "AND";
    case Op::Or: return "OR";
    case Op::Eq: return "=";
    case Op::Ne: return "<>";
    case Op::Lt: return "<";
    case Op::Gt: return ">";
    case Op::Le: return "<=";
    case Op::Ge: return ">=";
    case Op::After: return "AFTER";
    case Op::Neg: return "-";
    case Op::ModNeg: return "MINUS";
    case Op::Not: return "NOT";
    case Op::BitNot: return "~";
  }
  return "?";
}

Program parse(const std::vector<Line>& lines, const Diagnostics& diagnostics) {
  return Parser(lines, diagnostics).program();
}

Program parse_text(FileSet& files, const std::string& path, const std::string& text) {
  const int root = files.add(path, text);
  const std::vector<Line> lines = lex(files, root);
  return parse(lines, Diagnostics(files));
}

}  // namespace t800emu::occam2
