// The per-process time of a run (the summary's "CPU time of each process"): each process is
// charged the cycles of its own code, summed by hand from docs/cost-model.md; a PAR's first
// branch, which runs on its parent's emulated process, is still a process of its own; what is
// left (the started branches' endp) is nobody's.
#include <catch2/catch.hpp>

#include <numeric>

#include "program_run.hpp"

using namespace occam2run_test;
using t800emu::occam2run::ProcessTime;

namespace {

std::uint64_t sum_of(const std::vector<ProcessTime>& times) {
  return std::accumulate(times.begin(), times.end(), std::uint64_t{0}, [](std::uint64_t s, const ProcessTime& t) { return s + t.cycles; });
}

// endp of a started branch: ldlp label; endp (its join, docs/cost-model.md "PAR").
const std::int64_t started_endp = cyc(Instr::ldlp) + cyc(Instr::endp);

}  // namespace

TEST_CASE("Each branch of a PAR is a process with its own time, the first one too") {
  const Run r = run_source(
      "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
      "  INT x, y:\n"
      "  PAR\n"
      "    x := 1\n"
      "    y := 2\n"
      ":\n");
  INFO(r.failure);
  REQUIRE(r.ended);
  REQUIRE(r.processes.size() == 3);
  const ProcessTime& main = r.processes[0];
  const ProcessTime& first = r.processes[1];
  const ProcessTime& second = r.processes[2];
  CHECK(main.name == "PROC main");
  CHECK(main.at.line == 1);
  CHECK(first.name == "PAR branch in PROC main");
  CHECK((first.at.line == 4 && first.at.column == 5));
  CHECK((second.at.line == 5 && second.at.column == 5));
  CHECK((main.instances == 1 && first.instances == 1 && second.instances == 1));
  // x := 1 and y := 2: ldc k; stl
  CHECK(first.cycles == static_cast<std::uint64_t>(cyc(Instr::ldc, 1) + cyc(Instr::stl)));
  CHECK(second.cycles == static_cast<std::uint64_t>(cyc(Instr::ldc, 2) + cyc(Instr::stl)));
  // the rest is main's (its ajw, the PAR's set-up, startp and its own endp), but the started
  // branch's endp
  CHECK(sum_of(r.processes) + static_cast<std::uint64_t>(started_endp) == r.busy_cycles);
  // main's own code: ajw; the PAR's join count and label (ldc 2; stl; ldc; ldpi; stl); the
  // startp (ldc; ldlp -4; startp); its branch's endp (ldlp; endp)
  const std::int64_t par = cyc(Instr::ldc, 2) + cyc(Instr::stl) + cyc(Instr::ldc) + cyc(Instr::ldpi) + cyc(Instr::stl) +
                           cyc(Instr::ldc) + cyc(Instr::ldlp, -4) + cyc(Instr::startp) + cyc(Instr::ldlp) + cyc(Instr::endp);
  CHECK(main.cycles == static_cast<std::uint64_t>(cyc(Instr::ajw, -4) + par));
}

TEST_CASE("A replicated PAR's replicas, every time it runs, are counted at one place") {
  const Run r = run_source(
      "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
      "  SEQ i = 0 FOR 3\n"
      "    PAR j = 0 FOR 2\n"
      "      SKIP\n"
      ":\n");
  REQUIRE(r.ended);
  REQUIRE(r.processes.size() == 2);
  CHECK(r.processes[1].name == "PAR branch in PROC main");
  CHECK(r.processes[1].at.line == 4);
  CHECK(r.processes[1].instances == 6);
  CHECK(r.processes[1].cycles == 0);  // SKIP: no code
  // three runs of the PAR, one started branch each
  CHECK(sum_of(r.processes) + 3 * static_cast<std::uint64_t>(started_endp) == r.busy_cycles);
}

TEST_CASE("A branch that calls a PROC is named by it, and a PAR inside that PROC by where it is") {
  const Run r = run_source(
      "PROC w (INT v, w2)\n"
      "  PAR\n"
      "    v := 7\n"
      "    w2 := 8\n"
      ":\n"
      "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
      "  INT x, y, z:\n"
      "  PAR\n"
      "    w (x, z)\n"
      "    y := 3\n"
      ":\n");
  REQUIRE(r.ended);
  REQUIRE(r.processes.size() == 5);
  CHECK(r.processes[0].name == "PAR branch in PROC w");  // line 3: v := 7
  CHECK(r.processes[0].at.line == 3);
  CHECK(r.processes[1].at.line == 4);
  CHECK(r.processes[2].name == "PROC main");
  CHECK(r.processes[3].name == "PROC w");
  CHECK(r.processes[3].at.line == 9);
  CHECK(r.processes[4].name == "PAR branch in PROC main");
  // v := 7 through the reference parameter: ldc 7; ldl v; stnl 0
  CHECK(r.processes[0].cycles == static_cast<std::uint64_t>(cyc(Instr::ldc, 7) + cyc(Instr::ldl) + cyc(Instr::stnl)));
  CHECK(sum_of(r.processes) + 2 * static_cast<std::uint64_t>(started_endp) == r.busy_cycles);
}

TEST_CASE("A process still blocked when the run stops has its time so far") {
  const Run r = run_source(
      "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
      "  CHAN OF INT c:\n"
      "  INT x:\n"
      "  SEQ\n"
      "    x := 5\n"
      "    c ! x\n"
      ":\n");
  CHECK_FALSE(r.ended);
  REQUIRE(r.processes.size() == 1);
  CHECK(r.processes[0].cycles == r.busy_cycles);
  CHECK(r.processes[0].cycles > 0);
}
