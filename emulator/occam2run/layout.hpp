#pragma once
// The layout pass: before a program runs, every declared name gets its activation (the
// workspace it lives in), its cell and its storage offset there (Decl::unit_depth, cell,
// offset); every workspace gets its size. It also refuses, with the construct's position,
// what the interpreter does not run (docs/occam.md, "Running: what is not run").
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "emulator/occam2/ast.hpp"
#include "emulator/occam2/diagnostics.hpp"

namespace t800emu::occam2run {

// A workspace: a PROC's or FUNCTION's body, a PAR branch, a replicated PAR's replica.
struct Unit {
  int depth = 0;
  std::size_t cells = 0;
  std::size_t storage_bytes = 0;
  // The most workspace words its declarations hold at once (occ21 allocates them from Wptr 0
  // up, a scope's words free again after it): a PROC's parameters lie just above them and the
  // return address (docs/cost-model.md, "PROC calls").
  std::uint16_t frame_words = 0;
  bool waits = true;  // a routine's body may wait (Process::waits)
};

// An expression the compiler folds: literals, VALs of such expressions, MOSTPOS/MOSTNEG, SIZE of
// a fixed-size array, and operators and conversions of these. Its value costs nothing to use
// but its load (a constant in the code).
bool is_constant(const occam2::Expr& e);

class Layout {
 public:
  // Lays out every PROC and FUNCTION of `program`. Throws CompileError (class Unsupported).
  Layout(occam2::Program& program, const occam2::Diagnostics& diagnostics);

  const Unit& top() const { return top_; }
  // The unit of a PROC or FUNCTION definition, and of a PAR branch (or a replicated PAR's body).
  const Unit& of(const occam2::Spec& routine) const { return units_.at(&routine); }
  const Unit& of(const occam2::Process& branch) const { return units_.at(&branch); }

  // The workspace words a declaration takes (docs/cost-model.md, "occam 2 programs").
  static std::uint16_t words(const occam2::Decl& d, const occam2::Spec* spec);

 private:
  std::unordered_map<const void*, Unit> units_;
  Unit top_;
};

}  // namespace t800emu::occam2run
