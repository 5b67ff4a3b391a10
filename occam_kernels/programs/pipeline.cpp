#include "occam_kernels/programs/pipeline.hpp"

#include <algorithm>
#include <deque>
#include <memory>

#include <fmt/format.h>

#include "emulator/occam/timer.hpp"
#include "emulator/program/operation_cycles.hpp"
#include "occam_kernels/programs/periodic.hpp"
#include "occam_kernels/programs/shipped.hpp"

namespace t800emu::kernels {

std::vector<std::vector<std::size_t>> pipeline_hops(const program::ControllerShape& shape,
                                                    const std::vector<std::vector<std::size_t>>& levels) {
  const std::size_t n = shape.variables.size();
  std::vector<bool> have(n, false);  // at stage k: inputs and what levels 1..k wrote
  for (std::size_t v : shape.sample) have[v] = true;
  for (const auto& [from, to] : shape.history) have[from] = have[to] = true;
  std::vector<std::vector<std::size_t>> hops;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    for (std::size_t op : levels[k]) {
      for (std::size_t v : shape.operations[op].writes) have[v] = true;
    }
    std::vector<bool> later(n, false);  // read by a later level, or an output
    for (std::size_t l = k + 1; l < levels.size(); ++l) {
      for (std::size_t op : levels[l]) {
        for (std::size_t v : shape.operations[op].reads) later[v] = true;
      }
    }
    for (std::size_t v : shape.outputs) later[v] = true;
    std::vector<std::size_t> hop;
    for (std::size_t v = 0; v < n; ++v) {
      if (have[v] && later[v]) hop.push_back(v);
    }
    hops.push_back(std::move(hop));
  }
  return hops;
}

std::vector<std::vector<std::size_t>> balanced_stages(const std::vector<std::vector<std::size_t>>& levels,
                                                      const std::vector<std::uint64_t>& cycles, std::size_t stages) {
  const std::size_t n = levels.size();
  if (stages == 0 || stages >= n) return levels;
  std::vector<std::uint64_t> prefix(n + 1, 0);  // cycles of levels [0, i)
  for (std::size_t i = 0; i < n; ++i) {
    prefix[i + 1] = prefix[i];
    for (std::size_t op : levels[i]) prefix[i + 1] += cycles[op];
  }
  // best[k][i]: the least possible largest stage for levels [0, i) on k stages; cut[k][i] where
  // the k-th stage starts. Ties go to the earliest cut, so the result is deterministic.
  constexpr std::uint64_t kNone = ~std::uint64_t{0};
  std::vector<std::vector<std::uint64_t>> best(stages + 1, std::vector<std::uint64_t>(n + 1, kNone));
  std::vector<std::vector<std::size_t>> cut(stages + 1, std::vector<std::size_t>(n + 1, 0));
  best[0][0] = 0;
  for (std::size_t k = 1; k <= stages; ++k) {
    for (std::size_t i = k; i <= n; ++i) {
      for (std::size_t j = k - 1; j < i; ++j) {
        if (best[k - 1][j] == kNone) continue;
        const std::uint64_t worst = std::max(best[k - 1][j], prefix[i] - prefix[j]);
        if (worst < best[k][i]) {
          best[k][i] = worst;
          cut[k][i] = j;
        }
      }
    }
  }
  std::vector<std::vector<std::size_t>> out(stages);
  std::size_t end = n;
  for (std::size_t k = stages; k >= 1; --k) {
    const std::size_t start = cut[k][end];
    for (std::size_t l = start; l < end; ++l) out[k - 1].insert(out[k - 1].end(), levels[l].begin(), levels[l].end());
    end = start;
  }
  return out;
}

namespace {

// The operations of each stage: a level each, or, when the topology places fewer stages than the
// controller has levels, runs of consecutive levels balanced by their cycles (costed as on the
// first stage's processor).
std::vector<std::vector<std::size_t>> stage_operations(const session::ProgramContext& ctx, const program::ControllerShape& shape) {
  auto levels = operations_by_level(shape);
  std::size_t stages = 0;
  const net::PlaceSpec* first = nullptr;
  for (const auto& p : ctx.topology.places) {
    for (std::size_t k = 1; k <= levels.size(); ++k) {
      if (p.process == fmt::format("stage[{}]", k)) stages = std::max(stages, k);
    }
    if (p.process == "stage[1]") first = &p;
  }
  if (stages == 0 || stages >= levels.size() || first == nullptr) return levels;
  const auto cycles = program::operation_cycles(*ctx.controller, ctx.parameters, ctx.period_s, ctx.network.processor(first->node)->memory());
  return balanced_stages(levels, cycles, stages);
}

// Sample instants of the periods in flight, first stage to last: the latency's start.
struct PipelineClock {
  std::deque<sim::Time> sampled;
};

struct Stage {
  const program::Controller* controller;
  const program::ParameterValues* values;
  const program::ControllerShape* shape;
  const std::vector<std::size_t>* operations;  // this stage's level
  const std::vector<std::size_t>* from_hop;     // what arrives (stage > 1)
  const std::vector<std::size_t>* to_hop;       // what leaves (stage < last)
  std::size_t level;                            // 0-based
  bool first, last;
  t800::MemoryConfig memory;
  std::uint64_t periods;
  double period_s;
};

template <class F>
sim::Task stage_process(occam::Process& p, Stage s, ValueChannel<F>* input, ValueChannel<F>* output,
                        program::ProgramRecord& record, PipelineClock& clock) {
  auto c = s.controller->create<F>(p, s.memory, *s.values);
  const PeriodTimer timer = PeriodTimer::for_process(p, s.period_s, record);
  PeriodLoop loop(c->workspace(), s.periods, timer.ticks, PeriodLoop::Kind::forever);
  const auto& shape = *s.shape;
  std::uint32_t next = 0;
  if (s.first) co_await occam::Timer::read(p, next);
  Values<F> message{};
  const std::vector<std::string> marks = mark_labels(s.level + 1);  // up to this stage's level
  for (std::uint64_t k = 0; k < s.periods; ++k) {
    const t800::CodeOnce body(c->workspace(), "period loop");  // the memory map counts one period's code
    sim::Time started;
    if (s.first) {
      next += timer.ticks;
      loop.charge_next();
      co_await occam::Timer::wait_after(p, next);
      clock.sampled.push_back(p.now());
      occam::mark(p, marks[0]);
      started = p.now();
      co_await input->in(p, message);
      for (std::size_t i = 0; i < shape.sample.size(); ++i) c->preset(shape.sample[i], message[i]);
      if (k == 0) {
        for (const auto& [from, to] : shape.history) c->preset(to, c->value(from));
      }
    } else {
      co_await input->in(p, message);
      started = p.now();
      // The input lands in the receiving stage's variables (the in instruction copies into them).
      for (std::size_t i = 0; i < s.from_hop->size(); ++i) c->preset((*s.from_hop)[i], message[i]);
    }
    std::uint32_t t[2];
    sim::Time at[2];
    co_await occam::Timer::read(p, t[0]);
    at[0] = p.now();
    occam::mark(p, marks[s.level + 1]);
    for (std::size_t op : *s.operations) c->evaluate(op);
    co_await occam::Timer::read(p, t[1]);
    at[1] = p.now();
    if (s.last) occam::mark(p, marks.back());
    record.add_levels(t, at, timer.tick_ns, s.level);
    if (!s.last) {
      for (std::size_t i = 0; i < s.to_hop->size(); ++i) message[i] = c->value((*s.to_hop)[i]);
      co_await output->out(p, message);
    } else {
      for (std::size_t i = 0; i < shape.outputs.size(); ++i) message[i] = c->value(shape.outputs[i]);
      co_await output->out(p, message);
      const sim::Time sampled = clock.sampled.front();
      clock.sampled.pop_front();
      record.end_period<F>(sampled, p.now() - sampled, sim::Duration{}, std::span<const F>(message.data(), shape.outputs.size()));
    }
    if (s.first) c->shift_history();
    loop.end_iteration();
    // This stage's share of a period: from its input to its output done (the next period's
    // input cannot be taken sooner).
    if (p.now() - started > record.cycle_worst) record.cycle_worst = p.now() - started;
  }
}

// PROGRAM pipeline: stage[1] .. stage[L], one per level (§4.4's first option), or fewer stages
// each running consecutive levels (balanced_stages); stage k's values go to stage k+1 over a
// channel (a link when they are on different nodes).
template <class F>
class PipelineProgram final : public session::ProgramInstance {
 public:
  explicit PipelineProgram(const session::ProgramContext& ctx)
      : shape_(ctx.controller->shape(ctx.parameters)),
        levels_(stage_operations(ctx, shape_)),
        hops_(pipeline_hops(shape_, levels_)),
        side_(ctx, shape_) {
    const std::size_t n = levels_.size();
    std::vector<const net::PlaceSpec*> places(n, nullptr);
    for (const auto& p : ctx.topology.places) {
      std::size_t level = 0;
      for (std::size_t k = 1; k <= n; ++k) {
        if (p.process == fmt::format("stage[{}]", k)) level = k;
      }
      if (level == 0) {
        throw net::TopologyError(p.where, fmt::format("program pipeline has no process '{}' (it has: stage[1] .. stage[{}])", p.process, n));
      }
      places[level - 1] = &p;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (places[k] == nullptr) {
        throw net::TopologyError(ctx.topology.program_where, fmt::format("program pipeline needs: PLACE stage[{}] ON <node>", k + 1));
      }
    }
    // Stage 1 keeps the history (it copies q(k) to q(k-1) at the period's end): a history value
    // computed in a later stage would have to travel back, and a pipeline passes values forward.
    std::vector<bool> stage_one(shape_.variables.size(), false);
    for (std::size_t v : shape_.sample) stage_one[v] = true;
    for (std::size_t op : levels_.front()) {
      for (std::size_t v : shape_.operations[op].writes) stage_one[v] = true;
    }
    for (const auto& [from, to] : shape_.history) {
      if (n > 1 && !stage_one[from]) {
        throw net::TopologyError(ctx.topology.program_where,
                                 fmt::format("program pipeline cannot run controller {}: its history {} := {} is computed after stage 1, "
                                             "which keeps the history, and a pipeline passes values forward only (run it on single or farm)",
                                             shape_.controller, shape_.variables[to], shape_.variables[from]));
      }
    }
    describe_record(shape_, n, ctx.record, false);
    for (std::size_t h = 0; h + 1 < n; ++h) {
      channels_.push_back(std::make_unique<ValueChannel<F>>(fmt::format("hop[{}]", h + 1),
                                                            message_bytes(hops_[h].size(), sizeof(F), places[h + 1]->where)));
      if (!ctx.network.join(*channels_.back(), places[h]->node, places[h + 1]->node)) {
        throw net::TopologyError(places[h + 1]->where, fmt::format("channel hop[{}] from {} to {} cannot be joined: no free link connects them",
                                                                   h + 1, places[h]->node, places[h + 1]->node));
      }
    }
    side_.join_host(ctx, places.front()->node, places.back()->node);
    for (std::size_t k = 0; k < n; ++k) {
      const net::PlaceSpec& place = *places[k];
      t800::Processor& cpu = *ctx.network.processor(place.node);
      const Stage s{ctx.controller, &ctx.parameters, &shape_, &levels_[k], k > 0 ? &hops_[k - 1] : nullptr,
                    k + 1 < n ? &hops_[k] : nullptr, k, k == 0, k + 1 == n, cpu.memory(), ctx.periods, ctx.period_s};
      occam::Process& proc = cpu.create(place.process, priority_of(place.priority));
      cpu.start(proc, stage_process<F>(proc, s, k == 0 ? &side_.sensors : channels_[k - 1].get(),
                                       k + 1 == n ? &side_.actuators : channels_[k].get(), ctx.record, clock_));
    }
    side_.start(ctx, shape_, priority_of(places[0]->priority));
  }

 private:
  program::ControllerShape shape_;
  std::vector<std::vector<std::size_t>> levels_;
  std::vector<std::vector<std::size_t>> hops_;
  PlantSide<F> side_;
  std::vector<std::unique_ptr<ValueChannel<F>>> channels_;
  PipelineClock clock_;
};

}  // namespace

std::unique_ptr<session::ProgramInstance> build_pipeline(const session::ProgramContext& ctx) {
  if (ctx.controller->precision(ctx.parameters) == program::Precision::real64) return std::make_unique<PipelineProgram<double>>(ctx);
  return std::make_unique<PipelineProgram<float>>(ctx);
}

}  // namespace t800emu::kernels
