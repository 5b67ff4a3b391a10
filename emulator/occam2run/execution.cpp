#include "emulator/occam2run/execution.hpp"

#include <algorithm>
#include <string>
#include <utility>


#include <fmt/format.h>

#include "emulator/occam/alt.hpp"
#include "emulator/occam/par.hpp"
#include "emulator/occam/timer.hpp"
#include "emulator/occam2run/intrinsics.hpp"
#include "emulator/t800/control_flow.hpp"
#include "emulator/t800/costed_array.hpp"

namespace t800emu::occam2run {

using namespace occam2;
using t800::Cond;
using t800::Cost;
using t800::Instr;
using t800::Word;
using types::Prim;

namespace {

void run_statement(Ctx& cx, Activation& a, const Process& p, t800::CodeOnce& code);

// A FUNCTION runs without giving the processor up (its code does not wait): one whose loops
// would run past 2^28 cycles (13 s at 20 MHz) is stopped as a run-time error, not left to run
// for ever.
constexpr std::uint64_t kFunctionCycleBudget = std::uint64_t{1} << 28;
void check_budget(Ctx& cx) {
  if (cx.proc.pending() > kFunctionCycleBudget) throw t800::RunTimeError("a FUNCTION ran more than 2^28 cycles without ending");
}

// Replicas of a replicated PAR (or guards of an ALT) beyond this are refused: each is a
// process (or a guard) the host must hold.
constexpr std::int64_t kMaxReplicas = 65536;

// A loop's iterations spend their cycles as they go once this many are pending, so that the
// loop's time passes on the processor (preemption, timeslicing, the time bound).
constexpr std::uint64_t kSpendEvery = 1000;

// Every this many statements that may wait, a process returns to the kernel and is resumed
// from its event queue at the same instant. A statement that completes without waiting (a
// console input, say) hands back to its awaiter by symmetric transfer, which unoptimised builds
// compile as a call: a run of such statements would grow the stack until it overflows; the
// hop unwinds it.
constexpr std::uint32_t kUnwindEvery = 256;
struct Unwind {
  sim::Kernel& kernel;
  bool await_ready() const noexcept { return false; }
  void await_suspend(std::coroutine_handle<> h) { kernel.resume_at(kernel.now(), h); }
  void await_resume() const noexcept {}
};

// A PROC defined in the same file lies within a few hundred bytes of its call: one pfix
// (docs/cost-model.md, "PROC calls").
constexpr std::int64_t kProcCallOffset = 0x40;

[[noreturn]] void rethrow_at(Ctx& cx, Position at, const std::exception& e) {
  std::string what = e.what();
  const std::string prefix = "occam run-time error: ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  throw RunError(fmt::format("{}: run-time error: {}", cx.files.where(at), what));
}

// Runs f, turning the kernel SDK's run-time errors into errors at `at`.
template <class F>
void at_statement(Ctx& cx, Position at, F&& f) {
  try {
    f();
  } catch (const t800::RunTimeError& e) {
    rethrow_at(cx, at, e);
  }
}

// The time of `tim ? AFTER t` or of a timer guard: the occam layer's sequence loads a variable
// (`ldl t`, cost table); the code of any other expression takes the place of that load.
void charge_time(Ctx& cx, const Word& t) {
  if (t.kind() == Word::Kind::local) return;
  cx.ws.charge(t.load());
  const std::uint64_t ldl = Cost::of(Instr::ldl).cycles();
  cx.proc.set_pending(cx.proc.pending() >= ldl ? cx.proc.pending() - ldl : 0);
}

// ------------------------------------------------------------------------------- declarations

struct Mark {
  std::uint16_t words;
  std::size_t channels;
};
Mark mark(Ctx& cx, Activation& a) { return {cx.ws.size_words(), a.channels.size()}; }
void release(Ctx& cx, Activation& a, Mark m) {
  cx.ws.release(m.words);
  a.channels.resize(m.channels);
}

std::size_t product(const types::Type& t) {
  std::size_t n = 1;
  for (std::int64_t d : t.dims) n *= d > 0 ? static_cast<std::size_t>(d) : 1;
  return n;
}

void declare_variable(Ctx& cx, Activation& a, const Decl& d, const Spec* spec) {
  Cell& c = a.cell(d.cell);
  c.data = a.storage(d.offset);
  c.dims.assign(d.type.dims.begin(), d.type.dims.end());
  c.reach = Reach::local;
  const std::size_t bytes = element_bytes(d.type.prim) * product(d.type);
  c.in_workspace = !d.type.is_array() || bytes <= t800::kMaxWorkspaceArrayBytes;
  c.slot = cx.ws.allocate(Layout::words(d, spec));
  if (d.kind == DeclKind::Channel) {
    const std::size_t n = product(d.type);
    for (std::size_t i = 0; i < n; ++i) {
      std::string name = d.type.is_array() ? fmt::format("{}[{}]", d.name, i) : d.name;
      a.channels.push_back(std::make_unique<ByteChannel>(std::move(name), 8));
      ByteChannel* ch = a.channels.back().get();
      std::memcpy(c.data + i * 8, &ch, sizeof ch);
    }
  } else {
    std::memset(c.data, 0, std::max<std::size_t>(bytes, 8));
  }
}

void declare(Ctx& cx, Activation& a, const Spec& s) {
  switch (s.kind) {
    case SpecKind::Declaration:
      for (const auto& d : s.names) declare_variable(cx, a, *d, &s);
      return;
    case SpecKind::Abbreviation:
    case SpecKind::Retypes: {
      const Decl& d = *s.names[0];
      Cell& c = a.cell(d.cell);
      const bool is_val = d.kind == DeclKind::ValAbbreviation || s.is_val;
      if (is_val && is_constant(*s.value)) {
        // folded: a constant in the code
        c.data = a.storage(d.offset);
        eval_bytes(cx, a, *s.value, c.data, false);
        c.dims.assign(s.value->type.dims.begin(), s.value->type.dims.end());
        c.reach = Reach::constant;
        return;
      }
      if (is_val && d.type.is_array() && s.value->kind != ExprKind::Name && s.value->kind != ExprKind::Subscript &&
          s.value->kind != ExprKind::Slice) {
        // an array value that is not a variable (a table of variables): computed into its own storage
        c.data = a.storage(d.offset);
        eval_bytes(cx, a, *s.value, c.data);
        c.dims.assign(s.value->type.dims.begin(), s.value->type.dims.end());
        c.reach = Reach::local;
        c.in_workspace = false;
        c.slot = cx.ws.allocate(1);
        return;
      }
      const ExprKind k = s.value->kind;
      const bool variable = k == ExprKind::Name || k == ExprKind::Subscript || k == ExprKind::Slice;
      // VAL T x IS e: e's value in a new local (occ21 copies it), for an expression and for an
      // element whose address is computed; a whole variable or a constant-index element is
      // just a name for it
      const bool computed = variable && k != ExprKind::Name && !d.type.is_array() && s.kind == SpecKind::Abbreviation &&
                            locate(cx, a, *s.value).kind == Loc::Kind::code;
      if (is_val && !d.type.is_array() && (!variable || computed)) {
        c.data = a.storage(d.offset);
        c.dims.clear();
        c.reach = Reach::local;
        c.in_workspace = true;
        c.slot = cx.ws.allocate(Layout::words(d, &s));
        Loc dst;
        dst.data = c.data;
        dst.prim = d.type.prim;
        dst.kind = Loc::Kind::local;
        dst.slot = c.slot;
        assign_to(cx, a, dst, *s.value);
        return;
      }
      const Loc l = locate(cx, a, *s.value);
      c.data = l.data;
      if (d.type.is_array() && s.kind == SpecKind::Retypes) {
        // the same bytes seen as another array: its dimensions from the declared type, an open
        // one from the byte count
        c.dims.assign(d.type.dims.begin(), d.type.dims.end());
        if (!c.dims.empty() && c.dims.front() < 0) {
          std::size_t inner = element_bytes(d.type.prim);
          for (std::size_t i = 1; i < c.dims.size(); ++i) inner *= static_cast<std::size_t>(c.dims[i]);
          c.dims.front() = static_cast<std::int64_t>(l.bytes() / inner);
        }
      } else {
        c.dims.assign(l.dims.begin(), l.dims.end());
      }
      if (l.kind == Loc::Kind::local || l.kind == Loc::Kind::constant || l.kind == Loc::Kind::pointer) {
        // a name for the same variable: no code
        c.slot = l.slot;
        c.offset = l.kind == Loc::Kind::pointer ? l.offset : 0;
        c.in_workspace = l.in_workspace;
        c.reach = l.kind == Loc::Kind::local ? Reach::local : l.kind == Loc::Kind::pointer ? Reach::pointer : Reach::constant;
        return;
      }
      if (l.pointer_slot && !l.is_array() && element_bytes(l.prim) >= 4 && element_bytes(l.prim) % 4 == 0) {
        // an element at a constant subscript of a vector-space array: a name for it, reached
        // as `ldl p; ldnl k` (costed_array.hpp: no code)
        c.slot = *l.pointer_slot;
        c.offset = l.offset * static_cast<std::int64_t>(element_bytes(l.prim) / 4);
        c.reach = Reach::pointer;
        c.in_workspace = false;
        return;
      }
      // an element or slice: its address in a new slot (`...; stl y`)
      c.slot = cx.ws.allocate(1);
      c.reach = Reach::pointer;
      c.in_workspace = false;
      cx.ws.charge(l.base() + Cost::of(Instr::stl, c.slot));
      return;
    }
    case SpecKind::Protocol:
    case SpecKind::Proc:
    case SpecKind::Function: return;  // no code where they are defined
  }
}

void declare_all(Ctx& cx, Activation& a, const std::vector<SpecPtr>& specs) {
  for (const auto& s : specs) declare(cx, a, *s);
}

// -------------------------------------------------------------------------------- channels

ByteChannel& channel_of(Ctx& cx, Activation& a, const Expr& e, Loc* where = nullptr) {
  const Loc l = locate(cx, a, e);
  if (l.kind == Loc::Kind::code) cx.ws.charge(l.address);  // a channel array's element: its address
  if (where != nullptr) *where = l;
  ByteChannel* ch = nullptr;
  std::memcpy(&ch, l.data, sizeof ch);
  return *ch;
}

// The bytes one item of a protocol takes (its type's size).
std::uint32_t item_bytes(const types::Type& t) {
  std::size_t n = element_bytes(t.prim);
  for (std::int64_t d : t.dims) n *= static_cast<std::size_t>(std::max<std::int64_t>(d, 0));
  return static_cast<std::uint32_t>(n);
}

// One output item: a variable is sent from where it is (`ldlp x` is part of the output's
// sequence); any other expression is computed into a temporary first.
const std::byte* output_source(Ctx& cx, Activation& a, const Expr& e, std::uint32_t& bytes) {
  if (e.kind == ExprKind::Name || e.kind == ExprKind::Subscript || e.kind == ExprKind::Slice) {
    const Loc l = locate(cx, a, e);
    if (l.kind == Loc::Kind::code) cx.ws.charge(l.address);
    bytes = l.is_array() ? static_cast<std::uint32_t>(l.bytes()) : static_cast<std::uint32_t>(element_bytes(l.prim));
    return l.data;
  }
  std::size_t n = element_bytes(e.type.prim);
  for (std::int64_t d : e.type.dims) n *= static_cast<std::size_t>(std::max<std::int64_t>(d, 0));
  auto& temp = a.temporaries.emplace_back(std::max<std::size_t>(n, 8));
  eval_bytes(cx, a, e, temp.data());
  bytes = static_cast<std::uint32_t>(n);
  return temp.data();
}

sim::Task output(Ctx& cx, Activation& a, const Process& p) {
  cx.at(p.pos);
  ByteChannel& ch = channel_of(cx, a, *p.channel);
  for (std::size_t i = 0; i < p.items.size(); ++i) {
    const IoItem& item = p.items[i];
    if (i == 0 && p.tag_index >= 0) {
      const auto tag = static_cast<std::uint8_t>(p.tag_index);  // a tagged protocol's tag: one byte
      co_await ch.out(cx.proc, &tag, 1);
      continue;
    }
    std::uint32_t bytes = 0;
    const std::byte* src = nullptr;
    at_statement(cx, p.pos, [&] { src = output_source(cx, a, *item.value, bytes); });
    if (item.array) {
      // count :: array: the count, then count elements
      const std::int32_t count = read_word(src, item.value->type.prim);
      const std::int32_t count_copy = count;
      co_await ch.out(cx.proc, &count_copy, bytes);
      Loc arr;
      at_statement(cx, p.pos, [&] {
        arr = locate(cx, a, *item.array);
        if (count < 0 || count > arr.dims.front()) throw t800::RunTimeError("counted array output longer than its array");
      });
      std::size_t inner = element_bytes(arr.prim);
      for (std::size_t d = 1; d < arr.dims.size(); ++d) inner *= static_cast<std::size_t>(arr.dims[d]);
      if (count > 0) co_await ch.out(cx.proc, arr.data, static_cast<std::uint32_t>(inner * static_cast<std::size_t>(count)));
      continue;
    }
    co_await ch.out(cx.proc, src, bytes);
  }
  a.temporaries.clear();
}

sim::Task input_items(Ctx& cx, Activation& a, const Process& p, ByteChannel& ch, const std::vector<IoItem>& items,
                      std::size_t first) {
  for (std::size_t i = first; i < items.size(); ++i) {
    const IoItem& item = items[i];
    Loc l;
    at_statement(cx, p.pos, [&] {
      l = locate(cx, a, *item.value);
      if (l.kind == Loc::Kind::code) cx.ws.charge(l.address);
    });
    const std::uint32_t bytes = l.is_array() ? static_cast<std::uint32_t>(l.bytes()) : static_cast<std::uint32_t>(element_bytes(l.prim));
    co_await ch.in(cx.proc, l.data, bytes);
    if (item.array) {
      const std::int32_t count = read_word(l.data, l.prim);
      Loc arr;
      at_statement(cx, p.pos, [&] {
        arr = locate(cx, a, *item.array);
        if (count < 0 || count > arr.dims.front()) throw t800::RunTimeError("counted array input longer than its array");
      });
      std::size_t inner = element_bytes(arr.prim);
      for (std::size_t d = 1; d < arr.dims.size(); ++d) inner *= static_cast<std::size_t>(arr.dims[d]);
      if (count > 0) co_await ch.in(cx.proc, arr.data, static_cast<std::uint32_t>(inner * static_cast<std::size_t>(count)));
    }
  }
}

sim::Task input(Ctx& cx, Activation& a, const Process& p) {
  cx.at(p.pos);
  ByteChannel& ch = channel_of(cx, a, *p.channel);
  co_await input_items(cx, a, p, ch, p.items, 0);
}

// c ? CASE: the tag, then the variant's items and process.
sim::Task case_input(Ctx& cx, Activation& a, const Process& p) {
  cx.at(p.pos);
  ByteChannel& ch = channel_of(cx, a, *p.channel);
  std::uint8_t tag = 0;
  co_await ch.in(cx.proc, &tag, 1);
  const Variant* chosen = nullptr;
  for (const auto& v : p.variants) {
    if (v.tag_index == tag) chosen = &v;
  }
  if (chosen == nullptr) {
    at_statement(cx, p.pos, [] { throw t800::RunTimeError("CASE input: no variant for the tag received"); });
  }
  // the tag selects its variant as a CASE does (`ldl tag; eqc t; cj ...`)
  cx.ws.charge(Cost::of(Instr::ldl, cx.ws.size_words()) + Cost::of(Instr::eqc, tag) + Cost::of(Instr::cj_not_taken));
  const Mark m = mark(cx, a);
  declare_all(cx, a, chosen->specs);
  co_await input_items(cx, a, p, ch, chosen->items, 0);
  if (chosen->process) {
    if (chosen->process->waits) co_await execute(cx, a, *chosen->process);
    else at_statement(cx, chosen->process->pos, [&] { run(cx, a, *chosen->process); });
  }
  release(cx, a, m);
}

// --------------------------------------------------------------------------------- PAR

sim::Task branch(Ctx& parent, Activation& a, const Process& body, occam::Process& q, const Decl* index, std::int32_t i) {
  const Unit& u = parent.layout.of(body);
  ProcessTime& account = parent.records.account(body.pos, [&] {
    return body.kind == ProcessKind::Call ? "PROC " + body.name : "PAR branch in PROC " + parent.routine;
  });
  Ctx cx(q, parent.ws.memory(), parent.ws.options(), parent.layout, parent.files, parent.records, parent.routine, &account);
  cx.timer_observer = parent.timer_observer;
  Activation act(u.depth, &a, u.cells, u.storage_bytes, u.frame_words, false);
  if (index != nullptr) {
    Cell& c = act.cell(index->cell);
    c.data = act.storage(index->offset);
    write_word(c.data, Prim::Int, i);
    c.slot = cx.ws.allocate(1);
    c.reach = Reach::local;
  }
  if (body.waits) co_await execute(cx, act, body);
  else at_statement(cx, body.pos, [&] { run(cx, act, body); });
}

sim::Task par(Ctx& cx, Activation& a, const Process& p) {
  cx.at(p.pos);
  occam::Par par(fmt::format("par@{}", p.pos.line));
  if (p.priority) par.priority_first();
  if (p.replicator) {
    Word base(0), count(0);
    at_statement(cx, p.pos, [&] {
      base = eval_word(cx, a, *p.replicator->base);
      count = eval_word(cx, a, *p.replicator->count);
      t800::detail::check(base);
      t800::detail::check(count);
      if (count.value() < 0) throw t800::RunTimeError("PAR FOR: negative replicator count");
      if (count.value() > kMaxReplicas) throw t800::RunTimeError("PAR FOR: more than 65536 replicas");
    });
    const Process& body = *p.body[0];
    const Decl* index = p.replicator->index.get();
    for (std::int32_t k = 0; k < count.value(); ++k) {
      const std::int32_t i = base.value() + k;
      par.add([&cx, &a, &body, index, i](occam::Process& q) { return branch(cx, a, body, q, index, i); });
    }
  } else {
    for (const auto& b : p.body) {
      const Process& body = *b;
      par.add([&cx, &a, &body](occam::Process& q) { return branch(cx, a, body, q, nullptr, 0); });
    }
  }
  co_await par.run(cx.proc);
}

// --------------------------------------------------------------------------------- ALT

// A guard of the ALT, with the values of the replicators around it (a replicated ALT's, and
// those of the replicated ALTs nested in it) to set when it is chosen.
// (a std::vector: boost's small_vector copy trips GCC 12's -Wstringop-overread here, a false positive;
// an empty vector, the common case, copies without allocating)
using AltIndices = std::vector<std::pair<Cell*, std::int32_t>>;
struct AltOption {
  const Alternative* alt;
  AltIndices indices;
};

// The guards of an ALT, nested ALTs' among them: occ21 enables a nested ALT's guards in the
// enclosing ALT's one sequence, so a nested ALT costs only its guards (docs/cost-model.md, "ALT").
struct AltGuards {
  Ctx& cx;
  Activation& a;
  std::vector<AltOption> options;
  std::vector<occam::Alt::Guard> guards;
  AltIndices indices;  // the replicators around the guards being added

  void add(const Alternative& alt) {
    declare_all(cx, a, alt.specs);
    if (alt.guard_kind == GuardKind::Nested) {
      add_all(*alt.process);
      return;
    }
    bool enabled = true;
    if (alt.precondition) {
      const Cond c = eval_cond(cx, a, *alt.precondition);
      t800::detail::check(c);
      if (!c.is_constant()) cx.ws.charge(c.as_value());
      enabled = c.value();
    }
    switch (alt.guard_kind) {
      case GuardKind::Input:
      case GuardKind::CaseInput: {
        ByteChannel& ch = channel_of(cx, a, *alt.guard->channel);
        guards.push_back(occam::Alt::input(ch, enabled));
        break;
      }
      case GuardKind::Timer: {
        const Word t = eval_word(cx, a, *alt.guard->values[0]);
        t800::detail::check(t);
        charge_time(cx, t);
        guards.push_back(occam::Alt::timer_after(static_cast<std::uint32_t>(t.value()), enabled));
        break;
      }
      case GuardKind::Skip: guards.push_back(occam::Alt::skip(enabled)); break;
      case GuardKind::Nested: break;
    }
    options.push_back({&alt, indices});
  }

  // An ALT's alternatives, or a replicated ALT's for each value of its index.
  void add_all(const Process& p) {
    if (!p.replicator) {
      for (const auto& alt : p.alternatives) add(alt);
      return;
    }
    const Word base = eval_word(cx, a, *p.replicator->base);
    const Word count = eval_word(cx, a, *p.replicator->count);
    t800::detail::check(base);
    t800::detail::check(count);
    if (count.value() < 0) throw t800::RunTimeError("ALT FOR: negative replicator count");
    if (count.value() > kMaxReplicas - static_cast<std::int64_t>(guards.size())) {
      throw t800::RunTimeError("ALT FOR: more than 65536 guards");
    }
    const Decl& d = *p.replicator->index;
    Cell& index = a.cell(d.cell);
    index.data = a.storage(d.offset);
    index.reach = Reach::local;
    index.slot = cx.ws.size_words();
    indices.emplace_back(&index, 0);
    for (std::int32_t k = 0; k < count.value(); ++k) {
      write_word(index.data, Prim::Int, base.value() + k);
      indices.back().second = base.value() + k;
      add(p.alternatives[0]);
    }
    indices.pop_back();
  }
};

sim::Task alt(Ctx& cx, Activation& a, const Process& p) {
  cx.at(p.pos);
  const Mark m = mark(cx, a);
  AltGuards all{cx, a, {}, {}, {}};
  at_statement(cx, p.pos, [&] { all.add_all(p); });
  int chosen = -1;
  occam::Alt selector(std::move(all.guards));
  co_await selector.select(cx.proc, chosen);
  const AltOption& o = all.options[static_cast<std::size_t>(chosen)];
  for (const auto& [cell, value] : o.indices) write_word(cell->data, Prim::Int, value);
  const Alternative& alt = *o.alt;
  if (alt.guard_kind == GuardKind::Input) co_await input(cx, a, *alt.guard);
  if (alt.guard_kind == GuardKind::CaseInput) {
    co_await case_input(cx, a, *alt.guard);
  } else if (alt.process) {
    if (alt.process->waits) co_await execute(cx, a, *alt.process);
    else at_statement(cx, alt.process->pos, [&] { run(cx, a, *alt.process); });
  }
  release(cx, a, m);
}

}  // namespace

void declare_specs(Ctx& cx, Activation& a, const std::vector<SpecPtr>& specs) { declare_all(cx, a, specs); }

namespace {

// ---------------------------------------------------------------------------- PROC calls

Activation& definer(Activation& a, int depth) {
  Activation* act = &a;
  while (act->depth() > depth) act = act->outer();
  return *act;
}

// The arguments, as occ21 passes them: a VAL scalar of a word by value (its code leaves it in
// a register, or stored into the new frame beyond the third), a VAL REAL64 or INT64, any
// non-VAL and any array by its address (`ldlp x`, or the pointer `ldl p`).
void bind_arguments(Ctx& caller, Activation& a, const Spec& routine, const std::vector<ExprPtr>& args, Ctx& callee,
                    Activation& act, std::uint16_t frame_words) {
  for (std::size_t i = 0; i < routine.formals.size(); ++i) {
    const Decl& f = *routine.formals[i].decl;
    const Expr& e = *args[i];
    Cell& c = act.cell(f.cell);
    c.slot = static_cast<std::uint16_t>(frame_words + 1 + i);
    const Prim prim = f.type.prim;
    const bool by_value = f.is_val && !f.type.is_array() && prim != Prim::Real64 && prim != Prim::Int64 &&
                          prim != Prim::Chan && prim != Prim::Timer;
    if (by_value) {
      c.data = act.storage(f.offset);
      c.dims.clear();
      c.reach = Reach::local;
      if (prim == Prim::Real32) {
        const Loc l = (e.kind == ExprKind::Name || e.kind == ExprKind::Subscript) ? locate(caller, a, e) : Loc{};
        if (l.data != nullptr && l.kind == Loc::Kind::local) {
          caller.ws.op(Instr::ldl, l.slot);
          std::memcpy(c.data, l.data, 4);
        } else {
          const auto o = eval_real<float>(caller, a, e);
          write_as<float>(c.data, o.value);
          const std::uint16_t t = caller.ws.size_words();
          caller.ws.charge(o.push + Cost::of(Instr::ldlp, t) + Cost::of(Instr::fpstnlsn) + Cost::of(Instr::ldl, t));
        }
      } else {
        eval_bytes(caller, a, e, c.data);  // charges the value's code
      }
      if (i >= 3) caller.ws.op(Instr::stl, -static_cast<std::int64_t>(routine.formals.size() - i));
      continue;
    }
    if (f.is_val && !f.type.is_array() && e.kind != ExprKind::Name && e.kind != ExprKind::Subscript) {
      // a VAL REAL64/INT64 expression: its value in a temporary, passed by address
      c.data = act.storage(f.offset);
      eval_bytes(caller, a, e, c.data);
      const std::uint16_t t = caller.ws.size_words();
      caller.ws.charge(Cost::of(Instr::ldlp, t) + Cost::of(prim == Prim::Real64 ? Instr::fpstnldb : Instr::stl, t) +
                       Cost::of(Instr::ldlp, t));
      c.dims.clear();
      c.reach = Reach::pointer;
      continue;
    }
    const Loc l = locate(caller, a, e);
    c.data = l.data;
    c.dims.assign(l.dims.begin(), l.dims.end());
    c.reach = l.kind == Loc::Kind::constant ? Reach::constant : Reach::pointer;
    c.in_workspace = false;
    caller.ws.charge(l.base());
    if (i >= 3) caller.ws.op(Instr::stl, -static_cast<std::int64_t>(routine.formals.size() - i));
  }
  (void)callee;
}

struct Frame {
  const Spec& routine;
  const Unit& unit;
  Ctx callee;
  Activation act;
  Frame(Ctx& caller, Activation& a, const Spec& r)
      : routine(r),
        unit(caller.layout.of(r)),
        callee(caller, r.names[0]->name),
        act(unit.depth, &definer(a, unit.depth - 1), unit.cells, unit.storage_bytes, 0, true) {}
  // call; ajw -n (the callee's frame and the return address)
  void enter(Ctx& caller) {
    caller.ws.op(Instr::call, kProcCallOffset);
    callee.ws.op(Instr::ajw, -static_cast<std::int64_t>(unit.frame_words + 1));
  }
  // ajw n; ret
  void leave() {
    callee.ws.op(Instr::ajw, unit.frame_words + 1);
    callee.ws.op(Instr::ret);
  }
};

}  // namespace

sim::Task call_proc(Ctx& cx, Activation& a, const Process& call) {
  cx.at(call.pos);
  const Spec& routine = *call.callee->spec;
  Frame f(cx, a, routine);
  at_statement(cx, call.pos, [&] { bind_arguments(cx, a, routine, call.values, f.callee, f.act, f.unit.frame_words); });
  f.enter(cx);
  co_await execute(f.callee, f.act, *routine.body);
  f.leave();
  a.temporaries.clear();
}

void call_proc_now(Ctx& cx, Activation& a, const Process& call) {
  const Spec& routine = *call.callee->spec;
  Frame f(cx, a, routine);
  bind_arguments(cx, a, routine, call.values, f.callee, f.act, f.unit.frame_words);
  f.enter(cx);
  run(f.callee, f.act, *routine.body);
  f.leave();
  a.temporaries.clear();
}

std::vector<std::vector<std::byte>> call_function(Ctx& cx, Activation& a, const Expr& e) {
  const Spec& routine = *e.decl->spec;
  Frame f(cx, a, routine);
  bind_arguments(cx, a, routine, e.operands, f.callee, f.act, f.unit.frame_words);
  f.enter(cx);
  const Mark m = mark(f.callee, f.act);
  declare_all(f.callee, f.act, routine.valof_specs);
  if (routine.body) run(f.callee, f.act, *routine.body);
  std::vector<std::vector<std::byte>> results;
  for (const auto& r : routine.result_values) {
    auto& out = results.emplace_back(16);
    eval_bytes(f.callee, f.act, *r, out.data());  // RESULT: loaded into the registers
  }
  release(f.callee, f.act, m);
  f.leave();
  return results;
}

// ------------------------------------------------------------------------------ processes

namespace {

// A replicated construct's index: its cell, at the slot of the SDK's loop control block.
Cell& bind_index(Activation& a, const Decl& d, std::uint16_t slot) {
  Cell& c = a.cell(d.cell);
  c.data = a.storage(d.offset);
  c.reach = Reach::local;
  c.slot = slot;
  return c;
}

// CASE: the tests that find the selector's option (control_flow.hpp's case_of), charged.
const Option& choose_option(Ctx& cx, Activation& a, const Process& p) {
  const Word s = eval_word(cx, a, *p.values[0]);
  std::vector<std::vector<std::int32_t>> branches;
  std::vector<std::size_t> option_of;
  bool has_else = false;
  std::size_t else_index = 0;
  for (std::size_t i = 0; i < p.options.size(); ++i) {
    if (p.options[i].is_else) {
      has_else = true;
      else_index = i;
      continue;
    }
    auto& v = branches.emplace_back();
    for (std::int64_t x : p.options[i].values) v.push_back(static_cast<std::int32_t>(x));
    option_of.push_back(i);
  }
  const std::size_t chosen = t800::detail::case_of(cx.ws, s, branches, has_else);
  return p.options[chosen < option_of.size() ? option_of[chosen] : else_index];
}

// An IF's choices in turn, a nested IF's among them: the process of the first whose condition
// holds, with its declarations and a replicated IF's index left in place for it (the caller
// releases them after it runs); null if no condition holds, and then nothing is left.
const Process* choose_if(Ctx& cx, Activation& a, const Process& p) {
  const auto try_choice = [&](const Choice& ch) -> const Process* {
    const Mark m = mark(cx, a);
    declare_all(cx, a, ch.specs);
    const Process* chosen = ch.condition == nullptr                        ? choose_if(cx, a, *ch.process)
                            : t800::when(cx.ws, eval_cond(cx, a, *ch.condition)) ? ch.process.get()
                                                                                 : nullptr;
    if (chosen == nullptr) release(cx, a, m);
    return chosen;
  };
  if (p.replicator) {
    const Word base = eval_word(cx, a, *p.replicator->base);
    const Word count = eval_word(cx, a, *p.replicator->count);
    const Decl& d = *p.replicator->index;
    const Mark m = mark(cx, a);
    t800::SeqFor loop(cx.ws, base, count);
    Cell& c = bind_index(a, d, loop.index().slot());
    for (; loop.more(); loop.next()) {
      write_word(c.data, Prim::Int, loop.index().value());
      // a true condition jumps out of the loop to its process
      if (const Process* chosen = try_choice(p.choices[0])) return chosen;
    }
    release(cx, a, m);
    return nullptr;
  }
  for (const auto& ch : p.choices) {
    if (const Process* chosen = try_choice(ch)) return chosen;
  }
  return nullptr;
}

// An IF that does not wait: false if no condition holds.
bool run_if(Ctx& cx, Activation& a, const Process& p) {
  const Mark m = mark(cx, a);
  const Process* chosen = choose_if(cx, a, p);
  if (chosen != nullptr) run(cx, a, *chosen);
  release(cx, a, m);
  return chosen != nullptr;
}

}  // namespace

void run(Ctx& cx, Activation& a, const Process& p) {
  // the statement's own code counts on the memory map the first time it runs on the processor
  t800::CodeOnce code(cx.ws, &p);
  try {
    run_statement(cx, a, p, code);
  } catch (const t800::RunTimeError& e) {
    rethrow_at(cx, p.pos, e);
  }
}

namespace {

void run_statement(Ctx& cx, Activation& a, const Process& p, t800::CodeOnce& code) {
  switch (p.kind) {
    case ProcessKind::Skip: return;
    case ProcessKind::Assign:
      if (p.targets.size() == 1 && p.values.size() == 1) {
        assign(cx, a, *p.targets[0], *p.values[0]);
      } else if (p.values.size() == 1 && p.values[0]->kind == ExprKind::Call && p.values[0]->decl->kind == DeclKind::Predefined) {
        intrinsic_assign(cx, a, *p.values[0], p.targets);  // hi, lo := LONGPROD (x, y, 0)
      } else if (p.values.size() == 1 && p.values[0]->kind == ExprKind::Call) {
        // a, b := f(x): the results, then each stored
        const auto results = call_function(cx, a, *p.values[0]);
        for (std::size_t i = 0; i < p.targets.size(); ++i) {
          const Loc l = locate(cx, a, *p.targets[i]);
          std::memcpy(l.data, results[i].data(), l.is_array() ? l.bytes() : element_bytes(l.prim));
          cx.ws.charge(l.kind == Loc::Kind::local ? Cost::of(Instr::stl, l.slot) : l.base() + Cost::of(Instr::stnl, 0));
        }
      } else if (std::all_of(p.targets.begin(), p.targets.end(), [](const ExprPtr& t) {
                   return !t->type.is_array() && (types::is_integer(t->type.prim) || t->type.prim == Prim::Bool) &&
                          t->type.prim != Prim::Int64;
                 })) {
        // a, b := x, y of words: occ21 loads every value, then stores them last first, what the
        // single assignments cost (costed_int.hpp's assign); the values all taken first
        std::vector<Word> values;
        for (const auto& v : p.values) {
          if (v->type.prim == Prim::Bool) {
            const Cond c = eval_cond(cx, a, *v);
            t800::detail::check(c);
            values.push_back(Word::code(&cx.ws, c.value() ? 1 : 0, c.is_constant() ? Cost::of(Instr::ldc, c.value() ? 1 : 0) : c.as_value(), 1,
                                        t800::WordType::int32));
          } else {
            values.push_back(eval_word(cx, a, *v));
          }
        }
        for (const Word& w : values) t800::detail::check(w);
        for (std::size_t i = 0; i < p.targets.size(); ++i) {
          const Loc l = locate(cx, a, *p.targets[i]);
          const Word& w = values[i];
          if (p.targets[i]->type.prim == Prim::Byte && (w.value() < 0 || w.value() > 255)) throw t800::RunTimeError("BYTE out of range");
          cx.ws.charge(w.load() + l.word_store(byte_sized(l.prim)));
          write_word(l.data, l.prim, w.value());
        }
      } else {
        // a, b := x, y of REALs or arrays: every value first (into temporaries), then the stores
        std::vector<std::vector<std::byte>> values;
        for (const auto& v : p.values) {
          auto& out = values.emplace_back(std::max<std::size_t>(16, item_bytes(v->type)));
          eval_bytes(cx, a, *v, out.data());
          cx.ws.op(Instr::stl, cx.ws.size_words() + static_cast<std::int64_t>(values.size()));
        }
        for (std::size_t i = 0; i < p.targets.size(); ++i) {
          const Loc l = locate(cx, a, *p.targets[i]);
          std::memcpy(l.data, values[i].data(), l.is_array() ? l.bytes() : element_bytes(l.prim));
          cx.ws.op(Instr::ldl, cx.ws.size_words() + static_cast<std::int64_t>(i + 1));
          cx.ws.charge(l.kind == Loc::Kind::local ? Cost::of(Instr::stl, l.slot) : l.base() + Cost::of(Instr::stnl, 0));
        }
      }
      a.temporaries.clear();
      return;
    case ProcessKind::Seq:
      if (p.replicator) {
        const Word base = eval_word(cx, a, *p.replicator->base);
        const Word count = eval_word(cx, a, *p.replicator->count);
        const Decl& d = *p.replicator->index;
        t800::SeqFor loop(cx.ws, base, count);
        Cell& c = bind_index(a, d, loop.index().slot());
        for (; loop.more(); loop.next(), code.repeat()) {
          write_word(c.data, Prim::Int, loop.index().value());
          run(cx, a, *p.body[0]);
          check_budget(cx);
        }
        return;
      }
      for (const auto& b : p.body) run(cx, a, *b);
      return;
    case ProcessKind::If:
      if (!run_if(cx, a, p)) t800::no_condition_true();
      return;
    case ProcessKind::While: {
      // only a FUNCTION's body runs a loop here (a process's loops run in execute())
      t800::While loop(cx.ws);
      while (loop.test(eval_cond(cx, a, *p.values[0]))) {
        run(cx, a, *p.body[0]);
        check_budget(cx);
        code.repeat();
      }
      return;
    }
    case ProcessKind::Case: {
      const Option& o = choose_option(cx, a, p);
      const Mark m = mark(cx, a);
      declare_all(cx, a, o.specs);
      run(cx, a, *o.process);
      release(cx, a, m);
      return;
    }
    case ProcessKind::Call: call_proc_now(cx, a, p); return;
    case ProcessKind::Scoped: {
      const Mark m = mark(cx, a);
      declare_all(cx, a, p.specs);
      run(cx, a, *p.body[0]);
      release(cx, a, m);
      return;
    }
    default: break;
  }
  throw std::logic_error("occam2run: a waiting process run without a coroutine");
}

}  // namespace

sim::Task execute(Ctx& cx, Activation& a, const Process& p) {
  if (!p.waits) {
    at_statement(cx, p.pos, [&] { run(cx, a, p); });
    co_return;
  }
  if (cx.unwind_due(kUnwindEvery)) {
    co_await cx.proc.spend();
    co_await Unwind{cx.proc.where().kernel()};
  }
  t800::CodeOnce code(cx.ws, &p);  // as run()'s
  switch (p.kind) {
    case ProcessKind::Stop:
      cx.at(p.pos);
      at_statement(cx, p.pos, [] { throw t800::RunTimeError("STOP"); });
      co_return;
    case ProcessKind::Output: co_await output(cx, a, p); co_return;
    case ProcessKind::Input: co_await input(cx, a, p); co_return;
    case ProcessKind::CaseInput: co_await case_input(cx, a, p); co_return;
    case ProcessKind::TimerRead: {
      cx.at(p.pos);
      std::uint32_t t = 0;
      co_await occam::Timer::read(cx.proc, t);
      if (cx.timer_observer != nullptr && *cx.timer_observer) (*cx.timer_observer)(p.pos, cx.proc.now());
      Loc l;
      at_statement(cx, p.pos, [&] { l = locate(cx, a, *p.items[0].value); });
      write_word(l.data, Prim::Int, static_cast<std::int32_t>(t));
      co_return;
    }
    case ProcessKind::Delay: {
      cx.at(p.pos);
      Word t(0);
      at_statement(cx, p.pos, [&] {
        t = eval_word(cx, a, *p.values[0]);
        t800::detail::check(t);
        charge_time(cx, t);
      });
      co_await occam::Timer::wait_after(cx.proc, static_cast<std::uint32_t>(t.value()));
      co_return;
    }
    case ProcessKind::Par: co_await par(cx, a, p); co_return;
    case ProcessKind::Alt: co_await alt(cx, a, p); co_return;
    case ProcessKind::Seq:
      if (p.replicator) {
        cx.at(p.pos);
        Word base(0), count(0);
        at_statement(cx, p.pos, [&] {
          base = eval_word(cx, a, *p.replicator->base);
          count = eval_word(cx, a, *p.replicator->count);
        });
        const Decl& d = *p.replicator->index;
        std::unique_ptr<t800::SeqFor> loop;
        at_statement(cx, p.pos, [&] { loop = std::make_unique<t800::SeqFor>(cx.ws, base, count); });
        Cell& c = bind_index(a, d, loop->index().slot());
        for (; loop->more(); loop->next(), code.repeat()) {
          write_word(c.data, Prim::Int, loop->index().value());
          const Process& body = *p.body[0];
          if (body.waits) co_await execute(cx, a, body);
          else at_statement(cx, body.pos, [&] { run(cx, a, body); });
          if (cx.proc.pending() >= kSpendEvery) co_await cx.proc.spend();
        }
        co_return;
      }
      for (const auto& b : p.body) {
        if (b->waits) co_await execute(cx, a, *b);
        else at_statement(cx, b->pos, [&] { run(cx, a, *b); });
      }
      co_return;
    case ProcessKind::If: {
      // the conditions do not wait: find the choice, then run it
      const Process* chosen = nullptr;
      const Mark m = mark(cx, a);
      at_statement(cx, p.pos, [&] {
        chosen = choose_if(cx, a, p);
        if (chosen == nullptr) t800::no_condition_true();
      });
      co_await execute(cx, a, *chosen);
      release(cx, a, m);
      co_return;
    }
    case ProcessKind::While: {
      cx.at(p.pos);
      t800::While loop(cx.ws);
      for (;;) {
        bool go = false;
        at_statement(cx, p.pos, [&] { go = loop.test(eval_cond(cx, a, *p.values[0])); });
        if (!go) break;
        const Process& body = *p.body[0];
        if (body.waits) co_await execute(cx, a, body);
        else at_statement(cx, body.pos, [&] { run(cx, a, body); });
        code.repeat();
        if (cx.proc.pending() >= kSpendEvery) co_await cx.proc.spend();
      }
      co_return;
    }
    case ProcessKind::Case: {
      const Option* o = nullptr;
      at_statement(cx, p.pos, [&] { o = &choose_option(cx, a, p); });
      const Mark m = mark(cx, a);
      at_statement(cx, o->pos, [&] { declare_all(cx, a, o->specs); });
      co_await execute(cx, a, *o->process);
      release(cx, a, m);
      co_return;
    }
    case ProcessKind::Call: co_await call_proc(cx, a, p); co_return;
    case ProcessKind::Scoped: {
      const Mark m = mark(cx, a);
      at_statement(cx, p.pos, [&] { declare_all(cx, a, p.specs); });
      co_await execute(cx, a, *p.body[0]);
      release(cx, a, m);
      co_return;
    }
    default: break;
  }
  throw std::logic_error("occam2run: unexpected process");
}

}  // namespace t800emu::occam2run
