#include "occam_kernels/programs.hpp"

#include <map>

#include <fmt/format.h>

#include "occam_kernels/farm.hpp"
#include "occam_kernels/pipeline.hpp"

namespace t800emu::kernels {

namespace {

occam::Priority priority_of(net::Priority p) {
  return p == net::Priority::high ? occam::Priority::high : occam::Priority::low;
}

// PROGRAM single: the whole controller in one process, "controller", as in §4.3; the robot and
// trajectory in the environment, joined to it by the sensor and actuator channels.
template <class F>
class SingleProgram final : public ProgramInstance {
 public:
  SingleProgram(const net::Topology& topology, net::Network& network, const ControlLoopConfig& cfg,
                ControlRecord& record) {
    const net::PlaceSpec* place = nullptr;
    for (const auto& p : topology.places) {
      if (p.process != "controller") {
        throw net::TopologyError(p.where,
                                 fmt::format("program single has no process '{}' (it has: controller)", p.process));
      }
      place = &p;
    }
    if (place == nullptr) {
      throw net::TopologyError(topology.program_where, "program single needs: PLACE controller ON <node>");
    }
    t800::Processor& cpu = *network.processor(place->node);
    ControlLoopConfig c = cfg;
    c.memory = cpu.memory();
    occam::Process& controller = cpu.create("controller", priority_of(place->priority));
    cpu.start(controller, control_loop<F>(controller, c, sensors_, actuators_, record));
    occam::Process& robot = network.environment().create("robot", occam::Priority::high);
    network.environment().start(robot, robot_environment<F>(robot, c, sensors_, actuators_, record));
  }

 private:
  occam::Channel<Sample<F>> sensors_{"sensors"};
  occam::Channel<Torques<F>> actuators_{"actuators"};
};

// PROGRAM pipeline: stage[1] .. stage[4], one per level (§4.4's first option); stage k's
// results go to stage k+1 over a channel (a link when they are on different nodes).
template <class F>
class PipelineProgram final : public ProgramInstance {
 public:
  PipelineProgram(const net::Topology& topology, net::Network& network, const ControlLoopConfig& cfg,
                  ControlRecord& record) {
    std::array<const net::PlaceSpec*, 4> places{};
    for (const auto& p : topology.places) {
      int level = 0;
      for (int k = 1; k <= 4; ++k) {
        if (p.process == fmt::format("stage[{}]", k)) level = k;
      }
      if (level == 0) {
        throw net::TopologyError(p.where, fmt::format("program pipeline has no process '{}' (it has: stage[1] .. stage[4])", p.process));
      }
      places[static_cast<std::size_t>(level - 1)] = &p;
    }
    for (int k = 0; k < 4; ++k) {
      if (places[static_cast<std::size_t>(k)] == nullptr) {
        throw net::TopologyError(topology.program_where, fmt::format("program pipeline needs: PLACE stage[{}] ON <node>", k + 1));
      }
    }
    for (std::size_t h = 0; h < 3; ++h) {
      hops_[h] = std::make_unique<occam::Channel<HopMessage<F>>>(
          fmt::format("hop[{}]", h + 1), static_cast<std::uint32_t>(kPipelineHopValues[h] * sizeof(F)));
      if (!network.join(*hops_[h], places[h]->node, places[h + 1]->node)) {
        throw net::TopologyError(places[h + 1]->where,
                                 fmt::format("channel hop[{}] from {} to {} cannot be joined: no free link connects them",
                                             h + 1, places[h]->node, places[h + 1]->node));
      }
    }
    for (int k = 1; k <= 4; ++k) {
      const net::PlaceSpec& place = *places[static_cast<std::size_t>(k - 1)];
      t800::Processor& cpu = *network.processor(place.node);
      ControlLoopConfig c = cfg;
      c.memory = cpu.memory();
      occam::Process& proc = cpu.create(place.process, priority_of(place.priority));
      cpu.start(proc, pipeline_stage<F>(proc, c, k, k == 1 ? &sensors_ : nullptr,
                                        k > 1 ? hops_[static_cast<std::size_t>(k - 2)].get() : nullptr,
                                        k < 4 ? hops_[static_cast<std::size_t>(k - 1)].get() : nullptr,
                                        k == 4 ? &actuators_ : nullptr, record, clock_));
    }
    occam::Process& robot = network.environment().create("robot", occam::Priority::high);
    network.environment().start(robot, robot_environment<F>(robot, cfg, sensors_, actuators_, record));
  }

 private:
  occam::Channel<Sample<F>> sensors_{"sensors"};
  occam::Channel<Torques<F>> actuators_{"actuators"};
  std::array<std::unique_ptr<occam::Channel<HopMessage<F>>>, 3> hops_;
  PipelineClock clock_;
};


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
class FarmProgram final : public ProgramInstance {
 public:
  FarmProgram(const net::Topology& topology, net::Network& network, const ControlLoopConfig& cfg,
              ControlRecord& record) {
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
    ControlLoopConfig master_cfg = cfg;
    t800::Processor& master_cpu = *network.processor(master->node);
    master_cfg.memory = master_cpu.memory();
    occam::Process& m = master_cpu.create("master", priority_of(master->priority));
    master_cpu.start(m, farm_master<F>(m, master_cfg, routes, master_down, master_up, sensors_, actuators_, record));
    for (std::size_t w = 0; w < n; ++w) {
      t800::Processor& cpu = *network.processor(workers[w]->node);
      FarmChannel* to_worker = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("work[{}].local", w))).get();
      FarmChannel* from_worker = channels_.emplace_back(std::make_unique<FarmChannel>(fmt::format("result[{}].local", w))).get();
      nodes_[w].to_worker = to_worker;
      nodes_[w].from_worker = from_worker;
      ControlLoopConfig c = cfg;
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
    occam::Process& robot = network.environment().create("robot", occam::Priority::high);
    network.environment().start(robot, robot_environment<F>(robot, cfg, sensors_, actuators_, record));
  }

 private:
  occam::Channel<Sample<F>> sensors_{"sensors"};
  occam::Channel<Torques<F>> actuators_{"actuators"};
  std::vector<std::unique_ptr<FarmChannel>> channels_;
  std::vector<FarmNode> nodes_;
};

}  // namespace

std::vector<std::string> program_names() { return {"single", "pipeline", "farm"}; }

std::unique_ptr<ProgramInstance> build_program(const net::Topology& topology, net::Network& network,
                                               const ControlLoopConfig& config, ControlRecord& record,
                                               const ProgramTable& extra) {
  if (const auto it = extra.find(topology.program); it != extra.end()) return it->second(topology, network, config, record);
  const bool real64 = config.options.precision == Precision::real64;
  if (topology.program == "single") {
    if (real64) return std::make_unique<SingleProgram<double>>(topology, network, config, record);
    return std::make_unique<SingleProgram<float>>(topology, network, config, record);
  }
  if (topology.program == "pipeline") {
    if (real64) return std::make_unique<PipelineProgram<double>>(topology, network, config, record);
    return std::make_unique<PipelineProgram<float>>(topology, network, config, record);
  }
  if (topology.program == "farm") {
    if (real64) return std::make_unique<FarmProgram<double>>(topology, network, config, record);
    return std::make_unique<FarmProgram<float>>(topology, network, config, record);
  }
  std::string known;
  for (const auto& n : program_names()) known += (known.empty() ? "" : ", ") + n;
  throw net::TopologyError(topology.program_where,
                           fmt::format("unknown program '{}' (expected one of: {})", topology.program, known));
}

}  // namespace t800emu::kernels
