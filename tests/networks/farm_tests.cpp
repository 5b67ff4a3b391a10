// The farm's protocol (occam_kernels/programs/farm.hpp, docs/kernels.md) priced on the links, derived
// by hand from the paper's expressions, not from the program.
#include <catch2/catch.hpp>

#include <string>

#include "emulator/net/topology.hpp"
#include "tests/support/shipped_session.hpp"

using namespace t800emu;

namespace {
const char* kOneWorker = R"(NODE master : T800
NODE worker : T800
CONNECT master[link][2] TO worker[link][1] SPEED 20
PROGRAM farm
PLACE master ON master PRIORITY high
PLACE worker[0] ON worker PRIORITY low
)";

const report::LinkSummary& link_named(const report::RunSummary& s, const std::string& name) {
  for (const auto& l : s.links) {
    if (l.name == name) return l;
  }
  FAIL("no link " << name);
  throw 0;
}
}  // namespace

TEST_CASE("farm with one worker: the bytes each period's work and results put on the link", "[networks][farm]") {
  // REAL32, trigonometric values once. Per unit a work message is a 12-byte header (three
  // INT32s) plus 4 bytes per operand, a result a 12-byte header plus 4 bytes per value.
  // Operands, from (e1)-(e21) as written in §4.1:
  //   level 1: e1 (q1, q1.old) 2, e2 2, COS q2 1, SIN q2 1, COS q1 1, COS (q1+q2) 2, e5 (c2) 1,
  //            e6 (c2) 1, e12 (c12) 1                         -> 9 units, 12 operands
  //   level 2: e3 (ddq1d, dq1, dq1d, q1, q1d) 5, e4 5, e8 (dq2, s2) 2, e9 (s2, dq1, dq2) 3,
  //            e10 2, e11 (g2, c1) 2                          -> 6 units, 19 operands
  //   level 3: e16 4, e17 (h21, a1, a2) 3, e18 4, e19 2        -> 4 units, 13 operands
  //   level 4: e20 (A1, B1, g1) 3, e21 3                       -> 2 units, 6 operands
  // 21 units, 50 operands: work = 21 * 12 + 50 * 4 = 452 bytes a period. Results: one value
  // per unit except e6 (h12 and h21): 22 values, 21 * 12 + 22 * 4 = 340 bytes. At the end the
  // master stops the worker: one 12-byte header each way.
  const report::RunSummary s = test::run(net::parse_topology(kOneWorker, "one_worker.top"), {test::setting("periods", "25")});
  CHECK(link_named(s, "master.link2 -> worker.link1").bytes == 25 * 452 + 12);
  CHECK(link_named(s, "worker.link1 -> master.link2").bytes == 25 * 340 + 12);
  CHECK(s.communication_share > 0);
}

TEST_CASE("farm with one worker, REAL64: operands and results are 8 bytes", "[networks][farm]") {
  // As above with 8-byte REALs: work 21 * 12 + 50 * 8 = 652, results 21 * 12 + 22 * 8 = 428.
  const report::RunSummary s = test::run(net::parse_topology(kOneWorker, "one_worker.top"),
                                         {test::setting("periods", "10"), test::setting("precision", "REAL64")});
  CHECK(link_named(s, "master.link2 -> worker.link1").bytes == 10 * 652 + 12);
  CHECK(link_named(s, "worker.link1 -> master.link2").bytes == 10 * 428 + 12);
}

TEST_CASE("farm with one worker, trigonometric values where written: fewer, larger units", "[networks][farm]") {
  // No separate library-call units: level 1 is e1 2, e2 2, e5 (q2) 1, e6 (q2) 1, e12 (q1, q2) 2;
  // level 2 is e3 5, e4 5, e8 (dq2, q2) 2, e9 3, e10 2, e11 (g2, q1) 2; levels 3 and 4 as before.
  // 17 units, 8 + 19 + 13 + 6 = 46 operands: work 17 * 12 + 46 * 4 = 388; results 18 values,
  // 17 * 12 + 18 * 4 = 276.
  const report::RunSummary s = test::run(net::parse_topology(kOneWorker, "one_worker.top"),
                                         {test::setting("periods", "10"), test::setting("trig", "where-written")});
  CHECK(link_named(s, "master.link2 -> worker.link1").bytes == 10 * 388 + 12);
  CHECK(link_named(s, "worker.link1 -> master.link2").bytes == 10 * 276 + 12);
}

TEST_CASE("farm7: a message for worker[k] crosses k + 1 links, the last worker's only when the others are busy",
          "[networks][farm]") {
  // Every byte the master sends crosses master -> worker[0]; of those, the ones for worker[1]
  // and beyond also cross worker[0] -> worker[1], and so on: each hop further out carries no
  // more than the one before it (store and forward along the chain, Figure 5).
  const report::RunSummary s = test::run(net::load_topology(std::string(T800EMU_TOPOLOGY_DIR) + "/farm7.top"), {test::setting("periods", "20")});
  std::uint64_t previous = link_named(s, "master.link2 -> worker[0].link1").bytes;
  CHECK(previous == 20 * 452 + 7 * 12);
  for (int k = 0; k + 1 < 7; ++k) {
    const auto bytes = link_named(s, "worker[" + std::to_string(k) + "].link2 -> worker[" + std::to_string(k + 1) + "].link1").bytes;
    CAPTURE(k);
    CHECK(bytes < previous);
    CHECK(bytes >= static_cast<std::uint64_t>(7 - (k + 1)) * 12);  // at least the stops for the workers beyond
    previous = bytes;
  }
}

TEST_CASE("a farm topology that does not fit the program names the place", "[networks][farm][errors]") {
  auto refuse = [&](const char* text) -> std::string {
    try {
      test::run(net::parse_topology(text, "bad.top"), {test::setting("periods", "1")});
    } catch (const net::TopologyError& e) {
      return e.what();
    }
    return "accepted";
  };
  CHECK_THAT(refuse("NODE master : T800\nNODE w : T800\nCONNECT master[link][0] TO w[link][0]\nPROGRAM farm\n"
                    "PLACE master ON master\nPLACE worker[0] ON w\nPLACE worker[0] ON master\n"),
             Catch::Contains("bad.top:7:7") && Catch::Contains("process worker[0] is already placed at line 6"));
  CHECK_THAT(refuse("NODE master : T800\n[2] NODE w : T800\nCONNECT master[link][0] TO w[0][link][0]\nPROGRAM farm\n"
                    "PLACE master ON master\nPLACE worker[0] ON w[0]\nPLACE worker[1] ON w[1]\n"),
             Catch::Contains("bad.top:7:1") && Catch::Contains("worker[1] on w[1] cannot be reached from the master on master"));
  CHECK_THAT(refuse("NODE master : T800\nNODE w : T800\nCONNECT master[link][0] TO w[link][0]\nPROGRAM farm\n"
                    "PLACE master ON master\nPLACE worker[0] ON master\nPLACE worker[1] ON w\n"),
             Catch::Contains("bad.top:6:1") && Catch::Contains("worker[0] is placed on master, which already runs the master"));
}
