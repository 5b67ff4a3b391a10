// The occam 2-DOF controller (occam_kernels/occam/controller_2dof.occ) against its C++
// transliteration (occam_kernels/controllers/controller_2dof.*), given the same samples
// (controller_2dof.samples): the same torques bit for bit, and each level's time within 1 %
// (issue 10), in fact exactly, to the picosecond: the occam is the C++'s code, statement for
// statement, so the compiler's sequences are the same. The two are independent paths to the same charges: the C++ kernel calls the
// kernel SDK from C++ code, the interpreter from the occam program's AST.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/occam/timer.hpp"
#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/console_run.hpp"
#include "emulator/t800/processor.hpp"
#include "occam_kernels/controllers/controller_2dof.hpp"

namespace {

using namespace t800emu;

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The samples' words, 8 a period, as REAL32 bit patterns.
std::vector<std::array<std::uint32_t, 8>> samples(const std::string& text) {
  std::vector<std::array<std::uint32_t, 8>> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::array<std::uint32_t, 8> s{};
    std::string w;
    for (auto& x : s) {
      words >> w;
      x = static_cast<std::uint32_t>(std::stoul(w.substr(1), nullptr, 16));
    }
    out.push_back(s);
  }
  return out;
}

struct Period {
  std::uint32_t tau1 = 0, tau2 = 0;
  std::array<sim::Duration, 4> level{};
};

// The C++ controller on one T800 at high priority: the timer read before level 1 and after
// each level, as the occam program (and period_process.hpp) does.
sim::Task cpp_controller(occam::Process& p, const std::vector<std::array<std::uint32_t, 8>>& in, std::vector<Period>& out) {
  kernels::Controller2Dof<float> c(p, t800::MemoryConfig::onchip(), kernels::RobotParameters{}, kernels::ControllerOptions{});
  bool first = true;
  for (const auto& w : in) {
    kernels::Sample<float> s{};
    float* fields[] = {&s.q1, &s.q2, &s.q1d, &s.q2d, &s.dq1d, &s.dq2d, &s.ddq1d, &s.ddq2d};
    for (std::size_t i = 0; i < 8; ++i) *fields[i] = std::bit_cast<float>(w[i]);
    c.take_sample(s);
    if (first) {
      c.q1_old.preset(s.q1);
      c.q2_old.preset(s.q2);
      first = false;
    }
    std::uint32_t t = 0;
    std::array<sim::Time, 5> at;
    co_await occam::Timer::read(p, t);
    at[0] = p.now();
    for (int level = 1; level <= 4; ++level) {
      c.level(level);
      co_await occam::Timer::read(p, t);
      at[static_cast<std::size_t>(level)] = p.now();
    }
    Period r;
    const auto tau = c.torques();
    r.tau1 = std::bit_cast<std::uint32_t>(tau.tau1);
    r.tau2 = std::bit_cast<std::uint32_t>(tau.tau2);
    for (std::size_t l = 0; l < 4; ++l) r.level[l] = at[l + 1] - at[l];
    out.push_back(r);
    c.shift_history();
  }
}

}  // namespace

TEST_CASE("occam 2-DOF controller: the C++ transliteration's torques bit for bit, and its level times exactly",
          "[occam2run][controller]") {
  const std::string dir = OCCAM2_SHIPPED_DIR;
  const std::string text = read(dir + "/controller_2dof.samples");
  const auto in = samples(text);
  REQUIRE(in.size() == 10);

  // occam, through the interpreter
  occam2::Compilation program = occam2::compile_file(dir + "/controller_2dof.occ");
  occam2run::Interpreter interpreter(program);
  occam2run::ConsoleSettings settings;
  settings.priority = occam::Priority::high;
  settings.keyboard = text;
  std::vector<sim::Time> reads;
  settings.timer_observer = [&](occam2::Position, sim::Time t) { reads.push_back(t); };
  const occam2run::ConsoleRun run = occam2run::run_on_console(interpreter, settings);
  REQUIRE(run.failure.empty());
  REQUIRE(run.ended);
  REQUIRE(reads.size() == 5 * in.size());

  // C++, through the kernel SDK
  std::vector<Period> cpp;
  {
    sim::Kernel k;
    t800::Processor cpu(k, "cpu", t800::Clock::mhz20(), t800::MemoryConfig::onchip());
    occam::Process& p = cpu.create("controller", occam::Priority::high);
    cpu.start(p, cpp_controller(p, in, cpp));
    k.run();
  }
  REQUIRE(cpp.size() == in.size());

  std::istringstream lines(run.screen);
  for (std::size_t k = 0; k < in.size(); ++k) {
    std::string tau1, tau2;
    lines >> tau1 >> tau2;
    std::string ticks;
    std::getline(lines, ticks);
    INFO("period " << k << ": occam " << tau1 << " " << tau2);
    CHECK(static_cast<std::uint32_t>(std::stoul(tau1.substr(1), nullptr, 16)) == cpp[k].tau1);
    CHECK(static_cast<std::uint32_t>(std::stoul(tau2.substr(1), nullptr, 16)) == cpp[k].tau2);
    for (std::size_t l = 0; l < 4; ++l) {
      const sim::Duration occam_level = reads[5 * k + l + 1] - reads[5 * k + l];
      INFO("level " << l + 1 << ": occam " << occam_level.as_us() << " us, C++ " << cpp[k].level[l].as_us() << " us");
      CHECK(occam_level == cpp[k].level[l]);
    }
  }
}
