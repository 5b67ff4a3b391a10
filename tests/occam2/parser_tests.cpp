// The parser, construct by construct: the AST shape of each (not checked; checker_tests.cpp
// checks them).
#include <catch2/catch.hpp>

#include "tests/occam2/support.hpp"

using namespace occam2_test;
using t800emu::occam2::types::Prim;

namespace {
// The body of the only PROC of `text`.
const Process& body_of(const Program& p) { return *p.specs.at(0)->body; }
}  // namespace

TEST_CASE("a PROC with VAL, reference, channel and open-array parameters") {
  const Program p = parsed("PROC p (VAL INT a, b, REAL32 r, CHAN OF INT c, []BYTE s)\n  SKIP\n:\n");
  REQUIRE(p.specs.size() == 1);
  const Spec& s = *p.specs[0];
  CHECK(s.kind == SpecKind::Proc);
  REQUIRE(s.formals.size() == 5);
  CHECK(s.formals[0].is_val);
  CHECK(s.formals[1].is_val);  // `VAL INT a, b`: b too
  CHECK(s.formals[1].type == s.formals[0].type);
  CHECK(!s.formals[2].is_val);
  CHECK(s.formals[3].type->base == Prim::Chan);
  CHECK(s.formals[4].type->dims.size() == 1);
  CHECK(s.formals[4].type->dims[0] == nullptr);  // open
  CHECK(body_of(p).kind == ProcessKind::Skip);
}

TEST_CASE("SEQ, PAR and PRI PAR hold their components, a replicator its index, base and count") {
  const Program p = parsed(in_proc("  SEQ\n    PAR\n      SKIP\n      STOP\n    PRI PAR\n      SKIP\n    SEQ i = 0 FOR 4\n      SKIP\n"));
  const Process& seq = body_of(p);
  REQUIRE(seq.kind == ProcessKind::Seq);
  REQUIRE(seq.body.size() == 3);
  CHECK(seq.body[0]->kind == ProcessKind::Par);
  CHECK(seq.body[0]->body.size() == 2);
  CHECK(seq.body[0]->body[1]->kind == ProcessKind::Stop);
  CHECK(seq.body[1]->priority);
  const Process& rep = *seq.body[2];
  REQUIRE(rep.replicator.has_value());
  CHECK(rep.replicator->index->name == "i");
  CHECK(rep.replicator->count->value == 4);
  CHECK(rep.pos.line == 8);
  CHECK(rep.pos.column == 5);
}

TEST_CASE("mixing operators without parentheses is an error, with them it parses") {
  const Program p = parsed(in_proc("  INT x:\n  x := (1 + 2) * 3\n"));
  const Process& assign = *body_of(p).body[0];
  REQUIRE(assign.kind == ProcessKind::Assign);
  const Expr& e = *assign.values[0];
  CHECK(e.kind == ExprKind::Dyadic);
  CHECK(e.op == Op::Mul);
  CHECK(e.operands[0]->op == Op::Add);
  const Failure f = failure(in_proc("  INT x:\n  x := 1 + 2 * 3\n"));
  CHECK(f.error_class == ErrorClass::Syntax);
  CHECK(f.message.rfind("t.occ:3:14: error: operator '*' after '+'", 0) == 0);
}

TEST_CASE("every dyadic operator, monadic operator and conversion has its node") {
  const std::pair<const char*, Op> dyadic[] = {
      {"+", Op::Add}, {"-", Op::Sub}, {"*", Op::Mul}, {"/", Op::Div}, {"\\", Op::Rem}, {"PLUS", Op::Plus},
      {"MINUS", Op::Minus}, {"TIMES", Op::Times}, {"/\\", Op::BitAnd}, {"\\/", Op::BitOr}, {"><", Op::Xor},
      {"<<", Op::Shl}, {">>", Op::Shr}, {"AND", Op::And}, {"OR", Op::Or}, {"=", Op::Eq}, {"<>", Op::Ne},
      {"<", Op::Lt}, {">", Op::Gt}, {"<=", Op::Le}, {">=", Op::Ge}, {"AFTER", Op::After}};
  for (const auto& [text, op] : dyadic) {
    const Program p = parsed(in_proc(std::string("  x := a ") + text + " b\n"));
    const Expr& e = *body_of(p).values[0];
    CHECK(e.kind == ExprKind::Dyadic);
    CHECK(e.op == op);
  }
  const std::pair<const char*, Op> monadic[] = {{"-", Op::Neg}, {"MINUS", Op::ModNeg}, {"NOT", Op::Not}, {"~", Op::BitNot}};
  for (const auto& [text, op] : monadic) {
    const Program p = parsed(in_proc(std::string("  x := ") + text + " a\n"));
    CHECK(body_of(p).values[0]->op == op);
  }
  const Program c = parsed(in_proc("  x, y, z := REAL32 ROUND i, INT TRUNC r, REAL64 s\n"));
  const Process& a = body_of(c);
  REQUIRE(a.targets.size() == 3);
  CHECK(a.values[0]->kind == ExprKind::Conversion);
  CHECK(a.values[0]->mode == ConversionMode::Round);
  CHECK(a.values[0]->target->base == Prim::Real32);
  CHECK(a.values[1]->mode == ConversionMode::Trunc);
  CHECK(a.values[2]->mode == ConversionMode::Exact);
}

TEST_CASE("slices, subscripts, SIZE, tables, MOSTPOS and typed literals") {
  const Program p = parsed(in_proc("  x := [a FROM 1 FOR 2], b[i][j], SIZE a, [1, 2, 3], MOSTPOS INT, 2.5(REAL32)\n"));
  const Process& a = body_of(p);
  REQUIRE(a.values.size() == 6);
  CHECK(a.values[0]->kind == ExprKind::Slice);
  CHECK(a.values[0]->operands.size() == 3);
  CHECK(a.values[1]->kind == ExprKind::Subscript);
  CHECK(a.values[1]->operands[0]->kind == ExprKind::Subscript);
  CHECK(a.values[2]->kind == ExprKind::Size);
  CHECK(a.values[3]->kind == ExprKind::Table);
  CHECK(a.values[3]->operands.size() == 3);
  CHECK(a.values[4]->kind == ExprKind::MostPos);
  CHECK(a.values[5]->kind == ExprKind::Literal);
  CHECK(a.values[5]->literal == LiteralKind::Real);
  CHECK(a.values[5]->target->base == Prim::Real32);
}

TEST_CASE("outputs, inputs, timer inputs and delays") {
  const Program p = parsed(in_proc("  SEQ\n    c ! 1; x\n    c ? x; y\n    c ? n :: a\n    tim ? t\n    tim ? AFTER t\n"));
  const Process& seq = body_of(p);
  CHECK(seq.body[0]->kind == ProcessKind::Output);
  CHECK(seq.body[0]->items.size() == 2);
  CHECK(seq.body[1]->kind == ProcessKind::Input);
  CHECK(seq.body[1]->items.size() == 2);
  CHECK(seq.body[2]->items[0].array != nullptr);  // counted
  CHECK(seq.body[3]->kind == ProcessKind::Input);  // the checker makes it a TimerRead
  CHECK(seq.body[4]->kind == ProcessKind::Delay);
}

TEST_CASE("IF with nested and replicated choices, WHILE, CASE with ELSE") {
  const Program p = parsed(in_proc(
      "  SEQ\n    IF\n      a\n        SKIP\n      IF i = 0 FOR 3\n        b[i]\n          SKIP\n    WHILE a\n      SKIP\n"
      "    CASE x\n      1, 2\n        SKIP\n      ELSE\n        STOP\n"));
  const Process& seq = body_of(p);
  const Process& ifp = *seq.body[0];
  REQUIRE(ifp.choices.size() == 2);
  CHECK(ifp.choices[0].condition != nullptr);
  CHECK(ifp.choices[1].condition == nullptr);
  CHECK(ifp.choices[1].process->replicator.has_value());
  CHECK(seq.body[1]->kind == ProcessKind::While);
  const Process& cs = *seq.body[2];
  REQUIRE(cs.options.size() == 2);
  CHECK(cs.options[0].labels.size() == 2);
  CHECK(cs.options[1].is_else);
}

TEST_CASE("ALT and PRI ALT: input, timer and SKIP guards, preconditions, nested and replicated ALTs") {
  const Program p = parsed(in_proc(
      "  PRI ALT\n    c ? x\n      SKIP\n    b & tim ? AFTER t\n      SKIP\n    TRUE & SKIP\n      SKIP\n    ALT i = 0 FOR 2\n"
      "      d[i] ? x\n        SKIP\n"));
  const Process& alt = body_of(p);
  REQUIRE(alt.kind == ProcessKind::Alt);
  CHECK(alt.priority);
  REQUIRE(alt.alternatives.size() == 4);
  CHECK(alt.alternatives[0].guard_kind == GuardKind::Input);
  CHECK(alt.alternatives[1].guard_kind == GuardKind::Timer);
  CHECK(alt.alternatives[1].precondition != nullptr);
  CHECK(alt.alternatives[2].guard_kind == GuardKind::Skip);
  CHECK(alt.alternatives[3].guard_kind == GuardKind::Nested);
  CHECK(alt.alternatives[3].process->replicator.has_value());
}

TEST_CASE("protocols: simple, sequential, counted and tagged, the tagged input") {
  const Program p = parsed(
      "PROTOCOL A IS INT; REAL32:\nPROTOCOL B IS INT::[]BYTE:\nPROTOCOL C\n  CASE\n    go; INT\n    halt\n:\n"
      "PROC p (CHAN OF C c)\n  INT x:\n  c ? CASE\n    go; x\n      SKIP\n    halt\n      SKIP\n:\n");
  REQUIRE(p.specs.size() == 4);
  CHECK(p.specs[0]->protocol_items.size() == 2);
  CHECK(p.specs[1]->protocol_items[0].counted_element != nullptr);
  CHECK(p.specs[2]->tagged);
  CHECK(p.specs[2]->tags.size() == 2);
  CHECK(p.specs[2]->tags[0].items.size() == 1);
  const Process& in = *p.specs[3]->body->body[0];
  REQUIRE(in.kind == ProcessKind::CaseInput);
  REQUIRE(in.variants.size() == 2);
  CHECK(in.variants[0].tag == "go");
  CHECK(in.variants[0].items.size() == 1);
}

TEST_CASE("FUNCTIONs: VALOF with one and two results, and the short IS form") {
  const Program p = parsed(
      "INT FUNCTION f (VAL INT x)\n  INT y:\n  VALOF\n    y := x\n    RESULT y\n:\n"
      "INT, INT FUNCTION g (VAL INT x)\n  VALOF\n    SKIP\n    RESULT x, x\n:\n"
      "INT FUNCTION h (VAL INT x) IS x + 1 :\n");
  REQUIRE(p.specs.size() == 3);
  CHECK(p.specs[0]->kind == SpecKind::Function);
  CHECK(p.specs[0]->valof_specs.size() == 1);
  CHECK(p.specs[0]->result_values.size() == 1);
  CHECK(p.specs[1]->results.size() == 2);
  CHECK(p.specs[1]->result_values.size() == 2);
  CHECK(p.specs[2]->body == nullptr);
  CHECK(p.specs[2]->result_values[0]->op == Op::Add);
}

TEST_CASE("declarations, abbreviations and RETYPES") {
  const Program p = parsed(in_proc(
      "  [4][2]INT a:\n  [3]CHAN OF INT cs:\n  TIMER t:\n  VAL INT n IS 3:\n  VAL k IS 4:\n  x IS a[1]:\n"
      "  INT32 w RETYPES r:\n  SKIP\n"));
  const Process& scoped = body_of(p);
  REQUIRE(scoped.kind == ProcessKind::Scoped);
  REQUIRE(scoped.specs.size() == 7);
  CHECK(scoped.specs[0]->type->dims.size() == 2);
  CHECK(scoped.specs[1]->type->base == Prim::Chan);
  CHECK(scoped.specs[1]->names[0]->kind == DeclKind::Channel);
  CHECK(scoped.specs[2]->names[0]->kind == DeclKind::Timer);
  CHECK(scoped.specs[3]->is_val);
  CHECK(scoped.specs[4]->type == nullptr);
  CHECK(scoped.specs[5]->kind == SpecKind::Abbreviation);
  CHECK(scoped.specs[6]->kind == SpecKind::Retypes);
}
