// The occam 2 abstract syntax tree. The parser builds it; the checker fills the fields marked
// "checker" (types, declarations, constant values). A later pass walks it to charge the INMOS
// compiler's instruction sequences (docs/cost-model.md) and to run it on the emulated T800
// (emulator/occam: channels, ALT, PAR, timers): so every node keeps its source Position, and
// every name use points at its Decl.
//
// Ownership: a node owns its children (unique_ptr); a Decl is owned by the node that declares
// it (a Spec, a Formal, a Replicator) or by the Checker (predefined names). Type syntax shared
// by names declared together (`INT a, b:`, `VAL INT x, y`) is a shared_ptr.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emulator/occam2/source.hpp"
#include "emulator/occam2/types.hpp"

namespace t800emu::occam2 {

struct Expr;
struct Process;
struct Spec;
struct Decl;
using ExprPtr = std::unique_ptr<Expr>;
using ProcessPtr = std::unique_ptr<Process>;
using SpecPtr = std::unique_ptr<Spec>;

// ------------------------------------------------------------------------------ type syntax

struct ProtocolSyntax;

// A type as written: `[4][n]INT`, `[]BYTE`, `CHAN OF INT`, `[3]CHAN OF P`, `TIMER`.
struct TypeSyntax {
  Position pos;
  types::Prim base = types::Prim::Int;
  std::vector<ExprPtr> dims;                 // outermost first; nullptr for an open `[]`
  std::unique_ptr<ProtocolSyntax> protocol;  // CHAN OF ...
};
using TypeSyntaxPtr = std::shared_ptr<const TypeSyntax>;

// `INT`, `INT::[]BYTE`, `INT; REAL32` or a PROTOCOL's name.
struct ProtocolItemSyntax {
  TypeSyntaxPtr type;
  TypeSyntaxPtr counted_element;  // `count::[]element`
};
struct ProtocolSyntax {
  Position pos;
  std::string name;  // a PROTOCOL name (items empty)
  std::vector<ProtocolItemSyntax> items;
};
struct TagSyntax {
  Position pos;
  std::string name;
  std::vector<ProtocolItemSyntax> items;
};

// --------------------------------------------------------------------------- declarations

enum class DeclKind {
  Variable,         // INT x:
  Channel,          // CHAN OF INT c:
  Timer,            // TIMER t:
  Abbreviation,     // x IS a[i]:
  ValAbbreviation,  // VAL INT n IS 10:
  Retypes,          // INT x RETYPES r:
  Formal,           // a PROC or FUNCTION parameter
  Replicator,       // the index of SEQ i = 0 FOR n (a constant in its body)
  Protocol,         // PROTOCOL P ...
  Tag,              // a tag of a CASE protocol
  Proc,
  Function,
  Predefined,       // SIN, SQRT, ...: a FUNCTION with no body (docs/occam.md)
};

struct Signature {
  std::vector<types::Type> params;
  std::vector<bool> params_val;
  std::vector<types::Type> results;  // FUNCTION only
};

struct Decl {
  DeclKind kind;
  std::string name;
  Position pos;
  bool is_val = false;     // may not be assigned: VAL abbreviation or formal, replicator index
  const Spec* spec = nullptr;  // the Spec that declares it (null for formals, replicators, predefined)
  int index = -1;              // a formal's place in its list; a tag's place in its protocol
  // checker
  types::Type type;
  std::optional<std::int64_t> constant;     // a VAL abbreviation of a constant integer or BOOL
  const types::Protocol* protocol = nullptr;  // Protocol, Tag: the protocol
  Signature signature;                        // Proc, Function, Predefined
  int depth = 0;                              // scope depth of the declaration
  // the interpreter's layout pass (emulator/occam2run/layout.cpp)
  int unit_depth = -1;     // the nesting depth of the workspace (activation) it lives in
  int cell = -1;           // its cell in that activation
  std::size_t offset = 0;  // its storage there, in bytes
};
using DeclPtr = std::unique_ptr<Decl>;

// ---------------------------------------------------------------------------- expressions

enum class ExprKind {
  Literal,     // 42, #FF, 'c', 2.5(REAL32), TRUE
  String,      // "text": [n]BYTE
  Table,       // [e1, e2, ...]
  Name,
  Subscript,   // operands: base, index
  Slice,       // [base FROM from FOR count]: operands base, from (or null), count (or null)
  Monadic,     // op, operands: x
  Dyadic,      // op, operands: left, right
  Conversion,  // target type, mode, operands: x
  Call,        // a FUNCTION: text is its name, operands the arguments
  MostPos,     // MOSTPOS target
  MostNeg,
  Size,        // SIZE x: operands x
};

enum class Op {
  // dyadic
  Add, Sub, Mul, Div, Rem,     // + - * / \  (checked for overflow)
  Plus, Minus, Times,          // PLUS MINUS TIMES (modulo)
  BitAnd, BitOr, Xor,          // /\ \/ ><
  Shl, Shr,                    // << >>
  And, Or,                     // AND OR
  Eq, Ne, Lt, Gt, Le, Ge,      // = <> < > <= >=
  After,                       // AFTER (modulo comparison of times)
  // monadic
  Neg, ModNeg, Not, BitNot,    // - MINUS NOT ~
};
const char* to_string(Op op);

enum class LiteralKind { Integer, Real, Byte, Bool };
enum class ConversionMode { Exact, Round, Trunc };

struct Expr {
  ExprKind kind;
  Position pos;
  Op op = Op::Add;
  LiteralKind literal = LiteralKind::Integer;
  ConversionMode mode = ConversionMode::Exact;
  TypeSyntaxPtr target;  // Conversion, MostPos, MostNeg; a typed literal's `(TYPE)`
  std::string text;      // Name and Call: the name; Literal: as written; String: the bytes
  std::uint64_t value = 0;  // Integer, Byte, Bool literal
  std::vector<ExprPtr> operands;
  // checker
  types::Type type;
  std::vector<types::Type> results;  // Call of a multi-result FUNCTION: every result
  const Decl* decl = nullptr;        // Name, Call
  std::optional<std::int64_t> constant;  // integer and BOOL constants, folded
};

// ---------------------------------------------------------------------------- processes

enum class ProcessKind {
  Skip, Stop,
  Assign,     // targets := values
  Output,     // channel ! items
  Input,      // channel ? items
  TimerRead,  // timer ? target (checker: the channel is a TIMER)
  Delay,      // timer ? AFTER value
  CaseInput,  // channel ? CASE with variants
  Seq, Par, If, While, Case, Alt,
  Call,       // a PROC: name, values are the arguments
  Scoped,     // specs, then body[0]
};

// The index of a replicated construct: `i = base FOR count`.
struct Replicator {
  Position pos;
  DeclPtr index;
  ExprPtr base;
  ExprPtr count;
};

// An item of `!` or `?`: an expression, or `count :: array` for a counted protocol.
struct IoItem {
  ExprPtr value;  // the count when counted
  ExprPtr array;  // counted only
};

struct Choice {  // IF: `condition` then process, or a nested IF
  Position pos;
  std::vector<SpecPtr> specs;
  ExprPtr condition;
  ProcessPtr process;  // the nested IF when condition is null
};

struct Option {  // CASE: labels (or ELSE) then process
  Position pos;
  std::vector<SpecPtr> specs;
  std::vector<ExprPtr> labels;
  bool is_else = false;
  ProcessPtr process;
  std::vector<std::int64_t> values;  // checker: the labels' constant values
};

enum class GuardKind { Input, Timer, Skip, CaseInput, Nested };

struct Alternative {  // ALT: [precondition &] guard, then process; or a nested ALT
  Position pos;
  std::vector<SpecPtr> specs;
  ExprPtr precondition;  // `b & ...` or null
  GuardKind guard_kind = GuardKind::Skip;
  ProcessPtr guard;      // the Input, Delay or CaseInput process (null for SKIP)
  ProcessPtr process;    // the guarded process; the nested ALT for Nested; null for CaseInput
};

struct Variant {  // `c ? CASE`: tag [; items] then process
  Position pos;
  std::vector<SpecPtr> specs;
  std::string tag;
  std::vector<IoItem> items;
  ProcessPtr process;
  int tag_index = -1;  // checker
};

struct Process {
  ProcessKind kind;
  Position pos;
  bool priority = false;                   // PRI PAR, PRI ALT
  std::optional<Replicator> replicator;    // Seq, Par, If, Alt
  std::vector<ExprPtr> targets;            // Assign
  std::vector<ExprPtr> values;             // Assign; Call arguments; Delay / While condition / Case selector in [0]
  ExprPtr channel;                         // Output, Input, TimerRead, Delay, CaseInput
  std::vector<IoItem> items;               // Output, Input, TimerRead
  std::vector<ProcessPtr> body;            // Seq, Par components; While, Scoped: body[0]
  std::vector<Choice> choices;             // If
  std::vector<Option> options;             // Case
  std::vector<Alternative> alternatives;   // Alt
  std::vector<Variant> variants;           // CaseInput
  std::vector<SpecPtr> specs;              // Scoped
  std::string name;                        // Call
  // checker
  const Decl* callee = nullptr;            // Call
  // the interpreter's layout pass: whether it may wait (communicate, use a timer, PAR, ALT, STOP)
  bool waits = true;
  int tag_index = -1;                      // Output of a tagged protocol: the tag (items[0])
};

// --------------------------------------------------------------------------- specifications

enum class SpecKind { Declaration, Abbreviation, Retypes, Protocol, Proc, Function };

struct Formal {
  Position pos;
  bool is_val = false;
  TypeSyntaxPtr type;
  DeclPtr decl;
};

struct Spec {
  SpecKind kind;
  Position pos;
  bool is_val = false;            // VAL abbreviation / VAL RETYPES
  TypeSyntaxPtr type;             // Declaration; Abbreviation (null when omitted); Retypes
  std::vector<DeclPtr> names;     // Declaration: every name; the others: one
  ExprPtr value;                  // Abbreviation, Retypes
  // Protocol
  bool tagged = false;
  std::vector<ProtocolItemSyntax> protocol_items;
  std::vector<TagSyntax> tags;
  std::vector<DeclPtr> tag_decls;
  std::unique_ptr<types::Protocol> protocol;  // checker
  // Proc, Function
  std::vector<Formal> formals;
  ProcessPtr body;                      // Proc: the body; Function: the VALOF's process (null in `IS` form)
  std::vector<SpecPtr> valof_specs;     // Function: specifications before VALOF
  std::vector<TypeSyntaxPtr> results;   // Function: result types
  std::vector<ExprPtr> result_values;   // Function: RESULT e1, e2 (or the IS expressions)
};

// A source file: its top-level specifications, the last PROC being the program's entry.
struct Program {
  std::vector<SpecPtr> specs;
  // checker: the predefined names (SIN, SQRT, LONGADD...) and the protocols written inline in
  // `CHAN OF INT`, which the tree's types point at
  std::vector<DeclPtr> predefined;
  std::vector<std::unique_ptr<types::Protocol>> inline_protocols;
  // checker: what each PROC does with each parameter (usage.hpp's UseFlag bits: input, output,
  // read, write), through the PROCs it calls; a configuration needs a channel's direction
  std::map<const Decl*, std::vector<unsigned>> formal_use;
};

}  // namespace t800emu::occam2
