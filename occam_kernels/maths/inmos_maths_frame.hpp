#pragma once
// The call convention shared by the maths library routines (inmos_maths.cpp, REAL32 SIN/COS;
// inmos_maths_real64.cpp, REAL64 DSIN/DCOS and the routines DSIN calls): docs/cost-model.md,
// "The library call convention".
#include <cstdint>
#include <optional>
#include <string_view>

#include "emulator/t800/costed.hpp"

namespace t800emu::kernels::inmos_library {

// A library routine lies far from the caller's code: its call offset needs two pfix bytes
// (docs/calibration.md lists this assumption and what it moves).
inline constexpr std::int64_t kLibraryCallOffset = 0x400;
// A routine called from the same source file (ATAN's nested ReducedATan, hyperfl.occ's local
// exp, ALOG10's ALOG) lies next to its caller: its offset needs one pfix byte.
inline constexpr std::int64_t kNearCallOffset = 0x80;

// The frame of a library function: its locals from offset 0 (allocated in `ws` before enter()),
// then the return address the call instruction saves, then the parameter (allocated after).
struct Frame {
  t800::Workspace& caller;
  t800::Workspace ws;
  std::string_view routine;
  std::optional<t800::CodeOnce> once;  // the routine's code counts once on a processor (memory map)
  std::int64_t call_offset;
  Frame(t800::Workspace& c, std::string_view name, std::int64_t offset = kLibraryCallOffset)
      : caller(c), ws(t800::Workspace::SameProcess{}, c), routine(name), call_offset(offset) {}

  // call; ajw -size (one nfix).
  void enter() {
    ws.allocate(1);  // Iptr saved by call
    caller.op(t800::Instr::call, call_offset);
    once.emplace(ws, routine);
    ws.op(t800::Instr::ajw, -static_cast<std::int64_t>(ws.size_words()));
  }
  // ajw +size; ret.
  void leave() {
    ws.op(t800::Instr::ajw, ws.size_words());
    ws.op(t800::Instr::ret);
  }
  // RESULT RWork: loaded onto the FPU stack, then ajw; ret. The caller uses it as a stack value.
  template <class F>
  t800::Fp<F> leave(const t800::Real<F>& result) {
    const F value = load(result).value();
    leave();
    return t800::Fp<F>(caller, value, 1);
  }
};

}  // namespace t800emu::kernels::inmos_library
