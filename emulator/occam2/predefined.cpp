#include "emulator/occam2/predefined.hpp"

#include <initializer_list>
#include <string>

namespace t800emu::occam2 {

namespace {

using types::Prim;

types::Type t(Prim p) { return types::Type{p, {}, nullptr}; }

DeclPtr function(const std::string& name, std::initializer_list<Prim> results, std::initializer_list<Prim> params) {
  auto d = std::make_unique<Decl>();
  d->kind = DeclKind::Predefined;
  d->name = name;
  d->is_val = true;
  for (Prim p : params) {
    d->signature.params.push_back(t(p));
    d->signature.params_val.push_back(true);
  }
  for (Prim r : results) d->signature.results.push_back(t(r));
  d->type = d->signature.results.front();
  return d;
}

}  // namespace

std::vector<DeclPtr> predefined_decls() {
  std::vector<DeclPtr> out;
  const auto both = [&](const std::string& name, int params, bool int_param = false) {
    // The REAL32 routine and its REAL64 twin, D-prefixed.
    for (Prim p : {Prim::Real32, Prim::Real64}) {
      const std::string n = p == Prim::Real32 ? name : "D" + name;
      if (params == 1) out.push_back(function(n, {p}, {p}));
      if (params == 2) out.push_back(function(n, {p}, {p, int_param ? Prim::Int : p}));
    }
  };
  // Maths library (the C++ kernels cost SIN, COS, DSIN, DCOS; t800-timing.md §7).
  for (const char* n : {"SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN", "SINH", "COSH", "TANH", "EXP", "ALOG", "ALOG10"}) both(n, 1);
  both("ATAN2", 2);
  both("POWER", 2);
  // Predefined floating-point functions (Reference Manual appendix L).
  for (const char* n : {"ABS", "SQRT", "MINUSX", "MULBY2", "DIVBY2", "FPINT", "LOGB"}) both(n, 1);
  both("COPYSIGN", 2);
  both("NEXTAFTER", 2);
  both("SCALEB", 2, true);
  for (Prim p : {Prim::Real32, Prim::Real64}) {
    const std::string d = p == Prim::Real32 ? "" : "D";
    out.push_back(function(d + "ISNAN", {Prim::Bool}, {p}));
    out.push_back(function(d + "NOTFINITE", {Prim::Bool}, {p}));
    out.push_back(function(d + "ORDERED", {Prim::Bool}, {p, p}));
  }
  // Predefined integer functions (Reference Manual appendix K).
  const Prim I = Prim::Int;
  out.push_back(function("LONGADD", {I}, {I, I, I}));
  out.push_back(function("LONGSUB", {I}, {I, I, I}));
  out.push_back(function("LONGSUM", {I, I}, {I, I, I}));
  out.push_back(function("LONGDIFF", {I, I}, {I, I, I}));
  out.push_back(function("LONGPROD", {I, I}, {I, I, I}));
  out.push_back(function("LONGDIV", {I, I}, {I, I, I}));
  out.push_back(function("SHIFTRIGHT", {I, I}, {I, I, I}));
  out.push_back(function("SHIFTLEFT", {I, I}, {I, I, I}));
  out.push_back(function("NORMALISE", {I, I, I}, {I, I}));
  out.push_back(function("ASHIFTRIGHT", {I}, {I, I}));
  out.push_back(function("ASHIFTLEFT", {I}, {I, I}));
  out.push_back(function("ROTATERIGHT", {I}, {I, I}));
  out.push_back(function("ROTATELEFT", {I}, {I, I}));
  out.push_back(function("FRACMUL", {I}, {I, I}));
  return out;
}

}  // namespace t800emu::occam2
