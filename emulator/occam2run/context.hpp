#pragma once
// One running occam process as the interpreter sees it: the emulated process, the workspace
// meter its code charges through, and what a deadlock report names (its PROC and the
// statement it is at).
#include <string>
#include <unordered_map>

#include "emulator/occam/process.hpp"
#include "emulator/occam2/ast.hpp"
#include "emulator/occam2run/interpreter.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::occam2run {

struct Interpreter::Context {
  occam::Process& proc;
  t800::Workspace ws;
  const Layout& layout;
  const occam2::FileSet& files;
  ProcessRecords& records;
  std::string routine;  // the PROC or FUNCTION whose body runs here
  const TimerObserver* timer_observer = nullptr;

  // A process's root context: its cycles go to `account` (none for a context that charges
  // nothing).
  Context(occam::Process& p, t800::MemoryConfig m, t800::CompileOptions o, const Layout& l, const occam2::FileSet& f,
          ProcessRecords& rs, std::string r, ProcessTime* account)
      : proc(p), ws(p, m, o), layout(l), files(f), records(rs), routine(std::move(r)) {
    // A PAR's first branch runs in its parent's own process: the parent's entry is kept and
    // given back when the branch's context goes, and so is the parent's account.
    const auto [it, fresh] = records.live.try_emplace(&proc);
    me_ = &it->second;
    owner_ = fresh;
    const std::uint64_t now = ProcessRecords::charged(proc);
    if (!fresh) {
      settle(now);
      saved_ = *me_;
    }
    *me_ = {routine, {}, 0, account, now};
    if (account != nullptr) ++account->instances;
  }
  // A call: the same process, a new frame.
  Context(Context& caller, std::string r)
      : proc(caller.proc), ws(t800::Workspace::SameProcess{}, caller.ws), layout(caller.layout), files(caller.files),
        records(caller.records), routine(std::move(r)), timer_observer(caller.timer_observer), caller_(&caller), me_(caller.me_) {
    me_->proc = routine;
  }
  ~Context() {
    if (caller_ != nullptr) {
      me_->proc = caller_->routine;
      return;
    }
    if (owner_ && me_->account == nullptr) {
      // a context that charges nothing (the configuration's, on the environment) may outlive
      // its process: the network goes before the interpreter
      records.live.erase(&proc);
      return;
    }
    const std::uint64_t now = ProcessRecords::charged(proc);
    settle(now);
    if (owner_) {
      records.live.erase(&proc);
    } else {
      *me_ = saved_;
      me_->mark = now;
    }
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void at(occam2::Position p) { me_->at = p; }
  // Counts this process's statements that may wait: true every `n`-th (execution.cpp, Unwind).
  bool unwind_due(std::uint32_t n) {
    if (++me_->statements < n) return false;
    me_->statements = 0;
    return true;
  }

 private:
  // The cycles charged since the mark go to the current account.
  void settle(std::uint64_t now) {
    if (me_->account != nullptr) me_->account->cycles += now - me_->mark;
    me_->mark = now;
  }

  Context* caller_ = nullptr;
  Whereabouts* me_;     // unordered_map entries stay put
  bool owner_ = false;  // made the process's entry (else saved_ is what to give back)
  Whereabouts saved_;
};

}  // namespace t800emu::occam2run
