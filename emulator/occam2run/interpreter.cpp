#include "emulator/occam2run/interpreter.hpp"

#include <string>

#include "emulator/occam2run/context.hpp"
#include "emulator/occam2run/execution.hpp"

namespace t800emu::occam2run {

using namespace occam2;

namespace {

bool byte_channel(const Decl& d) {
  const types::Type& t = d.type;
  return t.prim == types::Prim::Chan && t.dims.empty() && t.protocol != nullptr && !t.protocol->tagged &&
         t.protocol->items.size() == 1 && !t.protocol->items[0].element && t.protocol->items[0].type.prim == types::Prim::Byte &&
         t.protocol->items[0].type.dims.empty();
}

sim::Task entry_body(Interpreter::Context& cx, Activation& a, const Spec& entry) {
  cx.ws.op(t800::Instr::ajw, -static_cast<std::int64_t>(cx.layout.of(entry).frame_words + 1));
  co_await execute(cx, a, *entry.body);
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

void Interpreter::start(t800::Processor& cpu, occam::Priority priority, t800::CompileOptions options, EntryChannels channels) {
  occam::Process& p = cpu.create(entry_->names[0]->name, priority);
  top_ = std::make_unique<Activation>(0, nullptr, layout_.top().cells, layout_.top().storage_bytes, 0, true);
  entry_context_ = std::make_unique<Context>(p, cpu.memory(), options, layout_, compilation_.files, where_, entry_->names[0]->name);
  Context& cx = *entry_context_;
  cx.timer_observer = &timer_observer_;
  // the top level's VALs: constants in the code
  for (const auto& s : compilation_.program.specs) {
    if (s->kind == SpecKind::Abbreviation || s->kind == SpecKind::Retypes) {
      const Decl& d = *s->names[0];
      Cell& c = top_->cell(d.cell);
      c.data = top_->storage(d.offset);
      c.dims.assign(s->value->type.dims.begin(), s->value->type.dims.end());
      c.reach = Reach::constant;
      eval_bytes(cx, *top_, *s->value, c.data);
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
  cpu.start(p, entry_body(cx, *entry_activation_, *entry_));
}

std::string Interpreter::whereabouts(const occam::Process& p) const {
  const auto it = where_.find(&p);
  if (it == where_.end()) return {};
  return "PROC " + it->second.proc + ", " + compilation_.files.where(it->second.at);
}

}  // namespace t800emu::occam2run
