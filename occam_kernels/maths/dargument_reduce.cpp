// DARGUMENT.REDUCE, transliterated (moved here from inmos_maths_real64.cpp when DEXP came to need
// it with Z = DLn2): each line charges what occ21 emits for it, the branches the operands' bits
// take; IEEE64QUOTREM is ieee64_quotrem.cpp.
#include "occam_kernels/maths/dargument_reduce.hpp"

#include <bit>
#include <cstdint>
#include <initializer_list>

#include "occam_kernels/maths/ieee64_quotrem.hpp"
#include "occam_kernels/maths/inmos_maths_frame.hpp"

namespace t800emu::kernels::inmos_library {

using t800::Instr;
using t800::Int32;
using t800::Real64;
using t800::Workspace;

namespace {

void seq(Workspace& ws, std::initializer_list<Instr> instrs) {
  for (Instr i : instrs) ws.op(i);
}

// DARGUMENT.REDUCE reduces only when the exponent of Y exceeds that of Z by at most Max.Diff = 30
// (exp1 - exp2 <= Max.Diff, both the biased exponents the occam extracts), that is |Y| < 2^32
// for Z = DPi; otherwise it returns b = FALSE.
bool reduction_accurate(double y, double z) {
  constexpr int kMaxDiff = 30;
  const auto biased_exponent = [](double v) {
    return static_cast<int>((std::bit_cast<std::uint64_t>(v) >> 52) & 0x7FF);
  };
  return biased_exponent(y) - biased_exponent(z) <= kMaxDiff;
}

}  // namespace

bool dargument_reduce(Workspace& ws, Real64& xwork, Int32& n, Int32& ok, double x, double z, double z_err_value,
                      ReducedResult result) {
  // Three REAL64 parameters by reference and the hidden address of the REAL64 result:
  // ldlp X.result; ldc Z.err; ldpi; stl 0 (the fourth); ldc Z; ldpi; ldl X (the constants'
  // addresses as every constant's: ldc #40; ldpi)
  ws.op(Instr::ldlp);
  ws.op(Instr::ldc, t800::kConstantTableOffset);
  seq(ws, {Instr::ldpi, Instr::stl});
  ws.op(Instr::ldc, t800::kConstantTableOffset);
  seq(ws, {Instr::ldpi, Instr::ldl});
  ws.op(Instr::call, kLibraryCallOffset);
  const t800::CodeOnce once(ws, "DARGUMENT.REDUCE");
  ws.op(Instr::ajw, -8);
  // Its locals live in its own workspace (slots from 0), not in the caller's frame, whose size
  // would otherwise push the caller's later temporaries past slot 15 (DTAN's).
  Workspace frame(Workspace::SameProcess{}, ws);
  for (int i = 0; i < 2; ++i) {  // exp1, frac := SHIFTLEFT (0, (Y.int[hi] << 1), DRealShift)
    ws.op(Instr::ldc, 0);
    seq(ws, {Instr::ldl, Instr::ldnl, Instr::dup, Instr::bsub});  // Y.int[hi] << 1: dup; bsub (S9)
    ws.op(Instr::ldc, 11);
    ws.op_plus(Instr::lshl_base, t800::long_shift_extra(11));
    seq(ws, {Instr::stl, Instr::stl});
  }
  // b, N, X := IEEE64QUOTREM (Y, Z): ldlp X; ldl Z; ldl Y; the call; stl b; stl N
  seq(ws, {Instr::ldlp, Instr::ldl, Instr::ldl});
  const QuotRem first = ieee64_quotrem(ws, x, z);
  seq(ws, {Instr::stl, Instr::stl});
  // IF (exp1 - exp2) <= Max.Diff: NOT ((exp1 - exp2) > Max.Diff)
  const bool accurate = reduction_accurate(x, z);
  seq(ws, {Instr::ldl, Instr::ldl, Instr::sub});
  ws.op(Instr::ldc, 30);
  seq(ws, {Instr::gt, Instr::eqc});
  ws.cj(!accurate);
  std::int32_t quotient_value = first.quotient;
  double reduced = first.result;
  bool b = false;
  if (accurate) {
    // X := X - ((REAL64 ROUND N) * Z.err)  (#IF DEFINED(TARGET.HAS.FPU), dargred.occ:308-309)
    Int32 quotient(frame, first.quotient);
    Real64 z_err = Real64::by_reference(frame, z_err_value);
    Real64 rem(frame, first.result);
    rem = rem - (t800::round_from_int32<double>(frame, quotient) * z_err);
    // bprimed, Nprimed, X := IEEE64QUOTREM (X, Z): ldlp X; ldl Z; ldlp X; the call; stl; stl
    seq(ws, {Instr::ldlp, Instr::ldl, Instr::ldlp});
    const QuotRem second = ieee64_quotrem(ws, rem.value(), z);
    seq(ws, {Instr::stl, Instr::stl});
    // b := NOT (b OR bprimed); N := N + Nprimed
    seq(ws, {Instr::ldl, Instr::ldl, Instr::or_, Instr::eqc, Instr::stl,
             Instr::ldl, Instr::ldl, Instr::add, Instr::stl, Instr::j});
    b = !(first.error || second.error);
    reduced = second.result;
    quotient_value = static_cast<std::int32_t>(static_cast<std::uint32_t>(first.quotient) +
                                               static_cast<std::uint32_t>(second.quotient));
  } else {
    // TRUE: b := FALSE; IF DNOTFINITE (Z.err) ... TRUE SKIP (Z.err is finite)
    seq(ws, {Instr::ldc, Instr::stl});
    Real64 z_err = Real64::by_reference(frame, z_err_value);
    ws.cj(!t800::not_finite(z_err));
    ws.op(Instr::j);
  }
  seq(ws, {Instr::ldl, Instr::ldl});  // RESULT b, N, X (X through the hidden address)
  ws.op(Instr::ajw, 8);
  ws.op(Instr::ret);
  // Results into ok, N, XWork.
  ok.store(b ? 1 : 0);
  n.store(quotient_value);
  if (result == ReducedResult::copied) seq(ws, {Instr::ldlp, Instr::fpldnldb, Instr::ldlp, Instr::fpstnldb});
  xwork.preset(reduced);
  return b;
}

}  // namespace t800emu::kernels::inmos_library
