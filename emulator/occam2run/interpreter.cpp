#include "emulator/occam2run/interpreter.hpp"

#include <optional>
#include <string>
#include <utility>

#include "emulator/occam2run/context.hpp"
#include "emulator/occam2run/execution.hpp"
#include "emulator/occam2/usage.hpp"

namespace t800emu::occam2run {

using namespace occam2;

namespace {

bool byte_channel(const Decl& d) {
  const types::Type& t = d.type;
  return t.prim == types::Prim::Chan && t.dims.empty() && t.protocol != nullptr && !t.protocol->tagged &&
         t.protocol->items.size() == 1 && !t.protocol->items[0].element && t.protocol->items[0].type.prim == types::Prim::Byte &&
         t.protocol->items[0].type.dims.empty();
}

// A process's context lives in its coroutine's frame, so that it goes (with its workspace,
// which counts on its processor's memory map) while the processor is there: at the end, or
// when the kernel destroys the unfinished frames before the network.
struct ContextArgs {
  const Layout* layout;
  const FileSet* files;
  ProcessRecords* records;
  std::string routine;
  const TimerObserver* observer;
  ProcessTime* account;
};

sim::Task entry_body(occam::Process& p, t800::MemoryConfig m, t800::CompileOptions o, ContextArgs c, Activation& a, const Spec& entry) {
  Interpreter::Context cx(p, m, o, *c.layout, *c.files, *c.records, c.routine, c.account);
  cx.timer_observer = c.observer;
  cx.ws.op(t800::Instr::ajw, -static_cast<std::int64_t>(cx.layout.of(entry).frame_words + 1));
  co_await execute(cx, a, *entry.body);
}

sim::Task component_body(occam::Process& p, t800::MemoryConfig m, t800::CompileOptions o, ContextArgs c, Activation& a,
                         const Process& call) {
  Interpreter::Context cx(p, m, o, *c.layout, *c.files, *c.records, c.routine, c.account);
  cx.timer_observer = c.observer;
  co_await call_proc(cx, a, call);
}

}  // namespace

Interpreter::Interpreter(Compilation& compilation)
    : compilation_(compilation), layout_(compilation.program, Diagnostics(compilation.files)) {
  for (const auto& s : compilation.program.specs) {
    if (s->kind == SpecKind::Proc) entry_ = s.get();
  }
  const Diagnostics diagnostics(compilation.files);
  if (entry_ == nullptr) diagnostics.error(ErrorClass::Usage, Position{0, 1, 1}, "no PROC to run, expected a top-level PROC (the last one is run)");
  const auto& formals = entry_->formals;
  bool ok = formals.size() == 3;
  for (const auto& f : formals) ok = ok && !f.is_val && byte_channel(*f.decl);
  if (!ok) {
    diagnostics.error(ErrorClass::Type, entry_->pos,
                      "PROC " + entry_->names[0]->name +
                          " is the program's entry (the last top-level PROC), expected its parameters to be "
                          "(CHAN OF BYTE keyboard, screen, error)");
  }
}

Interpreter::~Interpreter() = default;

void Interpreter::prepare(Context& cx, EntryChannels channels) {
  top_ = std::make_unique<Activation>(0, nullptr, layout_.top().cells, layout_.top().storage_bytes, 0, true);
  // the top level's VALs: constants in the code
  for (const auto& s : compilation_.program.specs) {
    if (s->kind == SpecKind::Abbreviation || s->kind == SpecKind::Retypes) {
      const Decl& d = *s->names[0];
      Cell& c = top_->cell(d.cell);
      c.data = top_->storage(d.offset);
      c.dims.assign(s->value->type.dims.begin(), s->value->type.dims.end());
      c.reach = Reach::constant;
      eval_bytes(cx, *top_, *s->value, c.data, false);
    }
  }
  const Unit& u = layout_.of(*entry_);
  entry_activation_ = std::make_unique<Activation>(u.depth, top_.get(), u.cells, u.storage_bytes, 0, true);
  ByteChannel* ends[3] = {channels.keyboard, channels.screen, channels.error};
  for (std::size_t i = 0; i < 3; ++i) {
    const Decl& f = *entry_->formals[i].decl;
    Cell& c = entry_activation_->cell(f.cell);
    c.data = entry_activation_->storage(f.offset);
    std::memcpy(c.data, &ends[i], sizeof ends[i]);
    c.reach = Reach::pointer;
    c.slot = static_cast<std::uint16_t>(u.frame_words + 1 + i);
  }
}

void Interpreter::start(t800::Processor& cpu, occam::Priority priority, t800::CompileOptions options, EntryChannels channels) {
  occam::Process& p = cpu.create(entry_->names[0]->name, priority);
  {
    // the top level's constants are evaluated without code: a context that charges nothing
    Context constants(p, t800::MemoryConfig::onchip(), options, layout_, compilation_.files, records_, entry_->names[0]->name, nullptr);
    prepare(constants, channels);
  }
  const std::string& name = entry_->names[0]->name;
  ProcessTime* account = &records_.account(entry_->pos, [&] { return "PROC " + name; });
  cpu.start(p, entry_body(p, cpu.memory(), options, {&layout_, &compilation_.files, &records_, name, &timer_observer_, account},
                          *entry_activation_, *entry_));
}

Interpreter::Configuration Interpreter::configuration() const {
  Configuration c;
  const Process* p = entry_->body.get();
  while (p->kind == ProcessKind::Scoped) {
    c.specs.push_back(&p->specs);
    p = p->body[0].get();
  }
  const Diagnostics diagnostics(compilation_.files);
  const std::string why = "a program placed on a network is a configuration: its entry PROC's body is a PAR of PROC calls "
                          "(after its declarations), each PLACEd on a node";
  if (p->kind != ProcessKind::Par) diagnostics.error(ErrorClass::Usage, p->pos, "expected a PAR here: " + why);
  const auto calls = [&](const Process& b) {
    if (b.kind != ProcessKind::Call) diagnostics.error(ErrorClass::Usage, b.pos, "expected a PROC call here: " + why);
  };
  if (p->replicator) calls(*p->body[0]);
  else for (const auto& b : p->body) calls(*b);
  c.par = p;
  return c;
}

std::vector<Interpreter::Component> Interpreter::components() const {
  const Configuration c = configuration();
  const Process& par = *c.par;
  std::vector<Component> out;
  const Diagnostics diagnostics(compilation_.files);
  if (par.replicator) {
    const Expr& base = *par.replicator->base;
    const Expr& count = *par.replicator->count;
    if (!base.constant || !count.constant) diagnostics.error(ErrorClass::Usage, par.pos, "a placed replicated PAR needs a constant base and count");
    for (std::int64_t k = 0; k < *count.constant; ++k) {
      out.push_back({par.body[0]->name + "[" + std::to_string(*base.constant + k) + "]", par.body[0]->pos});
    }
    return out;
  }
  for (const auto& b : par.body) {
    for (const Component& seen : out) {
      if (seen.name == b->name) {
        diagnostics.error(ErrorClass::Usage, b->pos,
                          "PROC " + b->name + " is called twice in the placed PAR (first at line " + std::to_string(seen.pos.line) +
                              "): PLACE names a component by its PROC, so call each once, or use a replicated PAR");
      }
    }
    out.push_back({b->name, b->pos});
  }
  return out;
}

void Interpreter::start_placed(const std::vector<Placement>& placements, occam::Scheduler& configuration_scheduler,
                               t800::CompileOptions options, EntryChannels channels, const Join& join) {
  const Configuration conf = configuration();
  const std::vector<Component> parts = components();
  // The configuration's own declarations (its channels) are made by the configurer, not by
  // code on a processor: a context on the environment, which charges nothing.
  occam::Process& configurer = configuration_scheduler.create("configuration", occam::Priority::low);
  entry_context_ = std::make_unique<Context>(configurer, t800::MemoryConfig::onchip(), options, layout_, compilation_.files, records_,
                                             entry_->names[0]->name, nullptr);
  Context& cfg = *entry_context_;
  prepare(cfg, channels);
  for (const auto* specs : conf.specs) declare_specs(cfg, *entry_activation_, *specs);
  const Process& par = *conf.par;
  std::int64_t base = par.replicator ? *par.replicator->base->constant : 0;
  // each component's activation: a PAR branch's (with the replicator's index)
  std::vector<const Process*> calls;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Process& call = par.replicator ? *par.body[0] : *par.body[k];
    calls.push_back(&call);
    const Unit& u = layout_.of(call);
    auto act = std::make_unique<Activation>(u.depth, entry_activation_.get(), u.cells, u.storage_bytes, u.frame_words, false);
    if (par.replicator) {
      const Decl& index = *par.replicator->index;
      Cell& c = act->cell(index.cell);
      c.data = act->storage(index.offset);
      write_word(c.data, types::Prim::Int, static_cast<std::int32_t>(base + static_cast<std::int64_t>(k)));
      c.reach = Reach::local;
    }
    component_activations_.push_back(std::move(act));
  }
  // each channel argument's ends, from what the PROC does with its parameter
  struct Ends {
    std::optional<std::size_t> writer, reader;
    std::string name;
  };
  std::vector<std::pair<ByteChannel*, Ends>> ends;
  auto find = [&](ByteChannel* ch) -> Ends& {
    for (auto& [c, e] : ends) {
      if (c == ch) return e;
    }
    return ends.emplace_back(ch, Ends{}).second;
  };
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Process& call = *calls[k];
    const Spec& routine = *call.callee->spec;
    const auto use = compilation_.program.formal_use.find(call.callee);
    for (std::size_t i = 0; i < routine.formals.size(); ++i) {
      const Decl& f = *routine.formals[i].decl;
      if (f.type.prim != types::Prim::Chan) continue;
      if (f.type.is_array()) throw PlacementError(k, "PROC " + routine.names[0]->name + " takes an array of channels: a placed PROC takes each channel as its own parameter");
      const Loc l = locate(cfg, *component_activations_[k], *call.values[i]);
      ByteChannel* ch = nullptr;
      std::memcpy(&ch, l.data, sizeof ch);
      if (ch->device() != nullptr) continue;  // the console's
      const unsigned flags = use != compilation_.program.formal_use.end() ? use->second[i] : 0u;
      Ends& e = find(ch);
      e.name = ch->name();
      const auto set = [&](std::optional<std::size_t>& end, const char* what) {
        if (end && *end != k) {
          throw PlacementError(k, "channel " + ch->name() + " has two " + what + "s: " + parts[*end].name + " and " + parts[k].name);
        }
        end = k;
      };
      if ((flags & occam2::kOutput) != 0u) set(e.writer, "writer");
      if ((flags & occam2::kInput) != 0u) set(e.reader, "reader");
    }
  }
  for (auto& [ch, e] : ends) {
    if (!e.writer || !e.reader || *e.writer == *e.reader) continue;  // a soft channel on one processor
    if (!join(*ch, *e.writer, *e.reader)) {
      throw PlacementError(*e.reader, "channel " + e.name + " from " + parts[*e.writer].name + " to " + parts[*e.reader].name +
                                          ": no free link joins their nodes (one channel each way of a link)");
    }
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    t800::Processor& cpu = *placements[k].cpu;
    occam::Process& p = cpu.create(parts[k].name, placements[k].priority);
    cpu.start(p, component_body(p, cpu.memory(), options,
                                {&layout_, &compilation_.files, &records_, entry_->names[0]->name, &timer_observer_,
                                 &records_.account(calls[k]->pos, [&] { return "PROC " + calls[k]->name; })},
                                *component_activations_[k], *calls[k]));
  }
}

std::string Interpreter::whereabouts(const occam::Process& p) const {
  const auto it = records_.live.find(&p);
  if (it == records_.live.end()) return {};
  return "PROC " + it->second.proc + ", " + compilation_.files.where(it->second.at);
}

std::vector<ProcessTime> Interpreter::process_times() const {
  std::map<const ProcessTime*, std::uint64_t> unsettled;  // the live processes' cycles since their marks
  for (const auto& [p, w] : records_.live) {
    if (w.account != nullptr) unsettled[w.account] += ProcessRecords::charged(*p) - w.mark;
  }
  std::vector<ProcessTime> out;
  for (const auto& [key, t] : records_.times) {
    out.push_back(t);
    if (const auto it = unsettled.find(&t); it != unsettled.end()) out.back().cycles += it->second;
  }
  return out;
}

}  // namespace t800emu::occam2run
