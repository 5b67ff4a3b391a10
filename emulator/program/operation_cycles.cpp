#include "emulator/program/operation_cycles.hpp"

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/clock.hpp"
#include "emulator/t800/processor.hpp"

namespace t800emu::program {

std::vector<std::uint64_t> operation_cycles(const Controller& controller, const ParameterValues& values, double period_s,
                                            t800::MemoryConfig memory) {
  sim::Kernel kernel;
  t800::Processor cpu(kernel, "scratch", t800::Clock::mhz20(), memory);
  occam::Process& p = cpu.create("costing", occam::Priority::high);
  const ControllerShape shape = controller.shape(values);
  std::vector<std::uint64_t> cycles;
  const auto measure = [&](auto instance) {
    auto plant = controller.plant(values, period_s);
    std::vector<double> sample(shape.sample.size());
    plant->sample(sample);  // the robot where it starts
    for (std::size_t i = 0; i < sample.size(); ++i) {
      instance->preset(shape.sample[i], static_cast<decltype(instance->value(0))>(sample[i]));
    }
    for (const auto& [from, to] : shape.history) instance->preset(to, instance->value(from));
    p.take_pending();
    for (std::size_t op = 0; op < shape.operations.size(); ++op) {
      instance->evaluate(op);
      cycles.push_back(p.take_pending());
    }
  };
  if (controller.precision(values) == Precision::real64) measure(controller.create<double>(p, memory, values));
  else measure(controller.create<float>(p, memory, values));
  return cycles;
}

}  // namespace t800emu::program
