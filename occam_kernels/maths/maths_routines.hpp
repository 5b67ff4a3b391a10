#pragma once
// The one list of the maths library routines whose code the kernels transliterate: what a
// running occam program may call (emulator/occam2run) and what `t800emu costs --call` costs.
// A routine is added here, with its body, and nowhere else.
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels {

// A routine's body, called once its arguments are passed as occ21 passes them (two.occ through
// occ21-asm, docs/cost-model.md "One call's cycles"): the last argument loaded first, the first
// last, so that it is in A at the `call`; a VAL REAL32 by value in a word (`ldl x`), a VAL
// REAL64 by reference (`ldlp x`), a VAL INT in a word. The body charges from the `call` on and
// leaves the result on the FPU stack.
using Real32Body = t800::Fp<float> (*)(t800::Workspace& caller, float x);
using Real64Body = t800::Fp<double> (*)(t800::Workspace& caller, double x);
using Real32PairBody = t800::Fp<float> (*)(t800::Workspace& caller, float x, float y);        // ATAN2 (X, Y)
using Real64PairBody = t800::Fp<double> (*)(t800::Workspace& caller, double x, double y);
using Real32IntBody = t800::Fp<float> (*)(t800::Workspace& caller, float x, std::int32_t n);  // SCALEB (X, n)
using Real64IntBody = t800::Fp<double> (*)(t800::Workspace& caller, double x, std::int32_t n);
using MathsBody = std::variant<Real32Body, Real64Body, Real32PairBody, Real64PairBody, Real32IntBody, Real64IntBody>;

struct MathsRoutine {
  std::string_view name;    // the occam name: SIN, DSIN, ATAN2, ...
  std::string_view source;  // the INMOS library file it is transliterated from (KRoC libsrc/)
  MathsBody body;

  bool real64() const;                                    // the result's (and X's) precision
  std::string_view precision() const { return real64() ? "REAL64" : "REAL32"; }
  int arity() const { return body.index() < 2 ? 1 : 2; }
  bool integer_second() const { return body.index() >= 4; }  // (X, n): n a VAL INT
};

std::span<const MathsRoutine> maths_routines();  // in the order `t800emu costs` lists them
const MathsRoutine* find_maths_routine(std::string_view name);  // nullptr if not costed

}  // namespace t800emu::kernels
