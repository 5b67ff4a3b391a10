#include "occam_kernels/maths/call_cost.hpp"

#include <type_traits>

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/costed.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::kernels {

namespace {

using t800::Instr;

// Passes a variable as occ21 passes a VAL parameter: a REAL32 or INT in a word, a REAL64 by
// reference.
template <class V>
void pass(t800::Workspace& ws, const V& v) {
  if constexpr (std::is_same_v<V, t800::Real64>) ws.op(Instr::ldlp, v.slot());
  else ws.op(Instr::ldl, v.slot());
}

// A process that is never started: the costed code only charges cycles into it.
struct Caller {
  sim::Kernel kernel;
  t800::Processor cpu{kernel, "cpu", t800::Clock::mhz20()};
  occam::Process& p = cpu.create("call", occam::Priority::high);
  t800::Workspace ws{p, t800::MemoryConfig{}, {}};
};

template <class F>
CallCost measured(const MathsRoutine& routine, const Caller& c, const t800::Fp<F>& r) {
  return {&routine, static_cast<double>(r.value()), c.p.pending()};
}

}  // namespace

std::optional<CallCost> call_cost(std::string_view name, double x, double y) {
  const MathsRoutine* found = find_maths_routine(name);
  if (found == nullptr) return std::nullopt;
  const MathsRoutine& routine = *found;
  Caller c;
  const auto one = [&]<class F>(t800::Fp<F> (*body)(t800::Workspace&, F)) {
    const t800::Real<F> vx(c.ws, static_cast<F>(x));
    pass(c.ws, vx);
    return measured(routine, c, body(c.ws, vx.value()));
  };
  const auto pair = [&]<class F>(t800::Fp<F> (*body)(t800::Workspace&, F, F)) {
    const t800::Real<F> vx(c.ws, static_cast<F>(x)), vy(c.ws, static_cast<F>(y));
    pass(c.ws, vy);
    pass(c.ws, vx);
    return measured(routine, c, body(c.ws, vx.value(), vy.value()));
  };
  const auto with_int = [&]<class F>(t800::Fp<F> (*body)(t800::Workspace&, F, std::int32_t)) {
    const t800::Real<F> vx(c.ws, static_cast<F>(x));
    const t800::Int32 n(c.ws, static_cast<std::int32_t>(y));
    pass(c.ws, n);
    pass(c.ws, vx);
    return measured(routine, c, body(c.ws, vx.value(), n.value()));
  };
  return std::visit(
      [&](auto body) {
        using Body = decltype(body);
        if constexpr (std::is_same_v<Body, Real32Body> || std::is_same_v<Body, Real64Body>) return one(body);
        else if constexpr (std::is_same_v<Body, Real32PairBody> || std::is_same_v<Body, Real64PairBody>) return pair(body);
        else return with_int(body);
      },
      routine.body);
}

}  // namespace t800emu::kernels
