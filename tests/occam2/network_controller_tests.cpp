// The occam 2-DOF controller's pipeline and farm (occam_kernels/occam/controller_2dof_pipeline.*,
// controller_2dof_farm.*) placed on their networks as `t800emu run X.top` places them, against
// the single version (controller_2dof.occ) on the same samples: the same torques bit for bit
// (the same REAL32 operations in the same order), each pipeline stage's level exactly the single
// version's level (the same code in the same workspace slots), and the time between stages the
// link model's, derived by hand below. The timer reads are observed at their exact emulated
// instants (Interpreter::observe_timer_reads), finer than the timer's 1 us ticks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/net/network.hpp"
#include "emulator/net/topology.hpp"
#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/console.hpp"
#include "emulator/occam2run/console_run.hpp"
#include "emulator/occam2run/interpreter.hpp"

namespace {

using namespace t800emu;

const std::string kDir = OCCAM2_SHIPPED_DIR;

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The 1-based lines of `file` that hold `text` (after the indentation), in file order.
std::vector<int> lines_with(const std::string& file, const std::string& text) {
  std::vector<int> out;
  std::istringstream in(read(file));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, std::string::npos, text) == 0) out.push_back(n);
  }
  return out;
}

struct Row {
  std::string tau1, tau2;
  std::vector<long> ticks;  // the rest of the line
};

std::vector<Row> rows(const std::string& screen) {
  std::vector<Row> out;
  std::istringstream lines(screen);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    Row r;
    words >> r.tau1 >> r.tau2;
    long t = 0;
    while (words >> t) r.ticks.push_back(t);
    out.push_back(r);
  }
  return out;
}

struct Read {
  occam2::Position at;
  sim::Time when;
};

// The single version at high priority, fed controller_2dof.samples: its screen and its five
// timer reads a period.
struct Single {
  std::vector<Row> rows;
  std::vector<sim::Time> reads;
};
Single run_single() {
  occam2::Compilation program = occam2::compile_file(kDir + "/controller_2dof.occ");
  occam2run::Interpreter interpreter(program);
  occam2run::ConsoleSettings settings;
  settings.priority = occam::Priority::high;
  settings.keyboard = read(kDir + "/controller_2dof.samples");
  Single s;
  settings.timer_observer = [&](occam2::Position, sim::Time t) { s.reads.push_back(t); };
  const occam2run::ConsoleRun run = occam2run::run_on_console(interpreter, settings);
  REQUIRE(run.failure.empty());
  s.rows = rows(run.screen);
  return s;
}

// A placed program run as PROGRAM occam runs it (occam_program.cpp): each component on its
// PLACE's node and priority, channels between nodes on links.
struct Placed {
  std::string screen;
  std::vector<Read> reads;
  bool ended = false;
};
Placed run_placed(const std::string& occ, const std::string& top) {
  occam2::Compilation program = occam2::compile_file(kDir + "/" + occ);
  occam2run::Interpreter interpreter(program);
  occam2run::Console console("");
  Placed out;
  interpreter.observe_timer_reads([&](occam2::Position at, sim::Time t) { out.reads.push_back({at, t}); });
  const net::Topology topology = net::load_topology(kDir + "/" + top);
  {
    net::Network network(topology);
    std::map<std::string, const net::PlaceSpec*> placed;
    for (const auto& p : topology.places) placed[p.process] = &p;
    std::vector<occam2run::Interpreter::Placement> placements;
    std::vector<std::string> nodes;
    for (const auto& c : interpreter.components()) {
      const auto it = placed.find(c.name);
      REQUIRE(it != placed.end());
      placements.push_back({network.processor(it->second->node),
                            it->second->priority == net::Priority::high ? occam::Priority::high : occam::Priority::low});
      nodes.push_back(it->second->node);
    }
    interpreter.start_placed(placements, network.environment(), t800::CompileOptions{},
                             {&console.keyboard(), &console.screen(), &console.error()},
                             [&](occam::ChannelBase& c, std::size_t w, std::size_t r) { return network.join(c, nodes[w], nodes[r]); });
    network.kernel().run();
    out.ended = network.blocked_processes().empty();
  }
  interpreter.observe_timer_reads({});
  out.screen = console.screen_output();
  return out;
}

// The exact instants of the reads at `line` of `occ`, in order.
std::vector<sim::Time> reads_at(const Placed& run, const occam2::FileSet& files, const std::string& occ, int line) {
  std::vector<sim::Time> out;
  for (const auto& r : run.reads) {
    const std::string where = files.where(r.at);
    if (where.find(occ + ":" + std::to_string(line) + ":") != std::string::npos) out.push_back(r.when);
  }
  return out;
}

// Link model (docs/cost-model.md "Links", cost_table.hpp): at 20 Mbit/s a bit is 50 ns; one
// way, byte k of a message starts 11.5 k bit times after the first (its ack at 5.5, the next
// byte 6 after the ack's start) and a data packet is 11 bit times, so the receiver has the last
// of n bytes 11.5 (n - 1) + 11 bit times after the first starts.
double link_us(int bytes) { return (11.5 * (bytes - 1) + 11.0) * 0.050; }

// The CPU's part of a hop, in cycles of 50 ns (cost_table.hpp, docs/cost-model.md "occam 2
// programs"), for the hop's variables' workspace slots in message order. The message buffers
// are arrays of more than 8 bytes, so in vector space, reached through a pointer slot (32 or
// more: `ldl p` 2 + 1 pfix); element i > 0 adds `ldnlp i` (1). A REAL32 copy is a word move:
//   sender,   message[i] := v:  ldl v (2, + 1 pfix if v's slot >= 16); ldl p (3); [ldnlp i (1)]; stnl 0 (2)
//   receiver, v := received[i]: ldl p (3); [ldnlp i (1)]; ldnl 0 (2); stl v (1, + 1 pfix if >= 16)
// Then the sender's `ldl p; ldl c; ldc n; out`, its CPU part on a link 19 (the engine copies the
// words) and the loads with their prefixes, 23 .. 27, and the two timer reads (`ldtimer; stl`,
// 3 + 2) whose instants the observer reports: 0 .. 10 of theirs fall in the gap. So the
// constant part lies in 23 .. 37.
int copy_cycles(const std::vector<int>& slots) {
  int c = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const int prefix = slots[i] >= 16 ? 1 : 0;
    const int offset = i > 0 ? 1 : 0;
    c += (2 + prefix) + 3 + offset + 2;  // sender
    c += 3 + offset + 2 + (1 + prefix);  // receiver
  }
  return c;
}
struct Bound {
  double low, high;
};
Bound hop_us(const std::vector<int>& slots) {
  const double cycle = 0.050;
  const double fixed = link_us(4 * static_cast<int>(slots.size())) + copy_cycles(slots) * cycle;
  return {fixed + 23 * cycle, fixed + 37 * cycle};
}

}  // namespace

TEST_CASE("occam 2-DOF pipeline: the single version's torques bit for bit, each stage's level exactly its time, "
          "and the hops the link model's",
          "[occam2run][controller][pipeline]") {
  const Single single = run_single();
  REQUIRE(single.rows.size() == 10);
  REQUIRE(single.reads.size() == 50);

  const std::string occ = "controller_2dof_pipeline.occ";
  occam2::Compilation files_only = occam2::compile_file(kDir + "/" + occ);
  const Placed run = run_placed(occ, "controller_2dof_pipeline.top");
  REQUIRE(run.ended);
  const auto pipe = rows(run.screen);
  REQUIRE(pipe.size() == 10);

  // stage k's reads before and after its level: the file's `clock ? t0` .. `clock ? t4` lines,
  // two a stage, in stage order
  std::vector<int> at;
  for (int t = 0; t <= 4; ++t) {
    for (int line : lines_with(kDir + "/" + occ, "clock ? t" + std::to_string(t))) at.push_back(line);
  }
  REQUIRE(at.size() == 8);  // t0 (stage 1), t1 (stages 1, 2), t2 (2, 3), t3 (3, 4), t4 (stage 4)
  std::sort(at.begin(), at.end());
  std::array<std::vector<sim::Time>, 4> before, after;
  for (std::size_t s = 0; s < 4; ++s) {
    before[s] = reads_at(run, files_only.files, occ, at[2 * s]);
    after[s] = reads_at(run, files_only.files, occ, at[2 * s + 1]);
    REQUIRE(before[s].size() == 10);
    REQUIRE(after[s].size() == 10);
  }

  // hop k's variables (the C++ pipeline_hops, controller_2dof_pipeline.occ), by their slots in
  // controller_2dof_state.inc's order (q1 0 .. ddq2d 7, q1.old 8, q2.old 9, dq1 10, dq2 11,
  // c1 12, c2 13, s2 14, c12 15, h11 16, h12 17, h21 18, g2 19, a1 20, a2 21, c11 22, c12v 23,
  // c21 24, g1 25, A1 26, A2 27, B1 28, B2 29)
  const std::array<std::vector<int>, 3> hops{std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 14, 16, 17, 18, 19},
                                             std::vector<int>{10, 11, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25},
                                             std::vector<int>{19, 25, 26, 27, 28, 29}};
  for (std::size_t k = 0; k < 10; ++k) {
    INFO("period " << k);
    CHECK(pipe[k].tau1 == single.rows[k].tau1);
    CHECK(pipe[k].tau2 == single.rows[k].tau2);
    for (std::size_t s = 0; s < 4; ++s) {
      INFO("stage " << s + 1);
      CHECK(after[s][k] - before[s][k] == single.reads[5 * k + s + 1] - single.reads[5 * k + s]);
    }
    for (std::size_t h = 0; h < 3; ++h) {
      const double gap = (before[h + 1][k] - after[h][k]).as_us();
      const Bound b = hop_us(hops[h]);
      INFO("hop " << h + 1 << ": " << gap << " us, expected " << b.low << " .. " << b.high);
      CHECK(gap >= b.low);
      CHECK(gap <= b.high);
    }
    // The latency, stage 1's level start to stage 4's level end: the four levels and the three
    // hops. The samples come every 1000 us (sensors), far more than that: no stage waits for
    // the next one, so every period's latency is the same sum.
    double levels = 0, low = 0, high = 0;
    for (std::size_t s = 0; s < 4; ++s) levels += (single.reads[5 * k + s + 1] - single.reads[5 * k + s]).as_us();
    for (const auto& hop : hops) {
      low += hop_us(hop).low;
      high += hop_us(hop).high;
    }
    const double latency = (after[3][k] - before[0][k]).as_us();
    INFO("latency " << latency << " us, levels " << levels << " us, hops " << low << " .. " << high << " us");
    CHECK(latency >= levels + low);
    CHECK(latency <= levels + high);
    // the printed T0 and T4 are those reads in 1 us ticks (high priority): T4 - T0 the latency
    // to a tick either way
    REQUIRE(pipe[k].ticks.size() == 6);
    CHECK(std::abs(static_cast<double>(pipe[k].ticks[5] - pipe[k].ticks[4]) - latency) <= 1.0);
    // The period: a sample every 1000 ticks, so a torque every 1000 us, exactly where two
    // periods run the same code: not after the first (its q(k-1) := q(k) of the robot at rest)
    // nor at the last, whose sample stage 1 takes sooner after the sensors' wake-up: after its
    // output the sensors (on stage 1's T800) end instead of looping to their next wait, which
    // the earlier periods' stage 1 waits behind (38 cycles, 1.9 us).
    if (k >= 2 && k <= 8) CHECK((after[3][k] - after[3][k - 1]).as_us() == Approx(1000.0).margin(1e-6));
    if (k == 9) CHECK((after[3][k] - after[3][k - 1]).as_us() < 1000.0);
  }
}

TEST_CASE("occam 2-DOF farm: the single version's torques bit for bit", "[occam2run][controller][farm]") {
  const Single single = run_single();
  const Placed run = run_placed("controller_2dof_farm.occ", "controller_2dof_farm.top");
  REQUIRE(run.ended);
  const auto farm = rows(run.screen);
  REQUIRE(farm.size() == single.rows.size());
  for (std::size_t k = 0; k < farm.size(); ++k) {
    INFO("period " << k);
    CHECK(farm[k].tau1 == single.rows[k].tau1);
    CHECK(farm[k].tau2 == single.rows[k].tau2);
  }
}
