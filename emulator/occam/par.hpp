#pragma once
// occam PAR: the parent starts each branch as a new process (startp) on its own processor at
// its own priority, and waits until every branch has ended (endp; the last one reschedules the
// parent). A branch is a Task taking its Process& as first parameter.
#include <functional>
#include <string>

#include <boost/container/small_vector.hpp>

#include "emulator/occam/process.hpp"

namespace t800emu::occam {

class Par {
 public:
  using Branch = std::function<sim::Task(Process&)>;  // a factory, not itself a coroutine
  explicit Par(std::string name) : name_(std::move(name)) {}
  Par& add(Branch b) {
    branches_.push_back(std::move(b));
    return *this;
  }
  // PRI PAR: the first branch runs at high priority.
  Par& priority_first() {
    priority_first_ = true;
    return *this;
  }
  sim::Task run(Process& parent);

 private:
  std::string name_;
  // Most PARs have a few branches: they live in the Par itself, which is often made anew at
  // every pass of a loop.
  boost::container::small_vector<Branch, 4> branches_;
  bool priority_first_ = false;
};

}  // namespace t800emu::occam
