#include "tests/core/helpers.hpp"

#include <stdexcept>

namespace core_tests {

using t800emu::occam::Channel;
using t800emu::occam::Timer;
using t800emu::sim::Task;

void Trace::log(const Process& p, const std::string& what) {
  lines.push_back(t800emu::sim::format_us(p.now().since_start()) + " " + p.name() + " " + what);
}

Task compute(Process& p, std::uint64_t cycles) {
  p.charge(cycles);
  co_await p.spend();
}

Task compute_then_mark(Process& p, std::uint64_t cycles, Time& done) {
  p.charge(cycles);
  co_await p.spend();
  done = p.now();
}

Task send(Process& p, Channel<int>& c, int value, std::uint64_t before, Time& done) {
  p.charge(before);
  co_await p.spend();
  co_await c.out(p, value);
  done = p.now();
}

Task receive(Process& p, Channel<int>& c, int& value, std::uint64_t before, Time& done) {
  p.charge(before);
  co_await p.spend();
  co_await c.in(p, value);
  done = p.now();
}

Task relay(Process& p, Channel<int>& in, Channel<int>& out) {
  int v = 0;
  co_await in.in(p, v);
  co_await out.out(p, v);
}

Task wait_then_mark(Process& p, std::uint32_t t, Time& woke) {
  co_await Timer::wait_after(p, t);
  woke = p.now();
}

Task fail_after(Process& p, std::uint64_t before, std::string message) {
  p.charge(before);
  co_await p.spend();
  throw std::runtime_error(message);
}

}  // namespace core_tests
