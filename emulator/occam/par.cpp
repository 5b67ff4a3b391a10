#include "emulator/occam/par.hpp"

namespace t800emu::occam {

namespace {
// The join count and label occ21 keeps in the parent's workspace (`ldc n; stl count`).
struct Join {
  Process* parent;
  std::size_t remaining;
};

// A started branch: its code, then `ldlp label; endp`. The last endp carries on as the parent
// (the T800 continues at the join label on the parent's workspace, without queueing it).
// `make` is the Par's own: the Par outlives its branches (the parent waits in Par::run).
sim::Task branch_body(Process& self, const Par::Branch& make, Join& join) {
  co_await make(self);
  self.charge(Operation::end_process);
  co_await self.spend();
  if (--join.remaining == 0) join.parent->where().continue_after(*join.parent, self);
}
}  // namespace

// As occ21 -t800 compiles a PAR: set the join count and label, startp every branch but the
// first, run the first in the parent, and endp at the end of each (docs/cost-model.md, "PAR").
sim::Task Par::run(Process& parent) {
  Join join{&parent, branches_.size()};
  if (branches_.empty()) co_return;
  parent.charge(Operation::par_start);
  // PRI PAR at low priority: the first branch is a new high-priority process, and the parent
  // runs the second itself (at high priority the PRI changes nothing).
  const bool high_first = priority_first_ && parent.priority() == Priority::low && branches_.size() > 1;
  const std::size_t own = high_first ? 1 : 0;
  for (std::size_t i = 0; i < branches_.size(); ++i) {
    if (i == own) continue;
    parent.charge(Operation::start_process);
    const Priority pri = high_first && i == 0 ? Priority::high : parent.priority();
    Process& child = parent.where().create(BranchName{&parent, &name_, static_cast<std::uint32_t>(i)}, pri);
    parent.where().start(child, branch_body(child, branches_[i], join));
  }
  co_await branches_[own](parent);
  parent.charge(Operation::end_process);
  co_await parent.spend();
  if (--join.remaining == 0) co_return;
  co_await parent.block(WaitState::Kind::par_join, name_);
}

}  // namespace t800emu::occam
