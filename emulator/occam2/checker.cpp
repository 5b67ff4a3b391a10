#include "emulator/occam2/checker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "emulator/occam2/predefined.hpp"
#include "emulator/occam2/usage.hpp"

namespace t800emu::occam2 {

namespace {

using types::Prim;
using types::Type;

constexpr std::int64_t kMaxElements = std::int64_t{1} << 31;  // more does not fit the T800's 4 GB

Type prim_type(Prim p) { return Type{p, {}, nullptr}; }
const Type kInt = prim_type(Prim::Int);
const Type kBool = prim_type(Prim::Bool);

bool is_scalar(const Type& t, bool (*pred)(Prim)) { return !t.is_array() && pred(t.prim); }
bool is_int(const Type& t) { return is_scalar(t, types::is_integer); }
bool is_real(const Type& t) { return is_scalar(t, types::is_real); }
bool is_numeric(const Type& t) { return is_int(t) || is_real(t); }
bool is_data_scalar(const Type& t) { return is_scalar(t, types::is_data); }

std::string describe(const Decl& d) {
  switch (d.kind) {
    case DeclKind::Proc: return "a PROC";
    case DeclKind::Function: case DeclKind::Predefined: return "a FUNCTION";
    case DeclKind::Protocol: return "a PROTOCOL";
    case DeclKind::Tag: return "a protocol tag";
    default: return types::to_string(d.type);
  }
}

// Wraps a value to `bits` bits, two's complement (PLUS, MINUS, TIMES; hex literals).
std::int64_t wrap(std::uint64_t v, int bits) {
  if (bits >= 64) return static_cast<std::int64_t>(v);
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
  v &= mask;
  if (v & (std::uint64_t{1} << (bits - 1))) return static_cast<std::int64_t>(v | ~mask);
  return static_cast<std::int64_t>(v);
}

class Checker {
 public:
  Checker(Program& program, const Diagnostics& diag) : program_(program), diag_(diag) {}

  void run() {
    program_.predefined = predefined_decls();
    for (const DeclPtr& d : program_.predefined) declare(*d);
    open();
    for (SpecPtr& s : program_.specs) spec(*s);
  }

 private:
  [[noreturn]] void fail(ErrorClass c, Position at, const std::string& message) const { diag_.error(c, at, message); }

  // ---------------------------------------------------------------------------- scopes
  void open() { marks_.push_back(scope_.size()); }
  void close() {
    scope_.resize(marks_.back());
    marks_.pop_back();
  }
  int depth() const { return static_cast<int>(marks_.size()); }
  void declare(Decl& d) {
    d.depth = depth();
    scope_.push_back(&d);
  }
  const Decl* find(const std::string& name) const {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if ((*it)->name == name) return *it;
    }
    return nullptr;
  }
  const Decl& lookup(const std::string& name, Position at, const char* what) const {
    const Decl* d = find(name);
    if (d == nullptr) fail(ErrorClass::Undeclared, at, fmt::format("{} is not declared, expected {}", name, what));
    return *d;
  }

  // ----------------------------------------------------------------------------- types
  std::int64_t constant_int(Expr& e, const char* what) {
    expr(e, &kInt);
    if (!is_int(e.type)) {
      fail(ErrorClass::Type, e.pos, fmt::format("{} is {}, expected an integer", what, types::to_string(e.type)));
    }
    if (!e.constant) fail(ErrorClass::Type, e.pos, fmt::format("{} is not a constant, expected a constant expression", what));
    return *e.constant;
  }

  Type resolve(const TypeSyntax& ts) {
    Type t;
    t.prim = ts.base;
    std::int64_t elements = 1;
    for (const ExprPtr& d : ts.dims) {
      if (!d) {
        t.dims.push_back(types::kOpen);
        continue;
      }
      const std::int64_t n = constant_int(*d, "the array size");
      if (n <= 0) fail(ErrorClass::Type, d->pos, fmt::format("array size {} is not positive, expected a size of 1 or more", n));
      if (n > kMaxElements / elements) {
        fail(ErrorClass::Type, d->pos, "array is larger than the T800's 4 GB address space, expected a smaller size");
      }
      elements *= n;
      t.dims.push_back(n);
    }
    if (ts.base == Prim::Chan) t.protocol = protocol(*ts.protocol);
    return t;
  }

  const types::Protocol* protocol(const ProtocolSyntax& ps) {
    if (!ps.name.empty()) {
      const Decl& d = lookup(ps.name, ps.pos, "a PROTOCOL");
      if (d.kind != DeclKind::Protocol) {
        fail(ErrorClass::Type, ps.pos, fmt::format("{} is {}, expected a PROTOCOL name or a type", ps.name, describe(d)));
      }
      return d.protocol;
    }
    auto p = std::make_unique<types::Protocol>();
    p->items = items(ps.items);
    program_.inline_protocols.push_back(std::move(p));
    return program_.inline_protocols.back().get();
  }

  std::vector<types::ProtocolItem> items(const std::vector<ProtocolItemSyntax>& syntax) {
    std::vector<types::ProtocolItem> out;
    for (const ProtocolItemSyntax& s : syntax) {
      types::ProtocolItem item;
      item.type = resolve(*s.type);
      if (!types::is_data(item.type.prim)) {
        fail(ErrorClass::Type, s.type->pos, fmt::format("{} in a protocol, expected a data type", types::to_string(item.type)));
      }
      if (s.counted_element) {
        if (!is_int(item.type)) {
          fail(ErrorClass::Type, s.type->pos,
               fmt::format("the count of a counted array is {}, expected an integer type", types::to_string(item.type)));
        }
        item.element = resolve(*s.counted_element);
        if (!types::is_data(item.element->prim)) {
          fail(ErrorClass::Type, s.counted_element->pos, "a counted array of channels or timers, expected a data type");
        }
      }
      out.push_back(item);
    }
    return out;
  }

  void need(const Expr& e, const Type& want, const std::string& context) const {
    if (!types::same(e.type, want)) {
      fail(ErrorClass::Type, e.pos,
           fmt::format("{} is {}, expected {} (occam has no implicit conversions)", context, types::to_string(e.type),
                       types::to_string(want)));
    }
  }

  // ---------------------------------------------------------------------- specifications
  void spec(Spec& s) {
    switch (s.kind) {
      case SpecKind::Declaration: {
        const Type t = resolve(*s.type);
        for (std::int64_t d : t.dims) {
          if (d == types::kOpen) {
            fail(ErrorClass::Type, s.type->pos, "an open array type '[]' in a declaration, expected a size such as [10]");
          }
        }
        std::set<std::string> seen;
        for (DeclPtr& d : s.names) {
          if (!seen.insert(d->name).second) {
            fail(ErrorClass::Syntax, d->pos, fmt::format("{} is declared twice in one declaration, expected distinct names", d->name));
          }
          d->type = t;
        }
        for (DeclPtr& d : s.names) declare(*d);
        return;
      }
      case SpecKind::Abbreviation: abbreviation(s); return;
      case SpecKind::Retypes: retypes(s); return;
      case SpecKind::Protocol: protocol_spec(s); return;
      case SpecKind::Proc: proc(s); return;
      case SpecKind::Function: function(s); return;
    }
  }

  void abbreviation(Spec& s) {
    Decl& d = *s.names.front();
    std::optional<Type> want;
    if (s.type) want = resolve(*s.type);
    expr(*s.value, want ? &*want : nullptr);
    if (want) need(*s.value, *want, fmt::format("the value abbreviated as {}", d.name));
    if (!s.is_val) {
      const Decl* root = element_root(*s.value);
      if (root == nullptr) {
        fail(ErrorClass::Usage, s.value->pos,
             fmt::format("{} IS needs a variable, channel or element to name, expected VAL for an expression", d.name));
      }
      d.is_val = root->is_val;
    } else if (!types::is_data(s.value->type.prim)) {
      fail(ErrorClass::Type, s.value->pos, fmt::format("VAL {} abbreviates a {}, expected a data value", d.name,
                                                       types::to_string(s.value->type)));
    } else {
      d.constant = s.value->constant;
    }
    d.type = s.value->type;
    if (want) {  // the declared type, with open dimensions taken from the value
      Type t = *want;
      for (std::size_t i = 0; i < t.dims.size() && i < s.value->type.dims.size(); ++i) {
        if (t.dims[i] == types::kOpen) t.dims[i] = s.value->type.dims[i];
      }
      d.type = t;
    }
    d.kind = s.is_val ? DeclKind::ValAbbreviation : DeclKind::Abbreviation;
    declare(d);
  }

  static std::optional<std::int64_t> byte_size(const Type& t) {
    std::int64_t n = types::bits(t.prim) / 8;
    for (std::int64_t d : t.dims) {
      if (d == types::kOpen) return std::nullopt;
      n *= d;
    }
    return n;
  }

  void retypes(Spec& s) {
    Decl& d = *s.names.front();
    const Type t = resolve(*s.type);
    expr(*s.value, nullptr);
    if (!types::is_data(t.prim) || !types::is_data(s.value->type.prim)) {
      fail(ErrorClass::Unsupported, s.pos, "RETYPES of channels or timers is not supported, expected data types");
    }
    const auto a = byte_size(t);
    const auto b = byte_size(s.value->type);
    if (a && b && *a != *b) {
      fail(ErrorClass::Type, s.value->pos,
           fmt::format("RETYPES changes the size: {} is {} bytes, {} is {}, expected the same number of bytes",
                       types::to_string(t), *a, types::to_string(s.value->type), *b));
    }
    if (!s.is_val && element_root(*s.value) == nullptr) {
      fail(ErrorClass::Usage, s.value->pos, "RETYPES needs a variable to retype, expected VAL for an expression");
    }
    d.type = t;
    d.is_val = s.is_val || element_root(*s.value) == nullptr || element_root(*s.value)->is_val;
    declare(d);
  }

  void protocol_spec(Spec& s) {
    Decl& d = *s.names.front();
    s.protocol = std::make_unique<types::Protocol>();
    s.protocol->name = d.name;
    s.protocol->tagged = s.tagged;
    if (!s.tagged) {
      s.protocol->items = items(s.protocol_items);
    } else {
      std::set<std::string> seen;
      for (const TagSyntax& tag : s.tags) {
        if (!seen.insert(tag.name).second) {
          fail(ErrorClass::Syntax, tag.pos, fmt::format("tag {} appears twice in PROTOCOL {}, expected distinct tags", tag.name, d.name));
        }
        s.protocol->tags.push_back(types::Tag{tag.name, items(tag.items)});
      }
    }
    d.protocol = s.protocol.get();
    declare(d);
    for (std::size_t i = 0; i < s.tags.size(); ++i) {
      auto tag = std::make_unique<Decl>();
      tag->kind = DeclKind::Tag;
      tag->name = s.tags[i].name;
      tag->pos = s.tags[i].pos;
      tag->spec = &s;
      tag->index = static_cast<int>(i);
      tag->protocol = s.protocol.get();
      tag->is_val = true;
      s.tag_decls.push_back(std::move(tag));
    }
    for (DeclPtr& tag : s.tag_decls) declare(*tag);
  }

  Signature formals(std::vector<Formal>& formals) {
    Signature sig;
    std::set<std::string> seen;
    for (Formal& f : formals) {
      if (!seen.insert(f.decl->name).second) {
        fail(ErrorClass::Syntax, f.decl->pos, fmt::format("parameter {} appears twice, expected distinct names", f.decl->name));
      }
      f.decl->type = resolve(*f.type);
      if (f.is_val && !types::is_data(f.decl->type.prim)) {
        fail(ErrorClass::Type, f.pos, "a VAL parameter of a channel or timer, expected a data type after VAL");
      }
      sig.params.push_back(f.decl->type);
      sig.params_val.push_back(f.is_val);
    }
    return sig;
  }

  void proc(Spec& s) {
    Decl& d = *s.names.front();
    open();
    d.signature = formals(s.formals);
    for (Formal& f : s.formals) declare(*f.decl);
    const int inner = depth();
    process(*s.body);
    // What the PROC does with its parameters and free names, for the usage check of its calls.
    std::vector<Use> uses;
    collect(*s.body, uses);
    ProcUsage pu;
    pu.formals.assign(s.formals.size(), 0);
    for (const Use& u : uses) {
      if (u.decl->kind == DeclKind::Formal && u.decl->depth == inner) {
        pu.formals[static_cast<std::size_t>(u.decl->index)] |= u.flags;
      } else if (u.decl->depth < inner) {
        pu.free.push_back(u);
      }
    }
    close();
    program_.formal_use[&d] = pu.formals;
    proc_usage_[&d] = std::move(pu);
    declare(d);
  }

  void function(Spec& s) {
    Decl& d = *s.names.front();
    open();
    d.signature = formals(s.formals);
    for (Formal& f : s.formals) {
      if (!f.is_val) {
        fail(ErrorClass::Usage, f.pos, fmt::format("FUNCTION parameter {} is not VAL, expected VAL (a FUNCTION has no side effects)",
                                                   f.decl->name));
      }
      declare(*f.decl);
    }
    const int inner = depth();
    for (const TypeSyntaxPtr& r : s.results) {
      d.signature.results.push_back(resolve(*r));
      if (d.signature.results.back().is_array() && d.signature.results.back().dims.front() == types::kOpen) {
        fail(ErrorClass::Type, r->pos, "a FUNCTION result of open array type, expected a size such as [10]");
      }
      if (!types::is_data(d.signature.results.back().prim)) {
        fail(ErrorClass::Type, r->pos, "a FUNCTION returns a channel or timer, expected a data type");
      }
    }
    open();
    for (SpecPtr& vs : s.valof_specs) spec(*vs);
    if (s.body) {
      process(*s.body);
      std::vector<Use> uses;
      collect(*s.body, uses);
      for (const Use& u : uses) {
        if (u.flags & (kInput | kOutput)) {
          fail(ErrorClass::Usage, u.pos, "channel or timer input or output in a FUNCTION, expected no communication (a FUNCTION has no side effects)");
        }
        if ((u.flags & kWrite) && u.decl->depth < inner) {
          fail(ErrorClass::Usage, u.pos,
               fmt::format("a FUNCTION assigns to {}, declared outside it, expected assignments to its own variables only",
                           u.decl->name));
        }
      }
    }
    if (s.result_values.size() != d.signature.results.size()) {
      fail(ErrorClass::Type, s.result_values.empty() ? s.pos : s.result_values.front()->pos,
           fmt::format("FUNCTION {} gives {} result(s), expected {}", d.name, s.result_values.size(), d.signature.results.size()));
    }
    for (std::size_t i = 0; i < s.result_values.size(); ++i) {
      expr(*s.result_values[i], &d.signature.results[i]);
      need(*s.result_values[i], d.signature.results[i], fmt::format("result {} of {}", i + 1, d.name));
    }
    close();
    close();
    d.type = d.signature.results.front();
    declare(d);
  }

  // --------------------------------------------------------------------------- processes
  void specs_then(std::vector<SpecPtr>& specs) {
    for (SpecPtr& s : specs) spec(*s);
  }

  void process(Process& p) {
    switch (p.kind) {
      case ProcessKind::Skip: case ProcessKind::Stop: return;
      case ProcessKind::Assign: assign(p); return;
      case ProcessKind::Output: output(p); return;
      case ProcessKind::Input: case ProcessKind::TimerRead: input(p); return;
      case ProcessKind::Delay: delay(p); return;
      case ProcessKind::CaseInput: case_input(p); return;
      case ProcessKind::Seq: case ProcessKind::Par: case ProcessKind::If: case ProcessKind::Alt: construct(p); return;
      case ProcessKind::While:
        expr(*p.values[0], &kBool);
        need(*p.values[0], kBool, "the WHILE condition");
        process(*p.body[0]);
        return;
      case ProcessKind::Case: case_process(p); return;
      case ProcessKind::Call: call(p); return;
      case ProcessKind::Scoped:
        open();
        specs_then(p.specs);
        process(*p.body[0]);
        close();
        return;
    }
  }

  // The variable (or channel, timer) an element expression names: x, a[i], [a FROM i FOR n].
  static const Decl* element_root(const Expr& e) {
    switch (e.kind) {
      case ExprKind::Name:
        if (e.decl == nullptr) return nullptr;
        switch (e.decl->kind) {
          case DeclKind::Variable: case DeclKind::Channel: case DeclKind::Timer: case DeclKind::Abbreviation:
          case DeclKind::Formal: case DeclKind::Retypes: return e.decl;
          case DeclKind::ValAbbreviation: case DeclKind::Replicator: return e.decl;
          default: return nullptr;
        }
      case ExprKind::Subscript: case ExprKind::Slice: return element_root(*e.operands[0]);
      default: return nullptr;
    }
  }

  void assignable(const Expr& e, const char* what) const {
    const Decl* root = element_root(e);
    if (root == nullptr) {
      fail(ErrorClass::Usage, e.pos, fmt::format("{} is not a variable, expected a variable or an element of an array", what));
    }
    if (root->is_val) {
      fail(ErrorClass::Usage, e.pos,
           fmt::format("{} is {}, expected a variable that may be assigned",
                       root->name, root->kind == DeclKind::Replicator ? "a replicator index (a constant)" : "a VAL (read only)"));
    }
    if (!types::is_data(e.type.prim)) {
      fail(ErrorClass::Type, e.pos, fmt::format("{} is {}, expected a data variable", root->name, types::to_string(e.type)));
    }
  }

  void assign(Process& p) {
    for (ExprPtr& t : p.targets) {
      expr(*t, nullptr);
      assignable(*t, "the left of ':='");
    }
    if (p.values.size() == 1 && p.values[0]->kind == ExprKind::Call && p.targets.size() > 1) {
      Expr& call = *p.values[0];
      expr(call, nullptr, true);
      if (call.results.size() != p.targets.size()) {
        fail(ErrorClass::Type, call.pos, fmt::format("{} gives {} result(s) for {} variables, expected {}", call.text,
                                                     call.results.size(), p.targets.size(), p.targets.size()));
      }
      for (std::size_t i = 0; i < p.targets.size(); ++i) {
        if (!types::same(call.results[i], p.targets[i]->type)) {
          fail(ErrorClass::Type, p.targets[i]->pos,
               fmt::format("result {} of {} is {}, expected {} for this variable (occam has no implicit conversions)", i + 1,
                           call.text, types::to_string(call.results[i]), types::to_string(p.targets[i]->type)));
        }
      }
      return;
    }
    if (p.values.size() != p.targets.size()) {
      fail(ErrorClass::Type, p.values.front()->pos,
           fmt::format("{} value(s) for {} variable(s), expected {}", p.values.size(), p.targets.size(), p.targets.size()));
    }
    for (std::size_t i = 0; i < p.targets.size(); ++i) {
      expr(*p.values[i], &p.targets[i]->type);
      need(*p.values[i], p.targets[i]->type, "the value assigned");
    }
  }

  const types::Protocol& channel(Expr& c, const char* op) {
    expr(c, nullptr);
    if (c.type.prim != Prim::Chan || c.type.is_array()) {
      fail(ErrorClass::Type, c.pos,
           fmt::format("'{}' on {}, expected a channel{}", op, types::to_string(c.type),
                       c.type.prim == Prim::Chan ? " (subscript the array of channels)" : ""));
    }
    return *c.type.protocol;
  }

  // The items of `!` or `?` against the sequence a protocol (or one of its tags) expects.
  void items(std::vector<IoItem>& items, std::size_t first, const std::vector<types::ProtocolItem>& want, bool input,
             Position at, const std::string& proto) {
    const std::size_t n = items.size() - first;
    if (n != want.size()) {
      fail(ErrorClass::Type, n == 0 ? at : items[first].value->pos,
           fmt::format("{} item(s) {} channel of protocol {}, expected {}", n, input ? "input from a" : "output to a", proto,
                       want.size()));
    }
    for (std::size_t i = 0; i < n; ++i) {
      IoItem& item = items[first + i];
      const types::ProtocolItem& w = want[i];
      expr(*item.value, &w.type);
      if (input) assignable(*item.value, "an input item");
      need(*item.value, w.type, fmt::format("item {} of protocol {}", i + 1, proto));
      if (w.element.has_value() != (item.array != nullptr)) {
        fail(ErrorClass::Type, item.value->pos,
             w.element ? fmt::format("item {} of protocol {} is a counted array, expected 'count :: array'", i + 1, proto)
                       : fmt::format("item {} of protocol {} is not a counted array, expected a single value", i + 1, proto));
      }
      if (item.array) {
        expr(*item.array, nullptr);
        if (input) assignable(*item.array, "an input item");
        Type want_array = *w.element;
        if (!item.array->type.is_array() || !types::same(item.array->type, want_array)) {
          fail(ErrorClass::Type, item.array->pos,
               fmt::format("the counted array is {}, expected {}", types::to_string(item.array->type), types::to_string(want_array)));
        }
      }
    }
  }

  static std::string protocol_name(const types::Protocol& p) {
    if (!p.name.empty()) return p.name;
    Type t{Prim::Chan, {}, &p};
    return types::to_string(t).substr(8);
  }

  void output(Process& p) {
    const types::Protocol& proto = channel(*p.channel, "!");
    if (proto.tagged) {
      Expr& tag = *p.items[0].value;
      const types::Tag* found = nullptr;
      if (tag.kind == ExprKind::Name && p.items[0].array == nullptr) {
        for (std::size_t i = 0; i < proto.tags.size(); ++i) {
          if (proto.tags[i].name == tag.text) {
            found = &proto.tags[i];
            p.tag_index = static_cast<int>(i);
          }
        }
      }
      if (found == nullptr) {
        fail(ErrorClass::Type, tag.pos, fmt::format("the first item output to a channel of protocol {} is not one of its tags, expected a tag such as {}",
                                                    proto.name, proto.tags.front().name));
      }
      tag.decl = find(tag.text);
      items(p.items, 1, found->items, false, p.pos, proto.name + " tag " + found->name);
      return;
    }
    items(p.items, 0, proto.items, false, p.pos, protocol_name(proto));
  }

  void input(Process& p) {
    expr(*p.channel, nullptr);
    if (p.channel->type.prim == Prim::Timer && !p.channel->type.is_array()) {
      p.kind = ProcessKind::TimerRead;
      if (p.items.size() != 1 || p.items[0].array) {
        fail(ErrorClass::Type, p.items[0].value->pos, "a timer input takes one INT variable, expected 'tim ? t'");
      }
      expr(*p.items[0].value, &kInt);
      assignable(*p.items[0].value, "the timer input's target");
      need(*p.items[0].value, kInt, "the time read from a timer");
      return;
    }
    const types::Protocol& proto = channel(*p.channel, "?");
    if (proto.tagged) {
      fail(ErrorClass::Type, p.pos, fmt::format("a plain input from a channel of tagged protocol {}, expected 'c ? CASE'", proto.name));
    }
    items(p.items, 0, proto.items, true, p.pos, protocol_name(proto));
  }

  void delay(Process& p) {
    expr(*p.channel, nullptr);
    if (p.channel->type.prim != Prim::Timer || p.channel->type.is_array()) {
      fail(ErrorClass::Type, p.channel->pos, fmt::format("'? AFTER' on {}, expected a TIMER", types::to_string(p.channel->type)));
    }
    expr(*p.values[0], &kInt);
    need(*p.values[0], kInt, "the time after AFTER");
  }

  void case_input(Process& p) {
    const types::Protocol& proto = channel(*p.channel, "? CASE");
    if (!proto.tagged) {
      fail(ErrorClass::Type, p.channel->pos,
           fmt::format("'? CASE' on a channel of protocol {}, expected a channel of a tagged (CASE) protocol", protocol_name(proto)));
    }
    std::set<int> seen;
    for (Variant& v : p.variants) {
      for (std::size_t i = 0; i < proto.tags.size(); ++i) {
        if (proto.tags[i].name == v.tag) v.tag_index = static_cast<int>(i);
      }
      if (v.tag_index < 0) {
        fail(ErrorClass::Type, v.pos, fmt::format("{} is not a tag of protocol {}, expected one of its tags", v.tag, proto.name));
      }
      if (!seen.insert(v.tag_index).second) {
        fail(ErrorClass::Type, v.pos, fmt::format("tag {} has two variants, expected one", v.tag));
      }
      open();
      specs_then(v.specs);
      items(v.items, 0, proto.tags[static_cast<std::size_t>(v.tag_index)].items, true, v.pos, proto.name + " tag " + v.tag);
      process(*v.process);
      close();
    }
  }

  void construct(Process& p) {
    open();
    if (p.replicator) {
      Replicator& r = *p.replicator;
      expr(*r.base, &kInt);
      need(*r.base, kInt, "the replicator's base");
      expr(*r.count, &kInt);
      need(*r.count, kInt, "the replicator's count");
      if (r.count->constant && *r.count->constant < 0) {
        fail(ErrorClass::Type, r.count->pos, fmt::format("replicator count {} is negative, expected 0 or more", *r.count->constant));
      }
      if (p.kind == ProcessKind::Par && !r.count->constant) {
        fail(ErrorClass::Usage, r.count->pos, "a replicated PAR's count is not a constant, expected a constant count");
      }
      r.index->type = kInt;
      constexpr std::int64_t kLimit = std::int64_t{1} << 40;  // keeps the range arithmetic exact
      if (r.base->constant && r.count->constant && *r.count->constant > 0 && std::abs(*r.base->constant) < kLimit &&
          *r.count->constant < kLimit) {
        replicator_range_[r.index.get()] = {*r.base->constant, *r.base->constant + *r.count->constant - 1};
      }
      open();
      declare(*r.index);
    }
    switch (p.kind) {
      case ProcessKind::Seq: case ProcessKind::Par:
        for (ProcessPtr& c : p.body) process(*c);
        break;
      case ProcessKind::If:
        for (Choice& c : p.choices) {
          open();
          specs_then(c.specs);
          if (c.condition) {
            expr(*c.condition, &kBool);
            need(*c.condition, kBool, "the IF condition");
          }
          process(*c.process);
          close();
        }
        break;
      case ProcessKind::Alt:
        for (Alternative& a : p.alternatives) alternative(a);
        break;
      default: break;
    }
    if (p.kind == ProcessKind::Par) par_usage(p);
    if (p.replicator) close();
    close();
  }

  void alternative(Alternative& a) {
    open();
    specs_then(a.specs);
    if (a.precondition) {
      expr(*a.precondition, &kBool);
      need(*a.precondition, kBool, "the guard's precondition");
    }
    if (a.guard) {
      Process& g = *a.guard;
      if (g.kind == ProcessKind::Input) {
        expr(*g.channel, nullptr);
        if (g.channel->type.prim == Prim::Timer) {
          fail(ErrorClass::Type, g.pos, "a timer read as an ALT guard, expected a timeout 'tim ? AFTER t' or a channel input");
        }
      }
      process(g);
    }
    if (a.process) process(*a.process);
    close();
  }

  void case_process(Process& p) {
    Expr& sel = *p.values[0];
    expr(sel, nullptr);
    if (!is_int(sel.type) && !types::same(sel.type, kBool)) {
      fail(ErrorClass::Type, sel.pos, fmt::format("CASE selector is {}, expected an integer, BYTE or BOOL", types::to_string(sel.type)));
    }
    std::map<std::int64_t, int> seen;
    bool has_else = false;
    for (Option& o : p.options) {
      open();
      specs_then(o.specs);
      if (o.is_else) {
        if (has_else) fail(ErrorClass::Syntax, o.pos, "a second ELSE in a CASE, expected one at most");
        has_else = true;
      }
      for (ExprPtr& l : o.labels) {
        expr(*l, &sel.type);
        need(*l, sel.type, "the CASE label");
        if (!l->constant) fail(ErrorClass::Type, l->pos, "the CASE label is not a constant, expected a constant expression");
        const auto [it, fresh] = seen.emplace(*l->constant, l->pos.line);
        if (!fresh) {
          fail(ErrorClass::Type, l->pos, fmt::format("CASE label {} appears twice (also at line {}), expected distinct labels",
                                                     *l->constant, it->second));
        }
        o.values.push_back(*l->constant);
      }
      process(*o.process);
      close();
    }
  }

  void call(Process& p) {
    const Decl& d = lookup(p.name, p.pos, "a PROC");
    if (d.kind != DeclKind::Proc) {
      fail(ErrorClass::Type, p.pos, fmt::format("{} is {}, expected a PROC to call", p.name, describe(d)));
    }
    p.callee = &d;
    arguments(p.values, d, p.pos);
  }

  void arguments(std::vector<ExprPtr>& args, const Decl& d, Position at) {
    const Signature& sig = d.signature;
    if (args.size() != sig.params.size()) {
      fail(ErrorClass::Type, at, fmt::format("{} takes {} argument(s), got {}, expected {}", d.name, sig.params.size(), args.size(),
                                             sig.params.size()));
    }
    for (std::size_t i = 0; i < args.size(); ++i) {
      expr(*args[i], &sig.params[i]);
      if (!types::same(args[i]->type, sig.params[i])) {
        fail(ErrorClass::Type, args[i]->pos,
             fmt::format("argument {} of {} is {}, expected {} (occam has no implicit conversions)", i + 1, d.name,
                         types::to_string(args[i]->type), types::to_string(sig.params[i])));
      }
      if (!sig.params_val[i]) {
        const Decl* root = element_root(*args[i]);
        if (root == nullptr) {
          fail(ErrorClass::Usage, args[i]->pos,
               fmt::format("argument {} of {} is an expression, expected a variable or channel (the parameter is not VAL)", i + 1,
                           d.name));
        }
        if (root->is_val && types::is_data(args[i]->type.prim)) {
          fail(ErrorClass::Usage, args[i]->pos,
               fmt::format("argument {} of {} is {}, a VAL, expected a variable (the parameter is not VAL)", i + 1, d.name,
                           root->name));
        }
      }
    }
  }

  // --------------------------------------------------------------------------- expressions
  static bool untyped_literal(const Expr& e) {
    return e.kind == ExprKind::Literal && !e.target && e.literal != LiteralKind::Bool;
  }

  void literal(Expr& e, const Type* expected) {
    if (e.literal == LiteralKind::Bool) {
      e.type = kBool;
      e.constant = static_cast<std::int64_t>(e.value);
      return;
    }
    Type t;
    if (e.target) {
      t = resolve(*e.target);
    } else if (e.literal == LiteralKind::Real) {
      if (expected == nullptr || !is_real(*expected)) {
        fail(ErrorClass::Type, e.pos, fmt::format("real literal {} has no type here, expected a typed literal such as {}(REAL32)", e.text, e.text));
      }
      t = *expected;
    } else if (expected != nullptr && is_int(*expected)) {
      t = *expected;  // an integer literal takes the type its context wants (occam 2.1)
    } else {
      t = prim_type(e.literal == LiteralKind::Byte ? Prim::Byte : Prim::Int);
    }
    e.type = t;
    if (e.literal == LiteralKind::Real) {
      if (!is_real(t)) fail(ErrorClass::Type, e.pos, fmt::format("{} is a real literal, expected {} to be REAL32 or REAL64", e.text, types::to_string(t)));
      return;
    }
    if (!is_int(t)) {
      fail(ErrorClass::Type, e.pos, fmt::format("{} is an integer literal, expected a type such as INT, not {}", e.text, types::to_string(t)));
    }
    const int bits = types::bits(t.prim);
    if (e.text[0] == '#') {  // a bit pattern: #FFFFFFFF is -1 as an INT
      if (bits < 64 && e.value >> bits != 0) {
        fail(ErrorClass::Type, e.pos, fmt::format("{} has more than {} bits, expected a {} literal", e.text, bits, types::to_string(t)));
      }
      e.constant = t.prim == Prim::Byte ? static_cast<std::int64_t>(e.value) : wrap(e.value, bits);
      return;
    }
    if (e.value > static_cast<std::uint64_t>(types::max_value(t.prim))) {
      fail(ErrorClass::Type, e.pos, fmt::format("{} is out of range for {}, expected {} .. {}", e.text, types::to_string(t),
                                                types::min_value(t.prim), types::max_value(t.prim)));
    }
    e.constant = static_cast<std::int64_t>(e.value);
  }

  std::int64_t in_range(std::int64_t v, const Type& t, Position at) const {
    if (v < types::min_value(t.prim) || v > types::max_value(t.prim)) {
      fail(ErrorClass::Type, at, fmt::format("constant {} overflows {}, expected {} .. {}", v, types::to_string(t),
                                             types::min_value(t.prim), types::max_value(t.prim)));
    }
    return v;
  }

  void expr(Expr& e, const Type* expected, bool allow_multi = false) {
    switch (e.kind) {
      case ExprKind::Literal: literal(e, expected); return;
      case ExprKind::String: e.type = Type{Prim::Byte, {static_cast<std::int64_t>(e.text.size())}, nullptr};
        if (e.text.empty()) fail(ErrorClass::Type, e.pos, "an empty string, expected at least one character");
        return;
      case ExprKind::Table: {
        Type el_want;
        const bool has_want = expected != nullptr && expected->is_array();
        if (has_want) el_want = expected->element();
        for (ExprPtr& x : e.operands) {
          expr(*x, has_want ? &el_want : (x == e.operands.front() ? nullptr : &e.operands.front()->type));
          if (!types::is_data(x->type.prim)) fail(ErrorClass::Type, x->pos, "a table of channels or timers, expected data values");
          if (x != e.operands.front()) need(*x, e.operands.front()->type, "the table element");
        }
        e.type = e.operands.front()->type;
        e.type.dims.insert(e.type.dims.begin(), static_cast<std::int64_t>(e.operands.size()));
        return;
      }
      case ExprKind::Name: {
        const Decl& d = lookup(e.text, e.pos, "a variable, channel or constant declared before its use");
        if (d.kind == DeclKind::Proc || d.kind == DeclKind::Function || d.kind == DeclKind::Predefined ||
            d.kind == DeclKind::Protocol || d.kind == DeclKind::Tag) {
          fail(ErrorClass::Type, e.pos, fmt::format("{} is {}, expected a variable, channel or constant", e.text, describe(d)));
        }
        e.decl = &d;
        e.type = d.type;
        e.constant = d.constant;
        return;
      }
      case ExprKind::Subscript: {
        Expr& base = *e.operands[0];
        Expr& index = *e.operands[1];
        expr(base, nullptr);
        if (!base.type.is_array()) {
          fail(ErrorClass::Type, e.pos, fmt::format("subscript of {}, expected an array", types::to_string(base.type)));
        }
        expr(index, &kInt);
        need(index, kInt, "the subscript");
        const std::int64_t n = base.type.dims.front();
        if (index.constant && n != types::kOpen && (*index.constant < 0 || *index.constant >= n)) {
          fail(ErrorClass::Type, index.pos, fmt::format("subscript {} is out of range for {}, expected 0 .. {}", *index.constant,
                                                        types::to_string(base.type), n - 1));
        }
        e.type = base.type.element();
        if (base.kind == ExprKind::Table || base.kind == ExprKind::String) {
          if (index.constant && base.kind == ExprKind::String) {
            e.constant = static_cast<unsigned char>(base.text[static_cast<std::size_t>(*index.constant)]);
          }
        }
        return;
      }
      case ExprKind::Slice: {
        Expr& base = *e.operands[0];
        expr(base, nullptr);
        if (!base.type.is_array()) {
          fail(ErrorClass::Type, e.pos, fmt::format("a slice of {}, expected an array", types::to_string(base.type)));
        }
        const std::int64_t n = base.type.dims.front();
        std::optional<std::int64_t> from = 0, count;
        if (e.operands[1]) {
          expr(*e.operands[1], &kInt);
          need(*e.operands[1], kInt, "the slice's FROM");
          from = e.operands[1]->constant;
        }
        if (e.operands[2]) {
          expr(*e.operands[2], &kInt);
          need(*e.operands[2], kInt, "the slice's FOR");
          count = e.operands[2]->constant;
        } else if (from && n != types::kOpen) {
          count = n - *from;
        }
        if (from && count && (*from < 0 || *count < 0 || (n != types::kOpen && *from + *count > n))) {
          fail(ErrorClass::Type, e.pos, fmt::format("slice FROM {} FOR {} is outside {}, expected it within 0 .. {}", *from, *count,
                                                    types::to_string(base.type), n == types::kOpen ? 0 : n - 1));
        }
        e.type = base.type;
        e.type.dims.front() = count ? *count : types::kOpen;
        return;
      }
      case ExprKind::Monadic: monadic(e, expected); return;
      case ExprKind::Dyadic: dyadic(e, expected); return;
      case ExprKind::Conversion: conversion(e); return;
      case ExprKind::MostPos: case ExprKind::MostNeg: {
        e.type = resolve(*e.target);
        if (!is_int(e.type)) {
          fail(ErrorClass::Type, e.pos, fmt::format("{} of {}, expected an integer type",
                                                    e.kind == ExprKind::MostPos ? "MOSTPOS" : "MOSTNEG", types::to_string(e.type)));
        }
        e.constant = e.kind == ExprKind::MostPos ? types::max_value(e.type.prim) : types::min_value(e.type.prim);
        return;
      }
      case ExprKind::Size: {
        Expr& x = *e.operands[0];
        expr(x, nullptr);
        if (!x.type.is_array()) fail(ErrorClass::Type, e.pos, fmt::format("SIZE of {}, expected an array", types::to_string(x.type)));
        e.type = kInt;
        if (x.type.dims.front() != types::kOpen) e.constant = x.type.dims.front();
        return;
      }
      case ExprKind::Call: {
        const Decl& d = lookup(e.text, e.pos, "a FUNCTION");
        if (d.kind != DeclKind::Function && d.kind != DeclKind::Predefined) {
          fail(ErrorClass::Type, e.pos, fmt::format("{} is {}, expected a FUNCTION", e.text, describe(d)));
        }
        e.decl = &d;
        arguments(e.operands, d, e.pos);
        e.results = d.signature.results;
        e.type = e.results.front();
        if (e.results.size() > 1 && !allow_multi) {
          fail(ErrorClass::Type, e.pos, fmt::format("{} gives {} results, expected a single value here (assign them: a, b := {}(...))",
                                                    e.text, e.results.size(), e.text));
        }
        return;
      }
    }
  }

  void monadic(Expr& e, const Type* expected) {
    Expr& x = *e.operands[0];
    switch (e.op) {
      case Op::Not:
        expr(x, &kBool);
        need(x, kBool, "the operand of NOT");
        e.type = kBool;
        if (x.constant) e.constant = *x.constant == 0 ? 1 : 0;
        return;
      case Op::Neg:
        expr(x, expected);
        if (!is_numeric(x.type)) fail(ErrorClass::Type, e.pos, fmt::format("'-' on {}, expected an integer or real", types::to_string(x.type)));
        e.type = x.type;
        if (x.constant) {
          if (*x.constant == INT64_MIN) fail(ErrorClass::Type, e.pos, "constant overflow in '-'");
          e.constant = in_range(-*x.constant, e.type, e.pos);
        }
        return;
      default:  // MINUS, ~
        expr(x, expected);
        if (!is_int(x.type)) {
          fail(ErrorClass::Type, e.pos, fmt::format("'{}' on {}, expected an integer", to_string(e.op), types::to_string(x.type)));
        }
        e.type = x.type;
        if (x.constant) {
          const auto v = static_cast<std::uint64_t>(*x.constant);
          e.constant = wrap(e.op == Op::ModNeg ? ~v + 1 : ~v, types::bits(e.type.prim));
          if (e.type.prim == Prim::Byte) e.constant = static_cast<std::int64_t>((e.op == Op::ModNeg ? ~v + 1 : ~v) & 0xFF);
        }
        return;
    }
  }

  void dyadic(Expr& e, const Type* expected) {
    Expr& l = *e.operands[0];
    Expr& r = *e.operands[1];
    const bool comparison = e.op == Op::Eq || e.op == Op::Ne || e.op == Op::Lt || e.op == Op::Gt || e.op == Op::Le ||
                            e.op == Op::Ge || e.op == Op::After;
    const std::string op = fmt::format("'{}'", to_string(e.op));
    if (e.op == Op::Shl || e.op == Op::Shr) {
      expr(l, expected);
      if (!is_int(l.type)) fail(ErrorClass::Type, e.pos, fmt::format("{} shifts {}, expected an integer", op, types::to_string(l.type)));
      expr(r, &kInt);
      need(r, kInt, fmt::format("the shift count of {}", op));
      e.type = l.type;
      if (l.constant && r.constant) {
        const std::int64_t n = *r.constant;
        const int bits = types::bits(e.type.prim);
        const auto v = static_cast<std::uint64_t>(*l.constant) & (bits >= 64 ? ~0ULL : (1ULL << bits) - 1);
        std::uint64_t out = 0;
        if (n >= 0 && n < bits) out = e.op == Op::Shl ? v << n : v >> n;
        e.constant = e.type.prim == Prim::Byte ? static_cast<std::int64_t>(out & 0xFF) : wrap(out, bits);
      }
      return;
    }
    const Type* want = comparison ? nullptr : (e.op == Op::And || e.op == Op::Or) ? &kBool : expected;
    if (untyped_literal(l) && !untyped_literal(r)) {
      expr(r, want);
      expr(l, &r.type);
    } else {
      expr(l, want);
      expr(r, &l.type);
    }
    if (!types::same(l.type, r.type)) {
      fail(ErrorClass::Type, e.pos,
           fmt::format("the operands of {} are {} and {}, expected the same type (occam has no implicit conversions)", op,
                       types::to_string(l.type), types::to_string(r.type)));
    }
    const Type& t = l.type;
    if (t.is_array() || !types::is_data(t.prim)) {
      fail(ErrorClass::Type, e.pos, fmt::format("{} on {}, expected a value of a primitive type", op, types::to_string(t)));
    }
    bool ok = false;
    const char* needs = "";
    switch (e.op) {
      case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Rem: ok = is_numeric(t); needs = "an integer or real"; break;
      case Op::Plus: case Op::Minus: case Op::Times: case Op::BitAnd: case Op::BitOr: case Op::Xor: case Op::After:
        ok = is_int(t); needs = "an integer"; break;
      case Op::And: case Op::Or: ok = t.prim == Prim::Bool; needs = "BOOL"; break;
      case Op::Eq: case Op::Ne: ok = true; break;
      case Op::Lt: case Op::Gt: case Op::Le: case Op::Ge: ok = is_numeric(t); needs = "an integer, BYTE or real"; break;
      default: break;
    }
    if (!ok) fail(ErrorClass::Type, e.pos, fmt::format("{} on {}, expected {}", op, types::to_string(t), needs));
    e.type = comparison ? kBool : t;
    if (l.constant && r.constant && !is_real(t)) fold(e, *l.constant, *r.constant, t);
  }

  void fold(Expr& e, std::int64_t a, std::int64_t b, const Type& t) {
    const int bits = types::bits(t.prim);
    const auto ua = static_cast<std::uint64_t>(a);
    const auto ub = static_cast<std::uint64_t>(b);
    const auto modulo = [&](std::uint64_t v) {
      return t.prim == Prim::Byte ? static_cast<std::int64_t>(v & 0xFF) : wrap(v, bits);
    };
    std::int64_t v = 0;
    switch (e.op) {
      case Op::Add:
        if (__builtin_add_overflow(a, b, &v)) fail(ErrorClass::Type, e.pos, "constant overflow in '+'");
        e.constant = in_range(v, t, e.pos);
        return;
      case Op::Sub:
        if (__builtin_sub_overflow(a, b, &v)) fail(ErrorClass::Type, e.pos, "constant overflow in '-'");
        e.constant = in_range(v, t, e.pos);
        return;
      case Op::Mul:
        if (__builtin_mul_overflow(a, b, &v)) fail(ErrorClass::Type, e.pos, "constant overflow in '*'");
        e.constant = in_range(v, t, e.pos);
        return;
      case Op::Div: case Op::Rem:
        if (b == 0) fail(ErrorClass::Type, e.pos, "constant division by zero, expected a non-zero divisor");
        if (a == INT64_MIN && b == -1) fail(ErrorClass::Type, e.pos, "constant overflow in division");
        e.constant = in_range(e.op == Op::Div ? a / b : a % b, t, e.pos);
        return;
      case Op::Plus: e.constant = modulo(ua + ub); return;
      case Op::Minus: e.constant = modulo(ua - ub); return;
      case Op::Times: e.constant = modulo(ua * ub); return;
      case Op::BitAnd: e.constant = modulo(ua & ub); return;
      case Op::BitOr: e.constant = modulo(ua | ub); return;
      case Op::Xor: e.constant = modulo(ua ^ ub); return;
      case Op::And: e.constant = (a != 0 && b != 0) ? 1 : 0; return;
      case Op::Or: e.constant = (a != 0 || b != 0) ? 1 : 0; return;
      case Op::Eq: e.constant = a == b; return;
      case Op::Ne: e.constant = a != b; return;
      case Op::Lt: e.constant = a < b; return;
      case Op::Gt: e.constant = a > b; return;
      case Op::Le: e.constant = a <= b; return;
      case Op::Ge: e.constant = a >= b; return;
      case Op::After: e.constant = modulo(ua - ub) > 0; return;
      default: return;
    }
  }

  void conversion(Expr& e) {
    const Type t = resolve(*e.target);
    Expr& x = *e.operands[0];
    expr(x, nullptr);
    if (!is_data_scalar(x.type)) {
      fail(ErrorClass::Type, x.pos, fmt::format("conversion of {}, expected a value of a primitive type", types::to_string(x.type)));
    }
    const bool real_involved = is_real(t) || is_real(x.type);
    const bool exact = !real_involved || (t.prim == Prim::Real64 && x.type.prim == Prim::Real32) || t.prim == x.type.prim;
    if (e.mode == ConversionMode::Exact && !exact) {
      fail(ErrorClass::Type, e.pos,
           fmt::format("conversion from {} to {} may be inexact, expected ROUND or TRUNC ({} ROUND x)", types::to_string(x.type),
                       types::to_string(t), types::to_string(t)));
    }
    if (e.mode != ConversionMode::Exact && !real_involved) {
      fail(ErrorClass::Type, e.pos,
           fmt::format("ROUND or TRUNC in a conversion from {} to {}, expected them only where a REAL is involved",
                       types::to_string(x.type), types::to_string(t)));
    }
    e.type = t;
    if (x.constant && !real_involved) e.constant = in_range(*x.constant, t, e.pos);
  }

  // --------------------------------------------------------------------------------- usage
  static bool mentions(const Expr& e, const Decl* d) {
    if (e.kind == ExprKind::Name && e.decl == d) return true;
    for (const ExprPtr& x : e.operands) {
      if (x && mentions(*x, d)) return true;
    }
    return false;
  }

  // Records a use of the element `e` (a name, a subscript or a slice) and the reads its
  // subscripts make.
  void use_element(const Expr& e, unsigned flags, Position at, std::vector<Use>& out) {
    const Expr* x = &e;
    const Expr* first_subscript = nullptr;
    while (x->kind == ExprKind::Subscript || x->kind == ExprKind::Slice) {
      for (std::size_t i = 1; i < x->operands.size(); ++i) {
        if (x->operands[i]) reads(*x->operands[i], out);
      }
      first_subscript = x->kind == ExprKind::Subscript ? x->operands[1].get() : nullptr;
      x = x->operands[0].get();
    }
    if (x->kind != ExprKind::Name || x->decl == nullptr) {
      reads(*x, out);
      return;
    }
    const Decl* d = x->decl;
    // Through a non-VAL abbreviation to what it names (`y IS a[2]:`).
    if ((d->kind == DeclKind::Abbreviation || d->kind == DeclKind::Retypes) && d->spec != nullptr && d->spec->value &&
        first_subscript == nullptr) {
      const Expr& target = *d->spec->value;
      if (element_root(target) != nullptr && target.kind != ExprKind::Literal) {
        use_element(target, flags, at, out);
        return;
      }
    }
    if (d->kind == DeclKind::ValAbbreviation || d->kind == DeclKind::Replicator || d->kind == DeclKind::Tag) return;
    Use u;
    u.decl = d;
    u.subscript = first_subscript;
    if (first_subscript != nullptr) u.index = range(*first_subscript);
    u.flags = flags;
    u.pos = at.line == e.pos.line && at.column == e.pos.column && at.file == e.pos.file ? x->pos : at;  // at the name
    out.push_back(u);
  }

  void reads(const Expr& e, std::vector<Use>& out) {
    switch (e.kind) {
      case ExprKind::Name: case ExprKind::Subscript: case ExprKind::Slice:
        if (element_root(e) != nullptr) {
          use_element(e, kRead, e.pos, out);
          return;
        }
        break;
      case ExprKind::Size: return;  // SIZE reads no element
      default: break;
    }
    for (const ExprPtr& x : e.operands) {
      if (x) reads(*x, out);
    }
  }

  void collect(const Process& p, std::vector<Use>& out) {
    switch (p.kind) {
      case ProcessKind::Skip: case ProcessKind::Stop: return;
      case ProcessKind::Assign:
        for (const ExprPtr& t : p.targets) use_element(*t, kWrite, t->pos, out);
        for (const ExprPtr& v : p.values) reads(*v, out);
        return;
      case ProcessKind::Output:
        use_element(*p.channel, kOutput, p.channel->pos, out);
        for (std::size_t i = p.tag_index >= 0 ? 1 : 0; i < p.items.size(); ++i) {
          reads(*p.items[i].value, out);
          if (p.items[i].array) reads(*p.items[i].array, out);
        }
        return;
      case ProcessKind::Input:
        use_element(*p.channel, kInput, p.channel->pos, out);
        for (const IoItem& i : p.items) {
          use_element(*i.value, kWrite, i.value->pos, out);
          if (i.array) use_element(*i.array, kWrite, i.array->pos, out);
        }
        return;
      case ProcessKind::TimerRead:
        use_element(*p.items[0].value, kWrite, p.items[0].value->pos, out);
        return;
      case ProcessKind::Delay: reads(*p.values[0], out); return;
      case ProcessKind::CaseInput:
        use_element(*p.channel, kInput, p.channel->pos, out);
        for (const Variant& v : p.variants) {
          for (const IoItem& i : v.items) {
            use_element(*i.value, kWrite, i.value->pos, out);
            if (i.array) use_element(*i.array, kWrite, i.array->pos, out);
          }
          specs_usage(v.specs, out);
          collect(*v.process, out);
        }
        return;
      case ProcessKind::Seq: case ProcessKind::Par: case ProcessKind::If: case ProcessKind::Alt:
        if (p.replicator) {
          reads(*p.replicator->base, out);
          reads(*p.replicator->count, out);
        }
        for (const ProcessPtr& c : p.body) collect(*c, out);
        for (const Choice& c : p.choices) {
          specs_usage(c.specs, out);
          if (c.condition) reads(*c.condition, out);
          collect(*c.process, out);
        }
        for (const Alternative& a : p.alternatives) {
          specs_usage(a.specs, out);
          if (a.precondition) reads(*a.precondition, out);
          if (a.guard) collect(*a.guard, out);
          if (a.process) collect(*a.process, out);
        }
        return;
      case ProcessKind::While:
        reads(*p.values[0], out);
        collect(*p.body[0], out);
        return;
      case ProcessKind::Case:
        reads(*p.values[0], out);
        for (const Option& o : p.options) {
          specs_usage(o.specs, out);
          collect(*o.process, out);
        }
        return;
      case ProcessKind::Call: {
        const auto it = proc_usage_.find(p.callee);
        for (std::size_t i = 0; i < p.values.size(); ++i) {
          const unsigned flags = it == proc_usage_.end() ? 0u : it->second.formals[i];
          if (p.callee->signature.params_val[i]) {
            reads(*p.values[i], out);
          } else if (flags != 0) {
            use_element(*p.values[i], flags, p.values[i]->pos, out);
          }
        }
        if (it != proc_usage_.end()) {
          for (Use u : it->second.free) {
            u.pos = p.pos;
            out.push_back(u);
          }
        }
        return;
      }
      case ProcessKind::Scoped:
        specs_usage(p.specs, out);
        collect(*p.body[0], out);
        return;
    }
  }

  void specs_usage(const std::vector<SpecPtr>& specs, std::vector<Use>& out) {
    for (const SpecPtr& s : specs) {
      if ((s->kind == SpecKind::Abbreviation || s->kind == SpecKind::Retypes) && s->is_val) reads(*s->value, out);
    }
  }

  static bool overlap(const Use& a, const Use& b) {
    if (a.decl != b.decl) return false;
    if (!a.index || !b.index) return true;
    return a.index->first <= b.index->second && b.index->first <= a.index->second;
  }

  // The values a subscript can take: a constant, a replicator index of constant base and
  // count, or one of those plus or minus a constant. Unknown otherwise (the whole array).
  std::optional<std::pair<std::int64_t, std::int64_t>> range(const Expr& e) const {
    if (e.constant) return std::pair{*e.constant, *e.constant};
    if (e.kind == ExprKind::Name && e.decl != nullptr && e.decl->kind == DeclKind::Replicator) {
      const auto it = replicator_range_.find(e.decl);
      if (it != replicator_range_.end()) return it->second;
      return std::nullopt;
    }
    if (e.kind == ExprKind::Dyadic && (e.op == Op::Add || e.op == Op::Sub || e.op == Op::Plus || e.op == Op::Minus)) {
      const Expr& l = *e.operands[0];
      const Expr& r = *e.operands[1];
      const bool minus = e.op == Op::Sub || e.op == Op::Minus;
      if (r.constant) {
        const auto base = range(l);
        if (!base) return std::nullopt;
        const std::int64_t c = minus ? -*r.constant : *r.constant;
        return std::pair{base->first + c, base->second + c};
      }
      if (l.constant && !minus) {
        const auto base = range(r);
        if (!base) return std::nullopt;
        return std::pair{base->first + *l.constant, base->second + *l.constant};
      }
    }
    return std::nullopt;
  }

  void par_usage(const Process& p) {
    if (p.replicator) {
      std::vector<Use> uses;
      collect(*p.body[0], uses);
      const Decl* index = p.replicator->index.get();
      for (const Use& u : uses) {
        if (u.decl->depth >= index->depth) continue;  // declared inside: one per replica
        const bool own = u.subscript != nullptr && mentions(*u.subscript, index);
        if (own) continue;
        if (u.flags & kWrite) {
          fail(ErrorClass::Usage, u.pos,
               fmt::format("{} is assigned by every replica of the replicated PAR, expected an element subscripted by {}",
                           u.decl->name, index->name));
        }
        if (u.flags & (kInput | kOutput)) {
          fail(ErrorClass::Usage, u.pos,
               fmt::format("channel {} is used for {} by every replica of the replicated PAR, expected a channel subscripted by {}",
                           u.decl->name, (u.flags & kInput) ? "input" : "output", index->name));
        }
      }
      return;
    }
    std::vector<std::vector<Use>> branches(p.body.size());
    for (std::size_t i = 0; i < p.body.size(); ++i) collect(*p.body[i], branches[i]);
    // Uses grouped by name, in branch order: only uses of one name can conflict, and only
    // when one of them writes, inputs or outputs.
    // Names in the order they are first used, so the error reported does not depend on addresses.
    std::map<const Decl*, std::size_t> slot;
    std::vector<std::vector<std::pair<std::size_t, const Use*>>> by_decl;
    for (std::size_t i = 0; i < branches.size(); ++i) {
      for (const Use& u : branches[i]) {
        const auto [it, fresh] = slot.emplace(u.decl, by_decl.size());
        if (fresh) by_decl.emplace_back();
        by_decl[it->second].emplace_back(i, &u);
      }
    }
    for (const auto& uses : by_decl) {
      for (std::size_t jb = 0; jb < uses.size(); ++jb) {
        for (std::size_t ia = 0; ia < jb; ++ia) {
          const auto& [branch_a, ua] = uses[ia];
          const auto& [branch_b, ub] = uses[jb];
          if (branch_a == branch_b || ((ua->flags | ub->flags) & (kWrite | kInput | kOutput)) == 0) continue;
          if (overlap(*ua, *ub)) par_conflict(*ua, *ub);
        }
      }
    }
  }

  [[noreturn]] void par_conflict_at(const Use& b, const std::string& message) const { fail(ErrorClass::Usage, b.pos, message); }

  // Reports a's and b's conflict, if they conflict (b is the later use).
  void par_conflict(const Use& a, const Use& b) const {
    const std::string name = b.subscript != nullptr && b.index && b.index->first == b.index->second
                                 ? fmt::format("{}[{}]", b.decl->name, b.index->first)
                                 : b.decl->name;
    if ((a.flags & kWrite) && (b.flags & kWrite)) {
      par_conflict_at(b, fmt::format("{} is assigned in two branches of a PAR (also at line {}), expected each variable assigned "
                                     "by one parallel process", name, a.pos.line));
    }
    if (((a.flags & kWrite) && (b.flags & kRead)) || ((a.flags & kRead) && (b.flags & kWrite))) {
      par_conflict_at(b, fmt::format("{} is assigned in one branch of a PAR and used in another (line {}), expected a variable "
                                     "assigned in a PAR to be used by that branch only", name, a.pos.line));
    }
    if ((a.flags & kInput) && (b.flags & kInput)) {
      par_conflict_at(b, fmt::format("channel {} is used for input by two parallel processes (also at line {}), expected one reader",
                                     name, a.pos.line));
    }
    if ((a.flags & kOutput) && (b.flags & kOutput)) {
      par_conflict_at(b, fmt::format("channel {} is used for output by two parallel processes (also at line {}), expected one "
                                     "writer", name, a.pos.line));
    }
  }

  Program& program_;
  const Diagnostics& diag_;
  std::vector<const Decl*> scope_;
  std::vector<std::size_t> marks_;
  std::map<const Decl*, ProcUsage> proc_usage_;
  std::map<const Decl*, std::pair<std::int64_t, std::int64_t>> replicator_range_;
};

}  // namespace

void check(Program& program, const Diagnostics& diagnostics) { Checker(program, diagnostics).run(); }

}  // namespace t800emu::occam2
