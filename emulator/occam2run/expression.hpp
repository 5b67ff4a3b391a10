#pragma once
// Expressions of a running occam program: their values, and the kernel SDK operands whose
// code the statement that uses them charges (docs/cost-model.md, "occam 2 programs").
#include <cstdint>
#include <vector>

#include "emulator/occam2/ast.hpp"
#include "emulator/occam2run/access.hpp"
#include "emulator/occam2run/context.hpp"

namespace t800emu::occam2run {

using Ctx = Interpreter::Context;

// The cell of a name and how this workspace reaches it (through PAR branches' workspaces, or a
// PROC's static link).
struct Resolved {
  Cell* cell;
  std::uint16_t slot;
  Reach reach;
};
Resolved resolve(Activation& a, const occam2::Decl& d);

Loc locate(Ctx& cx, Activation& a, const occam2::Expr& e);
t800::Word eval_word(Ctx& cx, Activation& a, const occam2::Expr& e);
t800::Cond eval_cond(Ctx& cx, Activation& a, const occam2::Expr& e);
template <class F>
t800::Operand<F> eval_real(Ctx& cx, Activation& a, const occam2::Expr& e);
// INT64 (values exact; costs as docs/cost-model.md says).
std::int64_t eval_int64(Ctx& cx, Activation& a, const occam2::Expr& e);

// An expression's value as bytes (any type: what an output sends, a VAL copy holds), its code
// charged as loading it would be.
// `charge` false: a constant the compiler folds (a VAL of one), whose value costs no code.
void eval_bytes(Ctx& cx, Activation& a, const occam2::Expr& e, std::byte* out, bool charge = true);

// A scalar at `dst` (a new local: a VAL's copy) := value, charged.
void assign_to(Ctx& cx, Activation& a, const Loc& dst, const occam2::Expr& value);
// target := value (one assignment), charged.
void assign(Ctx& cx, Activation& a, const occam2::Expr& target, const occam2::Expr& value);
// Stores a value already computed (an input, a FUNCTION's result) into `target`; charged only
// what `charge` says (an input's store is the channel's).
void store_bytes(const Loc& target, const std::byte* value, std::size_t bytes);

// A FUNCTION's results, as bytes each (charged: the call, the body, the results' loads).
std::vector<std::vector<std::byte>> call_function(Ctx& cx, Activation& a, const occam2::Expr& call);

}  // namespace t800emu::occam2run
