#include "occam_kernels/farm.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "emulator/occam/alt.hpp"
#include "emulator/occam/timer.hpp"

namespace t800emu::kernels {

namespace {

using t800::Instr;

struct Header {
  std::int32_t op, worker, count;
};
static_assert(sizeof(Header) == kFarmHeaderBytes);

FarmPacket pack(const Header& h) {
  FarmPacket b{};
  std::memcpy(b.data(), &h, sizeof h);
  return b;
}
Header unpack(const FarmPacket& b) {
  Header h{};
  std::memcpy(&h, b.data(), sizeof h);
  return h;
}

// A test of one element of a BOOL array, as the compiler emits it: ldl base; ldnl i; cj.
void charge_element_test(t800::Workspace& ws, std::uint16_t base, std::size_t index) {
  ws.op(Instr::ldl, base);
  ws.op(Instr::ldnl, static_cast<std::int64_t>(index));
  ws.op(Instr::cj_not_taken);
}
// An element assignment: ldc value; ldl base; stnl i.
void charge_element_store(t800::Workspace& ws, std::uint16_t base, std::size_t index) {
  ws.op(Instr::ldc, 1);
  ws.op(Instr::ldl, base);
  ws.op(Instr::stnl, static_cast<std::int64_t>(index));
}
// A REAL copied word by word between a variable and a message buffer: ldl; stl per word.
template <class F>
void charge_copy(t800::Workspace& ws, std::uint16_t from, std::uint16_t to) {
  for (std::uint16_t w = 0; w < sizeof(F) / 4; ++w) {
    ws.op(Instr::ldl, from + w);
    ws.op(Instr::stl, to + w);
  }
}

}  // namespace

// The master's variables: the controller's (the values of every level live here), then its
// own bookkeeping (loop counters, busy/ready/sent flags, the header and operand buffer).
template <class F>
struct Master {
  Master(occam::Process& p, const ControlLoopConfig& cfg, FarmRoutes r, std::vector<FarmChannel*> d,
         std::vector<FarmChannel*> u)
      : c(p, cfg.memory, cfg.robot, cfg.options),
        ws(c.workspace()),
        trig(cfg.options.trig),
        routes(std::move(r)),
        down(std::move(d)),
        up(std::move(u)),
        results(guards_for(up)),
        busy(routes.route.size(), false) {}

  static std::vector<occam::Alt::Guard> guards_for(const std::vector<FarmChannel*>& up) {
    std::vector<occam::Alt::Guard> g;
    for (auto* ch : up) g.push_back(occam::Alt::input(*ch));
    return g;
  }

  Controller2Dof<F> c;
  t800::Workspace& ws;
  TrigPlacement trig;
  FarmRoutes routes;
  std::vector<FarmChannel*> down, up;
  occam::Alt results;  // ALT i = 0 FOR children: up[i] ? header
  std::vector<bool> busy;
  std::array<bool, kVariables> ready{};
  std::size_t outstanding = 0;
  FarmPacket header{}, values{};
  std::uint16_t loop_slot = ws.allocate(3);
  std::uint16_t busy_slot = ws.allocate(1);   // pointer to BOOL busy[workers]
  std::uint16_t ready_slot = ws.allocate(1);  // pointer to BOOL ready[variables]
  std::uint16_t header_slot = ws.allocate(3);
  std::uint16_t buffer_slot = ws.allocate(static_cast<std::uint16_t>(kMaxOperands * sizeof(F) / 4));
  // A controller variable's slot, for the cost of copying it (its offset's prefixes): the
  // controller's variables come first, so slot 0 prices them as the cheapest.
  static constexpr std::uint16_t kVariableSlot = 0;
};

// Takes one result message from whichever child link has one and stores its values.
template <class F>
sim::Task receive_result(occam::Process& p, Master<F>& m) {
  int chosen = -1;
  co_await m.results.select(p, chosen);
  FarmChannel& from = *m.up[static_cast<std::size_t>(chosen)];
  co_await from.in(p, m.header, kFarmHeaderBytes);
  const Header h = unpack(m.header);
  if (h.count > 0) co_await from.in(p, m.values, static_cast<std::uint32_t>(h.count) * sizeof(F));
  if (h.op != kStop) {
    const OperationSpec& s = operation_spec(static_cast<Operation>(h.op), m.trig);
    for (std::size_t i = 0; i < s.result_count; ++i) {
      F v{};
      std::memcpy(&v, m.values.data() + i * sizeof(F), sizeof(F));
      m.c.variable(s.results[i]).preset(v);
      m.ready[static_cast<std::size_t>(s.results[i])] = true;
      charge_copy<F>(m.ws, m.buffer_slot, Master<F>::kVariableSlot);
      charge_element_store(m.ws, m.ready_slot, static_cast<std::size_t>(s.results[i]));
    }
  }
  m.busy[static_cast<std::size_t>(h.worker)] = false;
  charge_element_store(m.ws, m.busy_slot, static_cast<std::size_t>(h.worker));
  --m.outstanding;
}

template <class F>
sim::Task send_work(occam::Process& p, Master<F>& m, const OperationSpec& s, std::size_t worker) {
  // header := [op, worker, n]; buffer := operands; out header; out buffer
  t800::Workspace& ws = m.ws;
  ws.op(Instr::ldc, static_cast<std::int64_t>(s.op));
  ws.op(Instr::stl, m.header_slot);
  ws.op(Instr::ldl, m.loop_slot + 1);
  ws.op(Instr::stl, m.header_slot + 1);
  ws.op(Instr::ldc, s.operand_count);
  ws.op(Instr::stl, m.header_slot + 2);
  for (std::size_t i = 0; i < s.operand_count; ++i) {
    const F v = m.c.variable(s.operands[i]).value();
    std::memcpy(m.values.data() + i * sizeof(F), &v, sizeof(F));
    charge_copy<F>(ws, Master<F>::kVariableSlot, static_cast<std::uint16_t>(m.buffer_slot + i * sizeof(F) / 4));
  }
  FarmChannel& to = *m.down[m.routes.route[worker]];
  m.header = pack(Header{static_cast<std::int32_t>(s.op), static_cast<std::int32_t>(worker),
                         static_cast<std::int32_t>(s.operand_count)});
  co_await to.out(p, m.header, kFarmHeaderBytes);
  co_await to.out(p, m.values, static_cast<std::uint32_t>(s.operand_count * sizeof(F)));
  m.busy[worker] = true;
  charge_element_store(ws, m.busy_slot, worker);
  ++m.outstanding;
}

// One level: send its units in the order written (which respects their dependencies: COS q2
// before (e5)), each to the nearest free worker once its operands are in; take a result
// whenever the next unit cannot go. The level ends with its last result.
template <class F>
sim::Task run_level(occam::Process& p, Master<F>& m, int level) {
  const auto units = level_operations(level, m.trig);
  m.ready.fill(true);
  for (const auto& s : units) {
    for (Variable v : s.outputs()) m.ready[static_cast<std::size_t>(v)] = false;
  }
  const std::size_t workers = m.busy.size();
  std::size_t next = 0;
  while (next < units.size() || m.outstanding > 0) {
    std::size_t worker = workers;
    if (next < units.size()) {
      bool ready = true;
      for (Variable v : units[next].inputs()) {
        charge_element_test(m.ws, m.ready_slot, static_cast<std::size_t>(v));
        if (!m.ready[static_cast<std::size_t>(v)]) { ready = false; break; }
      }
      for (std::size_t i = 0; ready && i < workers; ++i) {
        charge_element_test(m.ws, m.busy_slot, m.routes.order[i]);
        if (!m.busy[m.routes.order[i]]) { worker = m.routes.order[i]; break; }
      }
    }
    if (worker == workers) {
      co_await receive_result(p, m);
      continue;
    }
    co_await send_work(p, m, units[next], worker);
    ++next;
    m.ws.op(Instr::ldl, m.loop_slot + 1);
    m.ws.op(Instr::adc, 1);
    m.ws.op(Instr::stl, m.loop_slot + 1);
  }
}

template <class F>
sim::Task farm_master(occam::Process& p, ControlLoopConfig cfg, FarmRoutes routes, std::vector<FarmChannel*> down,
                      std::vector<FarmChannel*> up, occam::Channel<Sample<F>>& sensors,
                      occam::Channel<Torques<F>>& actuators, ControlRecord& record) {
  Master<F> m(p, cfg, std::move(routes), std::move(down), std::move(up));
  t800::Workspace& ws = m.ws;
  const double tick_s = 1e-9 * static_cast<double>(p.priority() == occam::Priority::high ? t800::facts::timer0_tick_ns : t800::facts::timer1_tick_ns);
  const auto period_ticks = static_cast<std::uint32_t>(std::llround(cfg.options.period_s / tick_s));
  record.timer_tick_ns = static_cast<std::uint32_t>(std::llround(tick_s * 1e9));
  std::uint32_t next = 0;
  co_await occam::Timer::read(p, next);
  Sample<F> sample{};
  for (std::uint64_t k = 0; k < cfg.periods; ++k) {
    ws.op(Instr::ldl, m.loop_slot);
    ws.op(Instr::ldc, period_ticks);
    ws.op(Instr::sum);
    ws.op(Instr::stl, m.loop_slot);
    next += period_ticks;
    co_await occam::Timer::wait_after(p, next);
    const sim::Time sampled = p.now();
    co_await sensors.in(p, sample);
    m.c.take_sample(sample);
    if (k == 0) {
      m.c.q1_old.preset(sample.q1);
      m.c.q2_old.preset(sample.q2);
    }
    std::uint32_t t[5];
    sim::Time at[5];
    co_await occam::Timer::read(p, t[0]);
    at[0] = p.now();
    for (int level = 1; level <= 4; ++level) {
      co_await run_level(p, m, level);
      co_await occam::Timer::read(p, t[level]);
      at[level] = p.now();
    }
    const Torques<F> tau = m.c.torques();
    co_await actuators.out(p, tau);
    m.c.shift_history();
    charge_loop_end(ws, static_cast<std::uint16_t>(m.loop_slot + 2), static_cast<std::uint16_t>(m.loop_slot + 1));

    const sim::Duration latency = p.now() - sampled;
    // The loop's own instructions end this period's work (tin spends them anyway, at once).
    co_await p.spend();
    const sim::Duration cycle = p.now() - sampled;
    record.add_period(t, at, latency, cycle, cfg.options.period_s, tau);
  }
  // Stop every worker, then take their last results: the run ends with no process blocked.
  for (std::size_t w = 0; w < m.busy.size(); ++w) {
    m.header = pack(Header{kStop, static_cast<std::int32_t>(w), 0});
    co_await m.down[m.routes.route[w]]->out(p, m.header, kFarmHeaderBytes);
    ++m.outstanding;
  }
  while (m.outstanding > 0) co_await receive_result(p, m);
}

// The worker: the whole controller program, of which each message selects one unit. The
// operands land in the unit's own variables (the input buffer is declared as them).
template <class F>
sim::Task farm_worker(occam::Process& p, ControlLoopConfig cfg, FarmChannel& work, FarmChannel& results) {
  Controller2Dof<F> c(p, cfg.memory, cfg.robot, cfg.options);
  FarmPacket header{}, values{};
  for (;;) {
    co_await work.in(p, header, kFarmHeaderBytes);
    Header h = unpack(header);
    if (h.op == kStop) {
      co_await results.out(p, header, kFarmHeaderBytes);
      co_return;
    }
    co_await work.in(p, values, static_cast<std::uint32_t>(h.count) * sizeof(F));
    const OperationSpec& s = operation_spec(static_cast<Operation>(h.op), cfg.options.trig);
    for (std::size_t i = 0; i < s.operand_count; ++i) {
      F v{};
      std::memcpy(&v, values.data() + i * sizeof(F), sizeof(F));
      c.variable(s.operands[i]).preset(v);
    }
    // CASE op: one branch per unit (ldl op; ldc base; diff; ... a jump table)
    c.workspace().op(Instr::ldl, 0);
    c.workspace().op(Instr::ldc, 0);
    c.workspace().op(Instr::diff);
    c.workspace().op(Instr::cj_not_taken);
    c.evaluate(s.op);
    for (std::size_t i = 0; i < s.result_count; ++i) {
      const F v = c.variable(s.results[i]).value();
      std::memcpy(values.data() + i * sizeof(F), &v, sizeof(F));
    }
    h.count = s.result_count;
    header = pack(h);
    co_await results.out(p, header, kFarmHeaderBytes);
    co_await results.out(p, values, static_cast<std::uint32_t>(s.result_count * sizeof(F)));
    c.workspace().op(Instr::j);
  }
}

// The distributor: a work message for this node's worker goes to it (the master sends only
// to free workers, so it is waiting); any other goes down the child link towards its worker.
sim::Task farm_distributor(occam::Process& p, t800::MemoryConfig memory, FarmNode node) {
  t800::Workspace ws(p, memory);
  const std::uint16_t route_slot = ws.allocate(1), target_slot = ws.allocate(1);
  FarmPacket header{}, values{};
  std::size_t stops = 0;
  while (stops < node.subtree_workers) {
    co_await node.from_parent->in(p, header, kFarmHeaderBytes);
    const Header h = unpack(header);
    const std::uint32_t bytes = static_cast<std::uint32_t>(h.count) * node.value_bytes;
    if (bytes > 0) co_await node.from_parent->in(p, values, bytes);
    // target := route[worker]; IF target = local ... ELSE down[target] ! ...
    ws.op(Instr::ldl, target_slot);
    ws.op(Instr::ldl, route_slot);
    ws.op(Instr::wsub);
    ws.op(Instr::ldnl, 0);
    ws.op(Instr::stl, target_slot);
    ws.op(Instr::ldl, target_slot);
    ws.op(Instr::eqc, FarmNode::kLocal);
    ws.op(Instr::cj_not_taken);
    const int target = node.route.at(static_cast<std::size_t>(h.worker));
    if (target == -1) throw std::logic_error("farm: a work message for a worker this node cannot reach");
    FarmChannel& to = target == FarmNode::kLocal ? *node.to_worker : *node.down[static_cast<std::size_t>(target)];
    co_await to.out(p, header, kFarmHeaderBytes);
    if (bytes > 0) co_await to.out(p, values, bytes);
    if (h.op == kStop) ++stops;
    ws.op(Instr::j);
  }
}

// The collector: ALT over its worker's results and the child links'; each goes up. It ends
// when every worker of its subtree has sent its stop.
sim::Task farm_collector(occam::Process& p, t800::MemoryConfig memory, FarmNode node) {
  t800::Workspace ws(p, memory);
  std::vector<occam::Alt::Guard> guards{occam::Alt::input(*node.from_worker)};
  for (auto* ch : node.up) guards.push_back(occam::Alt::input(*ch));
  occam::Alt alt(std::move(guards));
  FarmPacket header{}, values{};
  std::size_t stops = 0;
  while (stops < node.subtree_workers) {
    int chosen = -1;
    co_await alt.select(p, chosen);
    FarmChannel& from = chosen == 0 ? *node.from_worker : *node.up[static_cast<std::size_t>(chosen - 1)];
    co_await from.in(p, header, kFarmHeaderBytes);
    const Header h = unpack(header);
    const std::uint32_t bytes = static_cast<std::uint32_t>(h.count) * node.value_bytes;
    if (bytes > 0) co_await from.in(p, values, bytes);
    co_await node.to_parent->out(p, header, kFarmHeaderBytes);
    if (bytes > 0) co_await node.to_parent->out(p, values, bytes);
    if (h.op == kStop) ++stops;
    ws.op(Instr::j);
  }
}

#define T800EMU_FARM(F)                                                                                         \
  template sim::Task farm_master<F>(occam::Process&, ControlLoopConfig, FarmRoutes, std::vector<FarmChannel*>, \
                                    std::vector<FarmChannel*>, occam::Channel<Sample<F>>&,                     \
                                    occam::Channel<Torques<F>>&, ControlRecord&);                              \
  template sim::Task farm_worker<F>(occam::Process&, ControlLoopConfig, FarmChannel&, FarmChannel&);
T800EMU_FARM(float)
T800EMU_FARM(double)
#undef T800EMU_FARM

}  // namespace t800emu::kernels
