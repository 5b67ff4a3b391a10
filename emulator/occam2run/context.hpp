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
  WhereaboutsTable& where;
  std::string routine;  // the PROC or FUNCTION whose body runs here
  const TimerObserver* timer_observer = nullptr;

  Context(occam::Process& p, t800::MemoryConfig m, t800::CompileOptions o, const Layout& l, const occam2::FileSet& f,
          WhereaboutsTable& w, std::string r)
      : proc(p), ws(p, m, o), layout(l), files(f), where(w), routine(std::move(r)), me_(&where[&proc]) {
    *me_ = {routine, {}};
  }
  // A call: the same process, a new frame.
  Context(Context& caller, std::string r)
      : proc(caller.proc), ws(t800::Workspace::SameProcess{}, caller.ws), layout(caller.layout), files(caller.files),
        where(caller.where), routine(std::move(r)), timer_observer(caller.timer_observer), caller_(&caller), me_(caller.me_) {
    me_->proc = routine;
  }
  ~Context() {
    if (caller_ != nullptr) me_->proc = caller_->routine;
    else where.erase(&proc);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void at(occam2::Position p) { me_->at = p; }

 private:
  Context* caller_ = nullptr;
  Whereabouts* me_;  // unordered_map entries stay put
};

}  // namespace t800emu::occam2run
