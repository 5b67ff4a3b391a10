#include "emulator/occam/environment.hpp"

namespace t800emu::occam {

namespace {
constexpr std::int64_t kTickPs = 1'000'000;  // the environment keeps time in microseconds
}

std::coroutine_handle<> Environment::spend(Process& p, std::coroutine_handle<> h) {
  p.take_pending();
  p.request_yield(false);
  kernel_.resume_at(kernel_.now(), h);
  return std::noop_coroutine();
}

bool Environment::spend_now(Process& p) {
  p.take_pending();
  return true;
}

std::coroutine_handle<> Environment::block(Process& p, std::coroutine_handle<> h) {
  p.set_resume_point(h);
  return std::noop_coroutine();
}

void Environment::make_ready(Process& p) {
  p.set_wait_kind(WaitState::Kind::running);
  kernel_.resume_at(kernel_.now(), p.resume_point());
}

std::coroutine_handle<> Environment::terminate(Process& p) {
  processes_.remove(p);
  return std::noop_coroutine();
}

std::uint32_t Environment::timer(Priority) const {
  return static_cast<std::uint32_t>(kernel_.now().ps() / kTickPs);
}

sim::Time Environment::time_after(Priority, std::uint32_t t) const {
  const std::int64_t now_ticks = kernel_.now().ps() / kTickPs;
  const auto delta = static_cast<std::int32_t>(t + 1 - static_cast<std::uint32_t>(now_ticks));
  if (delta <= 0) return kernel_.now();
  return sim::Time::at(sim::Duration::ps((now_ticks + delta) * kTickPs));
}

void Environment::wake_at(sim::Time t, Process& p) {
  ++p.wake_epoch;
  kernel_.call_at(t, &on_wake, this, (static_cast<std::uint64_t>(p.slot) << 32) | p.wake_epoch);
}

void Environment::on_wake(void* self, std::uint64_t arg) {
  auto& env = *static_cast<Environment*>(self);
  const auto slot = static_cast<std::uint32_t>(arg >> 32);
  Process* live = env.processes_.at(slot);
  if (live == nullptr) return;
  Process& p = *live;
  const auto kind = p.wait_state().kind;
  if (p.wake_epoch != static_cast<std::uint32_t>(arg)) return;
  if (kind == WaitState::Kind::timer || (kind == WaitState::Kind::alt && p.alt_guard_ready())) env.make_ready(p);
}

std::string Environment::task_name(const void* process) {
  const auto& p = *static_cast<const Process*>(process);
  return p.where().name() + ":" + p.name();
}

Process& Environment::create(std::string name, Priority pri) {
  return processes_.add(std::make_unique<Process>(std::move(name), pri, *this));
}

Process& Environment::create(BranchName name, Priority pri) {
  return processes_.add(std::make_unique<Process>(name, pri, *this));
}

void Environment::start(Process& p, sim::Task body) {
  kernel_.spawn(run_process(p, std::move(body)), &task_name, &p);
}

Process& Environment::run(std::string name, sim::Task body) {
  Process& p = create(std::move(name), Priority::high);
  start(p, std::move(body));
  return p;
}

std::vector<const Process*> Environment::processes() const { return processes_.live(); }

}  // namespace t800emu::occam
