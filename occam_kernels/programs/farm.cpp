#include "occam_kernels/programs/farm.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "emulator/occam/alt.hpp"
#include "occam_kernels/programs/period_process.hpp"
#include "occam_kernels/programs/shipped.hpp"

#include <fmt/format.h>
#include <map>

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

// What the master and the workers share: the controller and its levels.
using FarmSetup = MappingSetup;

// The master's variables: the controller's (the values of every level live here), then its
// own bookkeeping (loop counters, busy/ready/sent flags, the header and operand buffer).
template <class F>
struct Master {
  Master(occam::Process& p, const FarmSetup& s, FarmRoutes r, std::vector<FarmChannel*> d, std::vector<FarmChannel*> u,
         std::uint32_t period_ticks)
      : c(s.controller->create<F>(p, s.memory, *s.values)),
        ws(c->workspace()),
        loop(ws, s.periods, period_ticks),
        shape(*s.shape),
        routes(std::move(r)),
        down(std::move(d)),
        up(std::move(u)),
        results(guards_for(up)),
        busy(routes.route.size(), false),
        ready(shape.variables.size(), false) {}

  static std::vector<occam::Alt::Guard> guards_for(const std::vector<FarmChannel*>& up) {
    std::vector<occam::Alt::Guard> g;
    for (auto* ch : up) g.push_back(occam::Alt::input(*ch));
    return g;
  }

  std::unique_ptr<program::ControllerInstance<F>> c;
  t800::Workspace& ws;
  PeriodLoop loop;  // the period loop's next, k and n
  const program::ControllerShape& shape;
  FarmRoutes routes;
  std::vector<FarmChannel*> down, up;
  occam::Alt results;  // ALT i = 0 FOR children: up[i] ? header
  std::vector<bool> busy;
  std::vector<bool> ready;
  std::size_t outstanding = 0;
  FarmPacket header{}, values{};
  t800::Int unit{ws};  // the unit being sent, in the header
  std::uint16_t busy_slot = ws.allocate(1);   // pointer to BOOL busy[workers]
  std::uint16_t ready_slot = ws.allocate(1);  // pointer to BOOL ready[variables]
  std::uint16_t header_slot = ws.allocate(3);
  std::uint16_t buffer_slot = ws.allocate(static_cast<std::uint16_t>(kFarmMaxValues * sizeof(F) / 4));
  // A controller variable's slot, for the cost of copying it (its offset's prefixes): the
  // controller's variables come first, so slot 0 prices them as the cheapest.
  static constexpr std::uint16_t kVariableSlot = 0;
};

// Takes one result message from whichever child link has one and stores its values.
template <class F>
sim::Task receive_result(occam::Process& p, Master<F>& m) {
  const t800::CodeOnce once(m.ws, "farm receive result");
  int chosen = -1;
  co_await m.results.select(p, chosen);
  FarmChannel& from = *m.up[static_cast<std::size_t>(chosen)];
  co_await from.in(p, m.header, kFarmHeaderBytes);
  const Header h = unpack(m.header);
  if (h.count > 0) co_await from.in(p, m.values, static_cast<std::uint32_t>(h.count) * sizeof(F));
  if (h.op != kStop) {
    const program::Operation& s = m.shape.operations.at(static_cast<std::size_t>(h.op));
    for (std::size_t i = 0; i < s.writes.size(); ++i) {
      F v{};
      std::memcpy(&v, m.values.data() + i * sizeof(F), sizeof(F));
      m.c->preset(s.writes[i], v);
      m.ready[s.writes[i]] = true;
      charge_copy<F>(m.ws, m.buffer_slot, Master<F>::kVariableSlot);
      charge_element_store(m.ws, m.ready_slot, s.writes[i]);
    }
  }
  m.busy[static_cast<std::size_t>(h.worker)] = false;
  charge_element_store(m.ws, m.busy_slot, static_cast<std::size_t>(h.worker));
  --m.outstanding;
}

template <class F>
sim::Task send_work(occam::Process& p, Master<F>& m, std::size_t op, std::size_t worker) {
  // header := [op, worker, n]; buffer := operands; out header; out buffer
  const program::Operation& s = m.shape.operations[op];
  t800::Workspace& ws = m.ws;
  const t800::CodeOnce once(ws, "farm send work");
  ws.op(Instr::ldc, static_cast<std::int64_t>(op));
  ws.op(Instr::stl, m.header_slot);
  ws.op(Instr::ldl, m.unit.slot());
  ws.op(Instr::stl, m.header_slot + 1);
  ws.op(Instr::ldc, static_cast<std::int64_t>(s.reads.size()));
  ws.op(Instr::stl, m.header_slot + 2);
  for (std::size_t i = 0; i < s.reads.size(); ++i) {
    const F v = m.c->value(s.reads[i]);
    std::memcpy(m.values.data() + i * sizeof(F), &v, sizeof(F));
    charge_copy<F>(ws, Master<F>::kVariableSlot, static_cast<std::uint16_t>(m.buffer_slot + i * sizeof(F) / 4));
  }
  FarmChannel& to = *m.down[m.routes.route[worker]];
  m.header = pack(Header{static_cast<std::int32_t>(op), static_cast<std::int32_t>(worker), static_cast<std::int32_t>(s.reads.size())});
  co_await to.out(p, m.header, kFarmHeaderBytes);
  co_await to.out(p, m.values, static_cast<std::uint32_t>(s.reads.size() * sizeof(F)));
  m.busy[worker] = true;
  charge_element_store(ws, m.busy_slot, worker);
  ++m.outstanding;
}

// One level: send its operations in program order (which respects their dependencies: COS q2
// before (e5)), each to the nearest free worker once its operands are in; take a result
// whenever the next one cannot go. The level ends with its last result.
template <class F>
sim::Task run_level(occam::Process& p, Master<F>& m, const std::vector<std::size_t>& units) {
  std::fill(m.ready.begin(), m.ready.end(), true);
  for (std::size_t op : units) {
    for (std::size_t v : m.shape.operations[op].writes) m.ready[v] = false;
  }
  const std::size_t workers = m.busy.size();
  std::size_t next = 0;
  while (next < units.size() || m.outstanding > 0) {
    const t800::CodeOnce body(m.ws, "farm master level loop");
    std::size_t worker = workers;
    if (next < units.size()) {
      bool ready = true;
      for (std::size_t v : m.shape.operations[units[next]].reads) {
        charge_element_test(m.ws, m.ready_slot, v);
        if (!m.ready[v]) { ready = false; break; }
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
    m.unit = m.unit + 1;
  }
}

// The farm: a level's operations go to the workers (run_level).
template <class F>
struct FarmLevels {
  static constexpr bool awaits = true;
  Master<F>& m;
  const std::vector<std::vector<std::size_t>>& operations;
  sim::Task run(occam::Process& p, std::size_t level) { return run_level(p, m, operations[level]); }
};

template <class F>
sim::Task farm_master(occam::Process& p, FarmSetup s, FarmRoutes routes, std::vector<FarmChannel*> down,
                      std::vector<FarmChannel*> up, ValueChannel<F>& sensors, ValueChannel<F>& actuators,
                      program::ProgramRecord& record) {
  const PeriodTimer timer = PeriodTimer::for_process(p, s.period_s, record);
  Master<F> m(p, s, std::move(routes), std::move(down), std::move(up), timer.ticks);
  FarmLevels<F> levels{m, *s.levels};
  co_await period_process<F>(p, s, *m.c, m.loop, timer, levels, sensors, actuators, record);
  // Stop every worker, then take their last results: the run ends with no process blocked.
  for (std::size_t w = 0; w < m.busy.size(); ++w) {
    m.header = pack(Header{kStop, static_cast<std::int32_t>(w), 0});
    co_await m.down[m.routes.route[w]]->out(p, m.header, kFarmHeaderBytes);
    ++m.outstanding;
  }
  while (m.outstanding > 0) co_await receive_result(p, m);
}

// The worker: the whole controller program, of which each message selects one operation. The
// operands land in the operation's own variables (the input buffer is declared as them).
template <class F>
sim::Task farm_worker(occam::Process& p, FarmSetup setup, FarmChannel& work, FarmChannel& results) {
  auto c = setup.controller->create<F>(p, setup.memory, *setup.values);
  FarmPacket header{}, values{};
  for (;;) {
    const t800::CodeOnce body(c->workspace(), "farm worker loop");
    co_await work.in(p, header, kFarmHeaderBytes);
    Header h = unpack(header);
    if (h.op == kStop) {
      co_await results.out(p, header, kFarmHeaderBytes);
      co_return;
    }
    co_await work.in(p, values, static_cast<std::uint32_t>(h.count) * sizeof(F));
    const program::Operation& s = setup.shape->operations.at(static_cast<std::size_t>(h.op));
    for (std::size_t i = 0; i < s.reads.size(); ++i) {
      F v{};
      std::memcpy(&v, values.data() + i * sizeof(F), sizeof(F));
      c->preset(s.reads[i], v);
    }
    // CASE op: one branch per operation (ldl op; ldc base; diff; ... a jump table)
    c->workspace().op(Instr::ldl, 0);
    c->workspace().op(Instr::ldc, 0);
    c->workspace().op(Instr::diff);
    c->workspace().op(Instr::cj_not_taken);
    {
      const t800::CodeOnce operation(c->workspace(), setup.shape->operations.at(static_cast<std::size_t>(h.op)).name);
      c->evaluate(static_cast<std::size_t>(h.op));
    }
    for (std::size_t i = 0; i < s.writes.size(); ++i) {
      const F v = c->value(s.writes[i]);
      std::memcpy(values.data() + i * sizeof(F), &v, sizeof(F));
    }
    h.count = static_cast<std::int32_t>(s.writes.size());
    header = pack(h);
    co_await results.out(p, header, kFarmHeaderBytes);
    co_await results.out(p, values, static_cast<std::uint32_t>(s.writes.size() * sizeof(F)));
    c->workspace().op(Instr::j);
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
    const t800::CodeOnce body(ws, "farm distributor loop");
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
    const t800::CodeOnce body(ws, "farm collector loop");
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

namespace {

// "worker[7]" -> 7; -1 if the name is not worker[<decimal>].
int worker_index(const std::string& name) {
  constexpr std::string_view prefix = "worker[";
  if (name.size() <= prefix.size() + 1 || name.compare(0, prefix.size(), prefix) != 0 || name.back() != ']') return -1;
  int v = 0;
  for (std::size_t i = prefix.size(); i + 1 < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || v > 100000) return -1;
    v = v * 10 + (name[i] - '0');
  }
  return v;
}

// PROGRAM farm: master on one node, worker[0] .. worker[N-1] on N others. The workers form a
// tree over the CONNECTs, rooted at the master's node, found breadth first in file order (so
// workers nearer the master come first in its search for a free one); every tree edge carries
// work down one direction of its link and results up the other.
template <class F>
class FarmProgram final : public session::ProgramInstance {
 public:
  explicit FarmProgram(const session::ProgramContext& ctx)
      : shape_(ctx.controller->shape(ctx.parameters)), levels_(operations_by_level(shape_)), side_(ctx, shape_) {
    const net::Topology& topology = ctx.topology;
    net::Network& network = ctx.network;
    for (const auto& op : shape_.operations) {
      if (op.reads.size() > kFarmMaxValues || op.writes.size() > kFarmMaxValues) {
        throw net::TopologyError(topology.program_where, fmt::format("program farm: operation {} has more than {} operands or results",
                                                                     op.name, kFarmMaxValues));
      }
    }
    describe_record(shape_, levels_.size(), ctx.record, false);
    const net::PlaceSpec* master = nullptr;
    std::vector<const net::PlaceSpec*> workers;
    for (const auto& p : topology.places) {
      if (p.process == "master") {
        if (master != nullptr) throw net::TopologyError(p.where, "master is placed twice");
        master = &p;
        continue;
      }
      const int w = worker_index(p.process);
      if (w < 0) {
        throw net::TopologyError(p.where, fmt::format("program farm has no process '{}' (it has: master, worker[0] .. worker[N-1])", p.process));
      }
      if (static_cast<std::size_t>(w) >= workers.size()) workers.resize(static_cast<std::size_t>(w) + 1, nullptr);
      if (workers[static_cast<std::size_t>(w)] != nullptr) throw net::TopologyError(p.where, fmt::format("{} is placed twice", p.process));
      workers[static_cast<std::size_t>(w)] = &p;
    }
    if (master == nullptr) throw net::TopologyError(topology.program_where, "program farm needs: PLACE master ON <node>");
    if (workers.empty()) throw net::TopologyError(topology.program_where, "program farm needs at least one worker: PLACE worker[0] ON <node>");
    for (std::size_t w = 0; w < workers.size(); ++w) {
      if (workers[w] == nullptr) {
        throw net::TopologyError(topology.program_where, fmt::format("program farm needs worker[{}]: workers are numbered 0 .. {} without gaps", w, workers.size() - 1));
      }
    }
    // One process per node: the node's index in `owner` is the worker, or -1 for the master.
    std::map<std::string, int> owner{{master->node, -1}};
    for (std::size_t w = 0; w < workers.size(); ++w) {
      const auto [it, fresh] = owner.emplace(workers[w]->node, static_cast<int>(w));
      if (!fresh) {
        throw net::TopologyError(workers[w]->where, fmt::format("worker[{}] is placed on {}, which already runs {}", w, workers[w]->node,
                                                                it->second < 0 ? std::string("the master") : fmt::format("worker[{}]", it->second)));
      }
    }
    // Breadth first from the master's node over the CONNECTs between farm nodes.
    const std::size_t n = workers.size();
    std::vector<int> parent(n, -2);  // -1: the master; -2: not reached
    std::vector<std::size_t> order;
    std::vector<std::string> frontier{master->node};
    for (std::size_t head = 0; head < frontier.size(); ++head) {
      const std::string here = frontier[head];  // a copy: push_back below may move the strings
      const int here_owner = owner.at(here);
      for (const auto& c : topology.connects) {
        const std::string* there = nullptr;
        if (c.from.node == here) there = &c.to.node;
        else if (c.to.node == here) there = &c.from.node;
        if (there == nullptr) continue;
        const auto it = owner.find(*there);
        if (it == owner.end() || it->second < 0 || parent[static_cast<std::size_t>(it->second)] != -2) continue;
        parent[static_cast<std::size_t>(it->second)] = here_owner;
        order.push_back(static_cast<std::size_t>(it->second));
        frontier.push_back(*there);
      }
    }
    for (std::size_t w = 0; w < n; ++w) {
      if (parent[w] == -2) {
        throw net::TopologyError(workers[w]->where, fmt::format("worker[{}] on {} cannot be reached from the master on {} over the CONNECTs between farm nodes",
                                                                w, workers[w]->node, master->node));
      }
    }
    // Channels: per tree edge one down (work) and one up (results), joined by the edge's link;
    // per worker node one pair between its distributor/collector and its worker.
    nodes_.resize(n);
    std::vector<FarmChannel*> master_down, master_up;
    std::vector<std::size_t> child_slot(n, 0);  // index of w in its parent's down/up lists
    for (std::size_t w : order) {
      FarmChannel* down = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("work[{}]", w))).get();
      FarmChannel* up = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("result[{}]", w))).get();
      const std::string& from = parent[w] < 0 ? master->node : workers[static_cast<std::size_t>(parent[w])]->node;
      if (!network.join(*down, from, workers[w]->node) || !network.join(*up, workers[w]->node, from)) {
        throw net::TopologyError(workers[w]->where, fmt::format("channels work[{0}] and result[{0}] between {1} and {2} cannot be joined: no free link connects them",
                                                                w, from, workers[w]->node));
      }
      auto& list_down = parent[w] < 0 ? master_down : nodes_[static_cast<std::size_t>(parent[w])].down;
      auto& list_up = parent[w] < 0 ? master_up : nodes_[static_cast<std::size_t>(parent[w])].up;
      child_slot[w] = list_down.size();
      list_down.push_back(down);
      list_up.push_back(up);
      nodes_[w].from_parent = down;
      nodes_[w].to_parent = up;
    }
    // Routes: each worker's path of child slots from the master; a node routes w by the slot
    // of the next node on that path, or keeps it when w is its own.
    FarmRoutes routes;
    routes.order = order;
    routes.route.resize(n);
    for (std::size_t w = 0; w < n; ++w) {
      nodes_[w].worker = static_cast<int>(w);
      nodes_[w].route.assign(n, -1);
      nodes_[w].route[w] = FarmNode::kLocal;
      nodes_[w].value_bytes = sizeof(F);
      nodes_[w].subtree_workers = 0;
    }
    for (std::size_t w = 0; w < n; ++w) {
      std::size_t step = w;
      for (int up = parent[w]; up >= 0; step = static_cast<std::size_t>(up), up = parent[static_cast<std::size_t>(up)]) {
        nodes_[static_cast<std::size_t>(up)].route[w] = static_cast<int>(child_slot[step]);
      }
      routes.route[w] = child_slot[step];
      for (int at = static_cast<int>(w); at >= 0; at = parent[static_cast<std::size_t>(at)]) {
        ++nodes_[static_cast<std::size_t>(at)].subtree_workers;
      }
    }
    side_.join_host(ctx, master->node, master->node);
    t800::Processor& master_cpu = *network.processor(master->node);
    const FarmSetup setup{ctx.controller, &ctx.parameters, &shape_, &levels_, master_cpu.memory(), ctx.periods, ctx.period_s};
    occam::Process& m = master_cpu.create("master", priority_of(master->priority));
    master_cpu.start(m, farm_master<F>(m, setup, routes, master_down, master_up, side_.sensors, side_.actuators, ctx.record));
    for (std::size_t w = 0; w < n; ++w) {
      t800::Processor& cpu = *network.processor(workers[w]->node);
      FarmChannel* to_worker = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("work[{}].local", w))).get();
      FarmChannel* from_worker = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("result[{}].local", w))).get();
      nodes_[w].to_worker = to_worker;
      nodes_[w].from_worker = from_worker;
      FarmSetup c = setup;
      c.memory = cpu.memory();
      // The routing processes run at high priority so that messages for other workers pass
      // while this worker computes (they preempt it); the worker at the PLACE's priority.
      occam::Process& d = cpu.create(fmt::format("distributor[{}]", w), occam::Priority::high);
      cpu.start(d, farm_distributor(d, c.memory, nodes_[w]));
      occam::Process& col = cpu.create(fmt::format("collector[{}]", w), occam::Priority::high);
      cpu.start(col, farm_collector(col, c.memory, nodes_[w]));
      occam::Process& wp = cpu.create(workers[w]->process, priority_of(workers[w]->priority));
      cpu.start(wp, farm_worker<F>(wp, c, *to_worker, *from_worker));
    }
    side_.start(ctx, shape_, priority_of(master->priority));
  }

 private:
  program::ControllerShape shape_;
  std::vector<std::vector<std::size_t>> levels_;
  PlantSide<F> side_;
  std::vector<std::unique_ptr<FarmChannel>> channels_;
  std::vector<FarmNode> nodes_;
};

}  // namespace

std::unique_ptr<session::ProgramInstance> build_farm(const session::ProgramContext& ctx) {
  if (ctx.controller->precision(ctx.parameters) == program::Precision::real64) return std::make_unique<FarmProgram<double>>(ctx);
  return std::make_unique<FarmProgram<float>>(ctx);
}


}  // namespace t800emu::kernels
