#include "occam_kernels/maths/call_cost.hpp"

#include <array>

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/costed.hpp"
#include "emulator/t800/processor.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"

namespace t800emu::kernels {

namespace {

constexpr std::array<LibraryRoutine, 15> kRoutines = {{
    {"SIN", "REAL32"}, {"COS", "REAL32"}, {"DSIN", "REAL64"}, {"DCOS", "REAL64"},
    {"ATAN", "REAL32"}, {"ASIN", "REAL32"}, {"ACOS", "REAL32"}, {"EXP", "REAL32"}, {"ALOG", "REAL32"},
    {"ALOG10", "REAL32"}, {"SINH", "REAL32"}, {"COSH", "REAL32"}, {"TANH", "REAL32"},
    {"DASIN", "REAL64"}, {"DACOS", "REAL64"},
}};

// The REAL32 routines from ATAN on, by their bodies (the argument passed with ldl x first).
using Real32Body = t800::Fp<float> (*)(t800::Workspace&, float);
constexpr std::array<Real32Body, 9> kReal32Bodies = {
    &ATAN_body, &ASIN_body, &ACOS_body, &EXP_body, &ALOG_body, &ALOG10_body, &SINH_body, &COSH_body, &TANH_body};

// A process that is never started: the costed code only charges cycles into it.
template <class F, class Call>
CallCost measure(const LibraryRoutine& routine, double arg, Call call) {
  sim::Kernel kernel;
  t800::Processor cpu(kernel, "cpu", t800::Clock::mhz20());
  occam::Process& p = cpu.create("call", occam::Priority::high);
  t800::Workspace ws(p, t800::MemoryConfig{}, {});
  const t800::Real<F> x(ws, static_cast<F>(arg));
  const t800::Fp<F> r = call(ws, x);
  return {routine, static_cast<double>(r.value()), p.pending()};
}

}  // namespace

std::span<const LibraryRoutine> costed_routines() { return kRoutines; }

std::optional<CallCost> call_cost(std::string_view name, double arg) {
  if (name == "SIN") return measure<float>(kRoutines[0], arg, [](t800::Workspace& ws, const Real32& x) { return SIN(ws, x); });
  if (name == "COS") return measure<float>(kRoutines[1], arg, [](t800::Workspace& ws, const Real32& x) { return COS(ws, x); });
  if (name == "DSIN") return measure<double>(kRoutines[2], arg, [](t800::Workspace& ws, const Real64& x) { return DSIN(ws, x); });
  if (name == "DCOS") return measure<double>(kRoutines[3], arg, [](t800::Workspace& ws, const Real64& x) { return DCOS(ws, x); });
  for (std::size_t i = 0; i < kReal32Bodies.size(); ++i) {
    if (name != kRoutines[4 + i].name) continue;
    const Real32Body body = kReal32Bodies[i];
    return measure<float>(kRoutines[4 + i], arg, [body](t800::Workspace& ws, const Real32& x) {
      ws.op(t800::Instr::ldl, x.slot());
      return body(ws, x.value());
    });
  }
  const auto by_reference = [](Fp<double> (*body)(t800::Workspace&, double)) {
    return [body](t800::Workspace& ws, const Real64& x) {
      ws.op(t800::Instr::ldlp, x.slot());
      return body(ws, x.value());
    };
  };
  if (name == "DASIN") return measure<double>(kRoutines[13], arg, by_reference(&DASIN_body));
  if (name == "DACOS") return measure<double>(kRoutines[14], arg, by_reference(&DACOS_body));
  return std::nullopt;
}

}  // namespace t800emu::kernels
