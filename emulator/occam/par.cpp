#include "emulator/occam/par.hpp"

namespace t800emu::occam {

namespace {
struct Join {
  Process* parent;
  std::size_t remaining;
};

// `make` is the Par's own: the Par outlives its branches (the parent waits in Par::run).
sim::Task branch_body(Process& self, const Par::Branch& make, Join& join) {
  co_await make(self);
  self.charge(Operation::end_process);
  co_await self.spend();
  if (--join.remaining == 0) join.parent->where().make_ready(*join.parent);
}
}  // namespace

sim::Task Par::run(Process& parent) {
  Join join{&parent, branches_.size()};
  if (branches_.empty()) co_return;
  for (std::size_t i = 0; i < branches_.size(); ++i) {
    parent.charge(Operation::start_process);
    Process& child = parent.where().create(BranchName{&parent, &name_, static_cast<std::uint32_t>(i)}, parent.priority());
    parent.where().start(child, branch_body(child, branches_[i], join));
  }
  co_await parent.spend();
  co_await parent.block(WaitState::Kind::par_join, name_);
}

}  // namespace t800emu::occam
