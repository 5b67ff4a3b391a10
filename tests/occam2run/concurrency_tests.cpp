// Channels, PAR, PRI PAR, ALT and timers run from occam source on one T800: the values passed
// and the branches chosen worked out by hand, the cycles summed from docs/cost-model.md
// "Channels, ALT, timers, PAR" and "Scheduler costs". At high priority (timer 0: 1 us ticks)
// unless a test says otherwise; the processor's busy cycles count every process's.
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// A PAR of n branches: the join count and label once, a startp for each branch but the first
// (its workspace offset -4: one nfix), an endp at the end of each.
std::int64_t par_overhead(int n) {
  const std::int64_t start = cyc(Instr::ldc, n) + cyc(Instr::stl) + cyc(Instr::ldc) + cyc(Instr::ldpi) + cyc(Instr::stl);
  const std::int64_t startp = cyc(Instr::ldc) + cyc(Instr::ldlp, -4) + cyc(Instr::startp);
  const std::int64_t endp = cyc(Instr::ldlp) + cyc(Instr::endp);
  return start + (n - 1) * startp + n * endp;
}

// c ! v of 4 bytes: ldl c; ldl v; outword. c ? x of n bytes (w words): ldlp x; ldl c; ldc n; in
// and the copy's 2w; c ! m of n bytes other than 4 the same with out.
const std::int64_t outword = cyc(Instr::ldl) + cyc(Instr::ldl) + cyc(Instr::outword);
std::int64_t in(std::int64_t bytes) { return cyc(Instr::ldlp) + cyc(Instr::ldl) + cyc(Instr::ldc, bytes) + cyc(Instr::in_base) + 2 * ((bytes + 3) / 4); }
std::int64_t out(std::int64_t bytes) { return cyc(Instr::ldlp) + cyc(Instr::ldl) + cyc(Instr::ldc, bytes) + cyc(Instr::out_base) + 2 * ((bytes + 3) / 4); }

// The ALT sequences: enbc is `ldl c; ldc guard; enbc`, disc `ldc label; ldc guard; ldl c; disc`
// (the guard TRUE: ldc 1); enbt/dist the same with the time `ldl t`; enbs `ldc guard; enbs`,
// diss `ldc label; ldc guard; diss`.
const std::int64_t enbc_ready = cyc(Instr::ldl) + cyc(Instr::ldc, 1) + cyc(Instr::enbc_ready);
const std::int64_t enbc_not_ready = cyc(Instr::ldl) + cyc(Instr::ldc, 1) + cyc(Instr::enbc_not_ready);
const std::int64_t disc = cyc(Instr::ldc) + cyc(Instr::ldc, 1) + cyc(Instr::ldl) + cyc(Instr::disc);
const std::int64_t enbt = cyc(Instr::ldl) + cyc(Instr::ldc, 1) + cyc(Instr::enbt);
const std::int64_t dist = cyc(Instr::ldc) + cyc(Instr::ldc, 1) + cyc(Instr::ldl) + cyc(Instr::dist);
const std::int64_t enbs = cyc(Instr::ldc, 1) + cyc(Instr::enbs);
const std::int64_t diss = cyc(Instr::ldc) + cyc(Instr::ldc, 1) + cyc(Instr::diss);

}  // namespace

TEST_CASE("Channel output and input of an INT between two PAR branches") {
  // the parent runs the output first (it blocks, no reader yet), then the started branch inputs
  const std::string decls = "CHAN OF INT c:\nINT a, x:\n";
  check({"", decls, "a := 42\n", "PAR\n  c ! a\n  c ? x\n", print("x")}, "42 ", par_overhead(2) + outword + in(4));
  CHECK(par_overhead(2) == 50);  // docs/cost-model.md: a PAR of 2 costs 7 + 15 + 28
  CHECK(outword == 27);
  CHECK(in(4) == 25);
}

TEST_CASE("Channel output and input of a BYTE between two PAR branches") {
  const std::string decls = "CHAN OF BYTE c:\nBYTE b, y:\n";
  check({"", decls, "b := 'q'\n", "PAR\n  c ! b\n  c ? y\n", print("INT y")}, "113 ", par_overhead(2) + out(1) + in(1));
}

TEST_CASE("PAR of three branches starts two and ends three") {
  const std::int64_t bodies = 3 * (cyc(Instr::ldc, 1) + cyc(Instr::stl));  // x := 1 ... each ldc k; stl
  check({"", "INT x, y, z:\n", "", "PAR\n  x := 1\n  y := 2\n  z := 3\n", print("x") + print("y") + print("z")}, "1 2 3 ", par_overhead(3) + bodies);
  CHECK(par_overhead(3) == 7 + 2 * 15 + 3 * 14);
}

TEST_CASE("PRI PAR at high priority costs what PAR does") {
  const std::int64_t bodies = 2 * (cyc(Instr::ldc, 1) + cyc(Instr::stl));
  check({"", "INT x, y:\n", "", "PRI PAR\n  x := 1\n  y := 2\n", print("x") + print("y")}, "1 2 ", par_overhead(2) + bodies);
}

TEST_CASE("PRI PAR at low priority runs its first branch at high priority, which preempts the parent") {
  // the high-priority branch, started by the low-priority parent, takes the processor: the
  // preemption latency, 19 cycles (docs/cost-model.md, "Scheduler costs")
  const std::int64_t bodies = 2 * (cyc(Instr::ldc, 1) + cyc(Instr::stl));
  check({"", "INT x, y:\n", "", "PRI PAR\n  x := 1\n  y := 2\n", print("x") + print("y")}, "1 2 ", par_overhead(2) + bodies + 19,
        Priority::low);
}

TEST_CASE("ALT with an input guard whose output is already waiting") {
  // the parent's branch outputs first and blocks; the ALT finds the channel ready
  const std::string decls = "CHAN OF INT c:\nINT a, x:\n";
  const std::string body = "PAR\n  c ! a\n  ALT\n    c ? x\n      SKIP\n";
  const std::int64_t alt = cyc(Instr::alt) + enbc_ready + cyc(Instr::altwt_ready) + disc + cyc(Instr::altend);
  check({"", decls, "a := 42\n", body, print("x")}, "42 ", par_overhead(2) + outword + alt + in(4));
  CHECK(alt == 3 + 11 + 6 + 13 + 5);
}

TEST_CASE("ALT with an input guard that waits for its output") {
  // the parent runs the ALT first: nothing ready, altwt deschedules; the output readies it
  const std::string decls = "CHAN OF INT c:\nINT a, x:\n";
  const std::string body = "PAR\n  ALT\n    c ? x\n      SKIP\n  c ! a\n";
  const std::int64_t alt = cyc(Instr::alt) + enbc_not_ready + cyc(Instr::altwt_wait) + disc + cyc(Instr::altend);
  check({"", decls, "a := 42\n", body, print("x")}, "42 ", par_overhead(2) + alt + outword + in(4));
  CHECK(alt == 3 + 9 + 18 + 13 + 5);
}

TEST_CASE("ALT with a SKIP guard chooses it when no input is ready") {
  const std::string decls = "CHAN OF INT c:\nINT x:\n";  // c at 0, x at 1
  const std::string body = "ALT\n  c ? x\n    x := 1\n  SKIP\n    x := 5\n";
  const std::int64_t alt = cyc(Instr::alt) + enbc_not_ready + enbs + cyc(Instr::altwt_ready) + disc + diss + cyc(Instr::altend);
  check({"", decls, "", body, print("x")}, "5 ", alt + cyc(Instr::ldc, 5) + cyc(Instr::stl, 1));
}

TEST_CASE("ALT precondition TRUE enables its guard with the precondition in place of ldc 1") {
  // enbc takes the guard's BOOL in A and disc in B (T800 instruction set): a precondition `b &`
  // is `ldl b` where a plain guard has `ldc 1`, at the enable and at the disable
  const std::string decls = "CHAN OF INT c:\nINT x:\nBOOL b:\n";  // c 0, x 1, b 2
  const std::string body = "ALT\n  b & c ? x\n    x := 1\n  SKIP\n    x := 5\n";
  const std::int64_t guard = cyc(Instr::ldl, 2) - cyc(Instr::ldc, 1);
  const std::int64_t alt = cyc(Instr::alt) + enbc_not_ready + guard + enbs + cyc(Instr::altwt_ready) + disc + guard + diss + cyc(Instr::altend);
  check({"", decls, "b := TRUE\n", body, print("x")}, "5 ", alt + cyc(Instr::ldc, 5) + cyc(Instr::stl, 1));
}

TEST_CASE("ALT precondition FALSE never selects its guard") {
  // a ready input whose precondition is FALSE: the SKIP guard is chosen (no cycles asserted:
  // docs/cost-model.md gives no time for enbc and disc of a FALSE guard)
  const std::string decls = "CHAN OF INT c:\nINT a, x, y:\nBOOL b:\n";
  const std::string body =
      "PAR\n  c ! a\n  SEQ\n    ALT\n      b & c ? x\n        SKIP\n      SKIP\n        x := 5\n    c ? y\n";
  const Run r = run_with_output({"", decls, "a, b := 42, FALSE\n", body, print("x") + print("y")});
  CHECK(r.screen == "5 42 ");
}

// The time of a timer guard or a delay: `ldl t` is part of the enable and disable sequences
// (enbt takes the time in B, dist in A) and of `ldl t; tin` (docs/cost-model.md, "Channels,
// ALT, timers, PAR": enable timer guard 12, tim ? AFTER t 7 / 33). For an expression time
// (t PLUS 100) the expression's code stands where `ldl t` is. (The interpreter once charged the
// time's load again before them, 2 cycles more: these tests found it.)
namespace {
const std::string kTimerDecls = "TIMER tim:\nINT t, x:\n";  // TIMER takes no slot; t at 0, x at 1
const std::string kTimerAlt = "ALT\n  tim ? AFTER t\n    x := 1\n";
}  // namespace

TEST_CASE("ALT with a timer guard whose time is past chooses it") {
  check_value({"", kTimerDecls, "tim ? t\nt := t MINUS 5\n", kTimerAlt, print("x")}, "1 ");
}

TEST_CASE("ALT with a timer guard whose time is past is talt, enbt, taltwt, dist, altend") {
  const std::int64_t alt = cyc(Instr::talt) + enbt + cyc(Instr::taltwt_ready) + dist + cyc(Instr::altend);
  CHECK(alt == 5 + 12 + 16 + 28 + 5);
  check_cycles({"", kTimerDecls, "tim ? t\nt := t MINUS 5\n", kTimerAlt, ""}, alt + cyc(Instr::ldc, 1) + cyc(Instr::stl, 1));
}

TEST_CASE("ALT with a timer guard that waits for its time chooses it after the time") {
  const Run r = run_with_output({"", kTimerDecls, "tim ? t\nt := t PLUS 100\n", kTimerAlt, print("x")});
  CHECK(r.screen == "1 ");
  // it waited: the run lasts past the 100 ticks of 1 us, 2000 cycles at 20 MHz
  CHECK(r.end_cycles > 2000);
}

TEST_CASE("ALT with a timer guard that waits for its time deschedules in taltwt") {
  const std::int64_t alt = cyc(Instr::talt) + enbt + cyc(Instr::taltwt_wait) + dist + cyc(Instr::altend);
  check_cycles({"", kTimerDecls, "tim ? t\nt := t PLUS 100\n", kTimerAlt, ""}, alt + cyc(Instr::ldc, 1) + cyc(Instr::stl, 1));
}

TEST_CASE("Timer input tim ? t is ldtimer, stl t") {
  check_cycles({"", "TIMER tim:\nINT t:\n", "", "tim ? t\n", ""}, cyc(Instr::ldtimer) + cyc(Instr::stl, 0));
}

TEST_CASE("Timer delay tim ? AFTER t with the time past is ldl t, tin") {
  // INT t, u: u is 5 ticks before now
  check_cycles({"", "TIMER tim:\nINT t, u:\n", "tim ? t\nu := t MINUS 5\n", "tim ? AFTER u\n", ""},
               cyc(Instr::ldl, 1) + cyc(Instr::tin_past));
}

namespace {
const Program kDelay{"", "TIMER tim:\nINT t0, t1:\n", "tim ? t0\n", "tim ? AFTER t0 PLUS 100\n", "tim ? t1\n" + print("t1 MINUS t0")};
}  // namespace

TEST_CASE("Timer delay tim ? AFTER t PLUS 100 waits until the timer is after it") {
  // AFTER is strictly after: the process wakes when the timer reads t0 + 101, and the 4 cycles
  // of the next tim ? t1 do not reach the next tick, so t1 MINUS t0 = 101
  check_value(kDelay, "101 ");
}

TEST_CASE("Timer delay tim ? AFTER t PLUS 100 is the time's code and tin, which waits") {
  // the time is t0 PLUS 100: `ldc 100; ldl t0; bsub` (S8: the constant first), then tin
  check_cycles(kDelay, cyc(Instr::ldc, 100) + cyc(Instr::ldl, 0) + cyc(Instr::bsub) + cyc(Instr::tin_wait));
}

TEST_CASE("A nested ALT's guards are enabled in the enclosing ALT's one sequence") {
  // the SKIP-guard ALT above, its two guards inside a nested ALT: the same code (occ21 flattens
  // a nested ALT), the same choice
  const std::string decls = "CHAN OF INT c:\nINT x:\n";
  const std::string body = "ALT\n  ALT\n    c ? x\n      x := 1\n    SKIP\n      x := 5\n";
  const std::int64_t alt = cyc(Instr::alt) + enbc_not_ready + enbs + cyc(Instr::altwt_ready) + disc + diss + cyc(Instr::altend);
  check({"", decls, "", body, print("x")}, "5 ", alt + cyc(Instr::ldc, 5) + cyc(Instr::stl, 1));
}

TEST_CASE("A replicated ALT nested in an ALT chooses the ready channel and sets its index") {
  // c[1] is output first (the parent's branch blocks); the ALT then finds c[1] ready: y := i = 1
  const std::string decls = "[2]CHAN OF INT c:\nCHAN OF INT d:\nINT a, x, y:\nBOOL never:\n";
  const std::string body = "PAR\n  c[1] ! a\n  ALT\n    never & d ? x\n      y := 99\n    ALT i = 0 FOR 2\n      c[i] ? x\n        y := i\n";
  check_value({"", decls, "a, never := 42, FALSE\n", body, print("x") + print("y")}, "42 1 ");
}

TEST_CASE("An IF whose chosen process waits tests its conditions, then runs the process") {
  // the parent's branch outputs and blocks; the started branch's IF tests a = 1 (ldl a; eqc 1;
  // cj not taken), inputs, and ends its choice with the j (control_tests.cpp, F1)
  const std::string decls = "CHAN OF INT c:\nINT a, x:\n";
  const std::string body = "PAR\n  c ! a\n  IF\n    a = 1\n      c ? x\n    TRUE\n      SKIP\n";
  const std::int64_t test = cyc(Instr::ldl) + cyc(Instr::eqc, 1) + cyc(Instr::cj_not_taken) + cyc(Instr::j);
  check({"", decls, "a := 1\n", body, print("x")}, "1 ", par_overhead(2) + outword + test + in(4));
}

TEST_CASE("A nested IF whose chosen process waits: the outer choice fails, the nested one holds") {
  // a > 5 fails (ldl a; ldc 5; gt; cj taken); the nested IF's a = 1 holds
  const std::string decls = "CHAN OF INT c:\nINT a, x:\n";
  const std::string body = "PAR\n  c ! a\n  IF\n    a > 5\n      SKIP\n    IF\n      a = 1\n        c ? x\n";
  const std::int64_t first = cyc(Instr::ldl) + cyc(Instr::ldc, 5) + cyc(Instr::gt) + cyc(Instr::cj_taken);
  const std::int64_t nested = cyc(Instr::ldl) + cyc(Instr::eqc, 1) + cyc(Instr::cj_not_taken) + cyc(Instr::j);
  check({"", decls, "a := 1\n", body, print("x")}, "1 ", par_overhead(2) + outword + first + nested + in(4));
}

TEST_CASE("A replicated IF whose chosen process waits runs it with the index of the first true condition") {
  // i = 0 fails, i = 1 holds (v[1] = 7): the input runs with i = 1, stored in y after it
  const std::string decls = "CHAN OF INT c:\n[3]INT v:\nINT a, x, y:\n";
  const std::string body = "PAR\n  c ! a\n  IF i = 0 FOR 3\n    v[i] = 7\n      SEQ\n        c ? x\n        y := i\n";
  check_value({"", decls, "a, v := 42, [3, 7, 7]\n", body, print("x") + print("y")}, "42 1 ");
}
