#include "emulator/occam2run/layout.hpp"

#include <algorithm>
#include <string>

#include "emulator/occam2run/predefined_run.hpp"
#include "emulator/occam2run/runtime.hpp"
#include "emulator/t800/costed_array.hpp"

namespace t800emu::occam2run {

using namespace occam2;

namespace {

// A T800 addresses 4 GiB but boards held a few MiB: a program's workspace beyond 64 MiB is a
// mistake (or a fuzzer's), refused before anything is allocated.
constexpr std::size_t kMaxWorkspaceBytes = std::size_t{64} << 20;

std::size_t product(const types::Type& t) {
  std::size_t n = 1;
  for (std::int64_t d : t.dims) n *= d > 0 ? static_cast<std::size_t>(d) : 1;
  return n;
}

class Walker {
 public:
  Walker(std::unordered_map<const void*, Unit>& units, const Diagnostics& d) : units_(units), diagnostics_(d) {}

  void unit(Unit& u, const std::vector<SpecPtr>& specs, const Process* body) {
    Unit* saved = current_;
    const std::uint16_t saved_words = words_;
    current_ = &u;
    words_ = 0;
    for (const auto& s : specs) spec(*s);
    if (body != nullptr) process(*body);
    current_ = saved;
    words_ = saved_words;
  }

  void declare(Decl& d, const Spec* spec) {
    d.unit_depth = current_->depth;
    d.cell = static_cast<int>(current_->cells++);
    std::size_t bytes = 8;  // a scalar's cell, a pointer
    // an abbreviation of an open type (`VAL []BYTE s IS "text":`) holds its value's size
    const types::Type& t = spec != nullptr && spec->value && spec->value->type.is_array() ? spec->value->type : d.type;
    if (types::is_data(t.prim) || t.prim == types::Prim::Chan || t.prim == types::Prim::Timer) {
      bytes = std::max<std::size_t>(8, element_bytes(t.prim) * product(t));
    }
    current_->storage_bytes = (current_->storage_bytes + 7) / 8 * 8;
    d.offset = current_->storage_bytes;
    current_->storage_bytes += bytes;
    if (current_->storage_bytes > kMaxWorkspaceBytes) {
      diagnostics_.error(ErrorClass::Unsupported, d.pos,
                         "the names declared here and before it in this workspace take more than 64 MiB, expected a program "
                         "whose data fits a T800's memory");
    }
    words_ = static_cast<std::uint16_t>(words_ + Layout::words(d, spec));
    current_->frame_words = std::max(current_->frame_words, words_);
  }

  void spec(Spec& s) {
    switch (s.kind) {
      case SpecKind::Declaration:
      case SpecKind::Abbreviation:
      case SpecKind::Retypes:
        for (auto& d : s.names) declare(*d, &s);
        if (s.value) expr(*s.value);
        break;
      case SpecKind::Protocol: break;
      case SpecKind::Proc:
      case SpecKind::Function: routine(s); break;
    }
  }

  void routine(Spec& s) {
    Unit& u = units_[&s];
    u.depth = current_->depth + 1;
    Unit* saved = current_;
    const std::uint16_t saved_words = words_;
    current_ = &u;
    words_ = 0;
    for (auto& f : s.formals) {
      // parameters have cells but no local words: they lie above the frame
      f.decl->unit_depth = u.depth;
      f.decl->cell = static_cast<int>(u.cells++);
      u.storage_bytes = (u.storage_bytes + 7) / 8 * 8;
      f.decl->offset = u.storage_bytes;
      u.storage_bytes += std::max<std::size_t>(8, element_bytes(f.decl->type.prim) * product(f.decl->type));
    }
    for (const auto& v : s.valof_specs) spec(*v);
    if (s.body) u.waits = process(*s.body);
    for (const auto& r : s.result_values) expr(*r);
    current_ = saved;
    words_ = saved_words;
  }

  // A PAR branch: a workspace of its own, inside the parent's.
  void branch(const Process& p, Decl* index) {
    Unit& u = units_[&p];
    u.depth = current_->depth + 1;
    Unit* saved = current_;
    const std::uint16_t saved_words = words_;
    current_ = &u;
    words_ = 0;
    if (index != nullptr) declare(*index, nullptr);
    process(p);
    current_ = saved;
    words_ = saved_words;
  }

  void specs(const std::vector<SpecPtr>& v) {
    for (const auto& s : v) spec(*s);
  }

  void replicator(const std::optional<Replicator>& r) {
    if (!r) return;
    expr(*r->base);
    expr(*r->count);
  }

  // Returns whether p may wait, and marks it so (Process::waits).
  bool process(const Process& p) {
    const std::uint16_t mark = words_;
    bool waits = false;
    switch (p.kind) {
      case ProcessKind::Skip: break;
      case ProcessKind::Stop: waits = true; break;
      case ProcessKind::Assign:
        for (const auto& e : p.targets) expr(*e);
        for (const auto& e : p.values) expr(*e);
        break;
      case ProcessKind::Output:
      case ProcessKind::Input:
      case ProcessKind::TimerRead:
        waits = true;
        expr(*p.channel);
        for (const auto& i : p.items) {
          if (i.value) expr(*i.value);
          if (i.array) expr(*i.array);
        }
        break;
      case ProcessKind::Delay:
        waits = true;
        expr(*p.channel);
        expr(*p.values[0]);
        break;
      case ProcessKind::CaseInput:
        waits = true;
        expr(*p.channel);
        for (const auto& v : p.variants) variant(v);
        break;
      case ProcessKind::Seq:
      case ProcessKind::If:
      case ProcessKind::Alt:
        if (p.replicator) {
          replicator(p.replicator);
          declare(*p.replicator->index, nullptr);
          words_ = static_cast<std::uint16_t>(words_ + 1);  // the count left, after the index
          current_->frame_words = std::max(current_->frame_words, words_);
        }
        waits = p.kind == ProcessKind::Alt || (p.kind == ProcessKind::Seq && p.replicator);  // a loop: as WHILE
        for (const auto& b : p.body) waits = process(*b) || waits;
        for (const auto& c : p.choices) {
          specs(c.specs);
          if (c.condition) expr(*c.condition);
          waits = process(*c.process) || waits;
        }
        for (const auto& a : p.alternatives) {
          specs(a.specs);
          if (a.precondition) expr(*a.precondition);
          if (a.guard) process(*a.guard);
          if (a.process) process(*a.process);
        }
        break;
      case ProcessKind::Par:
        waits = true;
        if (p.replicator) {
          replicator(p.replicator);
          branch(*p.body[0], p.replicator->index.get());
        } else {
          for (const auto& b : p.body) branch(*b, nullptr);
        }
        break;
      case ProcessKind::While:
        // a loop runs as a process that may wait, so that its time passes as it runs: it can
        // be preempted or timesliced, and a loop that never ends meets the time bound
        expr(*p.values[0]);
        process(*p.body[0]);
        waits = true;
        break;
      case ProcessKind::Case:
        expr(*p.values[0]);
        for (const auto& o : p.options) {
          specs(o.specs);
          waits = process(*o.process) || waits;
        }
        break;
      case ProcessKind::Call:
        for (const auto& e : p.values) expr(*e);
        waits = p.callee == nullptr || p.callee->spec == nullptr || units_.at(p.callee->spec).waits;
        break;
      case ProcessKind::Scoped:
        specs(p.specs);
        waits = process(*p.body[0]);
        break;
    }
    words_ = mark;
    const_cast<Process&>(p).waits = waits;  // the layout's mark on the tree it owns
    return waits;
  }

  void variant(const Variant& v) {
    specs(v.specs);
    for (const auto& i : v.items) {
      if (i.value) expr(*i.value);
      if (i.array) expr(*i.array);
    }
    if (v.process) process(*v.process);
  }

  void expr(const Expr& e) {
    if (e.kind == ExprKind::Call && e.decl != nullptr && e.decl->kind == DeclKind::Predefined &&
        !is_costed_predefined(e.decl->name)) {
      diagnostics_.error(ErrorClass::Unsupported, e.pos,
                         e.decl->name + " is not costed yet, so a program calling it is not run, expected one of " +
                             costed_predefined_list());
    }
    for (const auto& o : e.operands) {
      if (o) expr(*o);
    }
  }

 private:
  std::unordered_map<const void*, Unit>& units_;
  const Diagnostics& diagnostics_;
  Unit* current_ = nullptr;
  std::uint16_t words_ = 0;
};

}  // namespace

bool is_constant(const Expr& e) {
  if (e.constant) return true;
  switch (e.kind) {
    case ExprKind::Literal:
    case ExprKind::String:
    case ExprKind::MostPos:
    case ExprKind::MostNeg: return true;
    case ExprKind::Table:
      return std::all_of(e.operands.begin(), e.operands.end(), [](const ExprPtr& o) { return o && is_constant(*o); });
    case ExprKind::Name:
      return e.decl != nullptr && e.decl->kind == DeclKind::ValAbbreviation && e.decl->spec != nullptr &&
             e.decl->spec->value && !e.decl->type.is_array() && is_constant(*e.decl->spec->value);
    case ExprKind::Monadic:
    case ExprKind::Dyadic:
    case ExprKind::Conversion:
      return std::all_of(e.operands.begin(), e.operands.end(), [](const ExprPtr& o) { return o && is_constant(*o); });
    case ExprKind::Size: return !e.operands.empty() && e.operands[0]->type.is_array() && e.operands[0]->type.dims[0] >= 0;
    default: return false;
  }
}

std::uint16_t Layout::words(const Decl& d, const Spec* spec) {
  const types::Type& t = d.type;
  switch (d.kind) {
    case DeclKind::Variable: {
      const std::size_t bytes = element_bytes(t.prim) * product(t);
      if (t.is_array()) return bytes <= t800::kMaxWorkspaceArrayBytes ? static_cast<std::uint16_t>((bytes + 3) / 4) : 1;
      return bytes > 4 ? 2 : 1;
    }
    case DeclKind::Channel: return static_cast<std::uint16_t>(product(t));
    case DeclKind::Timer: return 0;
    case DeclKind::ValAbbreviation:
      if (d.constant || (spec != nullptr && spec->value && is_constant(*spec->value))) return 0;
      if (t.is_array()) return 1;
      return element_bytes(t.prim) > 4 ? 2 : 1;
    case DeclKind::Abbreviation: return 1;
    case DeclKind::Replicator: return 1;
    default: return 0;
  }
}

Layout::Layout(Program& program, const Diagnostics& diagnostics) {
  Walker w(units_, diagnostics);
  top_.depth = 0;
  w.unit(top_, program.specs, nullptr);
}

}  // namespace t800emu::occam2run
