#pragma once
// The world outside the transputers: sensors, actuators, the robot being controlled, the host.
// Its processes take no time (an ideal device answers at once), so only the transputers'
// own work and links are costed; they use the same channels as everything else.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulator/occam/process.hpp"
#include "emulator/occam/process_table.hpp"

namespace t800emu::occam {

class Environment final : public Scheduler {
 public:
  explicit Environment(sim::Kernel& k, std::string name = "environment") : kernel_(k), name_(std::move(name)) {}
  sim::Kernel& kernel() override { return kernel_; }
  const std::string& name() const override { return name_; }
  std::coroutine_handle<> spend(Process& p, std::coroutine_handle<> h) override;
  bool spend_now(Process& p) override;
  std::coroutine_handle<> block(Process& p, std::coroutine_handle<> h) override;
  void make_ready(Process& p) override;
  std::coroutine_handle<> terminate(Process& p) override;
  std::uint32_t timer(Priority pri) const override;
  sim::Time time_after(Priority pri, std::uint32_t t) const override;
  std::uint32_t cycles(Operation, std::uint32_t) const override { return 0; }
  void wake_at(sim::Time t, Process& p) override;
  void cancel_wake(Process& p) override { ++p.wake_epoch; }
  Process& create(std::string name, Priority pri) override;
  Process& create(occam::BranchName name, Priority pri) override;
  void start(Process& p, sim::Task body) override;
  Process& run(std::string name, sim::Task body);
  std::vector<const Process*> processes() const;

 private:
  static void on_wake(void* self, std::uint64_t arg);
  static std::string task_name(const void* process);  // "environment:name", for failures
  sim::Kernel& kernel_;
  std::string name_;
  ProcessTable processes_;
};

}  // namespace t800emu::occam
