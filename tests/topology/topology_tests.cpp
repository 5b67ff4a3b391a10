// Tests for the topology text format (docs/topology-format.md): valid files and one case per
// error class, each checking the exact file:line:column and message.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "emulator/net/topology.hpp"

using namespace t800emu::net;
using namespace std::string_literals;

namespace {

// Two placed processors and a PROGRAM (5 lines): error cases append the statement under test,
// which is therefore on line 6.
constexpr std::string_view base = "NODE a : T800\nNODE b : T800\nPROGRAM p\nPLACE a ON a\nPLACE b ON b\n";

std::string with_base(std::string_view rest) { return std::string(base) + std::string(rest); }

std::string error_of(std::string_view text) {
  try {
    parse_topology(text, "farm.top");
  } catch (const TopologyError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string nested(int levels, std::string_view innermost) {
  std::string text;
  for (int i = 0; i < levels; ++i) {
    text += std::string(static_cast<std::size_t>(2 * i), ' ') + "PAR v" + std::to_string(i) + " = 0 FOR 2\n";
  }
  return text + std::string(static_cast<std::size_t>(2 * levels), ' ') + std::string(innermost) + "\n";
}

}  // namespace

// ------------------------------------------------------------------------------ valid files

TEST_CASE("the example from the format reference parses and expands", "[topology]") {
  const std::string text =
      "-- a master and a pipeline of workers\n"
      "VAL workers IS 7 :                         -- integer constant\n"
      "NODE master : T800 SPEED 20 MEMORY onchip  -- a processor\n"
      "[workers] NODE worker : T800 SPEED 20 MEMORY external WAIT 2\n"
      "CONNECT master[link][0] TO worker[0][link][1] SPEED 20\n"
      "PAR i = 0 FOR workers - 1                  -- replicator\n"
      "  CONNECT worker[i][link][2] TO worker[i+1][link][1] SPEED 20\n"
      "PROGRAM farm\n"
      "PLACE master ON master PRIORITY high\n"
      "PAR i = 0 FOR workers\n"
      "  PLACE worker[i] ON worker[i] PRIORITY high\n"
      "PARAM periods = 1000\n"
      "PARAM precision = REAL32\n";
  const Topology t = parse_topology(text, "farm.top");

  CHECK(t.file == "farm.top");
  CHECK(t.program == "farm");
  CHECK(t.program_where.line == 8);
  CHECK(t.program_where.column == 9);

  REQUIRE(t.nodes.size() == 8);
  CHECK(t.nodes[0].name == "master");
  CHECK(t.nodes[0].memory == MemoryKind::onchip);
  CHECK(t.nodes[0].where.line == 3);
  CHECK(t.nodes[0].where.column == 6);
  for (int i = 0; i < 7; ++i) {
    const NodeSpec& w = t.nodes[static_cast<std::size_t>(i) + 1];
    CHECK(w.name == "worker[" + std::to_string(i) + "]");
    CHECK(w.type == "T800");
    CHECK(w.speed_mhz == "20");
    CHECK(w.memory == MemoryKind::external);
    CHECK(w.wait_states == 2);
    CHECK(w.where.line == 4);
    CHECK(w.where.column == 16);
  }

  REQUIRE(t.connects.size() == 7);
  CHECK(t.connects[0].from.node == "master");
  CHECK(t.connects[0].from.link == 0);
  CHECK(t.connects[0].to.node == "worker[0]");
  CHECK(t.connects[0].to.link == 1);
  CHECK(t.connects[0].mbit_per_s == 20);
  for (int i = 0; i < 6; ++i) {
    const ConnectSpec& c = t.connects[static_cast<std::size_t>(i) + 1];
    CHECK(c.from.node == "worker[" + std::to_string(i) + "]");
    CHECK(c.from.link == 2);
    CHECK(c.to.node == "worker[" + std::to_string(i + 1) + "]");
    CHECK(c.to.link == 1);
    CHECK(c.where.line == 7);
    CHECK(c.where.column == 3);
  }

  REQUIRE(t.places.size() == 8);
  CHECK(t.places[0].process == "master");
  CHECK(t.places[0].node == "master");
  CHECK(t.places[0].priority == Priority::high);
  CHECK(t.places[7].process == "worker[6]");
  CHECK(t.places[7].node == "worker[6]");

  REQUIRE(t.params.size() == 2);
  CHECK(t.params[0].name == "periods");
  CHECK(t.params[0].value == "1000");
  CHECK(t.params[1].value == "REAL32");
  CHECK(t.params[1].where.line == 13);
  CHECK(t.params[1].where.column == 19);
  CHECK(t.params[1].name_where.line == 13);
  CHECK(t.params[1].name_where.column == 7);

  REQUIRE(t.find_node("worker[6]") != nullptr);
  CHECK(t.find_node("worker[6]")->wait_states == 2);
  CHECK(t.find_node("worker[7]") == nullptr);
  REQUIRE(t.find_param("periods") != nullptr);
  CHECK(t.find_param("periods")->value == "1000");
  CHECK(t.find_param("missing") == nullptr);
}

TEST_CASE("defaults apply when attributes are left out", "[topology]") {
  const Topology t = parse_topology("NODE a :\nNODE b :\nCONNECT a[link][3] TO b[link][0]\nPROGRAM p\n"
                                    "PLACE x ON a\nPLACE y ON b\n",
                                    "d.top");
  REQUIRE(t.nodes.size() == 2);
  CHECK(t.nodes[0].type == "T800");
  CHECK(t.nodes[0].speed_mhz == "20");
  CHECK(t.nodes[0].memory == MemoryKind::onchip);
  CHECK(t.nodes[0].wait_states == 0);
  REQUIRE(t.connects.size() == 1);
  CHECK(t.connects[0].mbit_per_s == 10);
  CHECK(t.places[0].priority == Priority::low);
  CHECK(t.params.empty());
}

TEST_CASE("processor attributes come in any order", "[topology]") {
  const Topology t = parse_topology("NODE a : WAIT 15 SPEED 17.5 MEMORY external T805\n"
                                    "NODE b : SPEED 35 T800 MEMORY onchip\n"
                                    "PROGRAM p.v2\nPLACE x ON a\nPLACE y ON b PRIORITY low\n",
                                    "d.top");
  CHECK(t.nodes[0].type == "T805");
  CHECK(t.nodes[0].speed_mhz == "17.5");
  CHECK(t.nodes[0].memory == MemoryKind::external);
  CHECK(t.nodes[0].wait_states == 15);
  CHECK(t.nodes[1].speed_mhz == "35");
  CHECK(t.program == "p.v2");
}

TEST_CASE("CODE places the code apart from the workspace, without it the code goes with MEMORY", "[topology]") {
  const Topology t = parse_topology("NODE a : MEMORY onchip CODE external WAIT 2\n"
                                    "NODE b : MEMORY external\n"
                                    "NODE c : CODE onchip MEMORY external WAIT 0\n"
                                    "NODE d : T800\n"
                                    "PROGRAM p\nPLACE w ON a\nPLACE x ON b\nPLACE y ON c\nPLACE z ON d\n",
                                    "d.top");
  REQUIRE(t.nodes.size() == 4);
  CHECK(t.nodes[0].memory == MemoryKind::onchip);
  CHECK(t.nodes[0].code == MemoryKind::external);
  CHECK(t.nodes[0].wait_states == 2);
  CHECK(t.nodes[1].code == MemoryKind::external);
  CHECK(t.nodes[2].memory == MemoryKind::external);
  CHECK(t.nodes[2].code == MemoryKind::onchip);
  CHECK(t.nodes[3].code == MemoryKind::onchip);
}

TEST_CASE("expressions use normal precedence, occam remainder and #hex", "[topology]") {
  const Topology t = parse_topology(with_base("VAL n IS 3 :\n"
                                              "PLACE e[2 + 3 * 4] ON a\n"
                                              "PLACE e[(2 + 3) * 4] ON a\n"
                                              "PLACE e[7 \\ 3][-7 / 2][-7 \\ 2] ON a\n"
                                              "PLACE e[#10 + #ff - #FF][n * n - n] ON a\n"
                                              "PLACE e[10 - 2 - 3][- -n] ON a\n"),
                                    "e.top");
  REQUIRE(t.places.size() == 7);
  CHECK(t.places[2].process == "e[14]");
  CHECK(t.places[3].process == "e[20]");
  CHECK(t.places[4].process == "e[1][-3][-1]");
  CHECK(t.places[5].process == "e[16][6]");
  CHECK(t.places[6].process == "e[5][3]");
}

TEST_CASE("nested replicators expand in order", "[topology]") {
  const Topology t = parse_topology("VAL rows IS 2 :\nVAL cols IS 3 :\n"
                                    "[rows * cols] NODE n :\n"
                                    "PAR r = 0 FOR rows\n"
                                    "  PAR c = 0 FOR cols - 1\n"
                                    "    CONNECT n[(r * cols) + c][link][1] TO n[(r * cols) + c + 1][link][3]\n"
                                    "  PAR c = 0 FOR cols\n"
                                    "    PLACE cell[r][c] ON n[(r * cols) + c]\n"
                                    "PAR i = 5 FOR 0\n"
                                    "  CONNECT n[99][link][0] TO n[99][link][1]\n"
                                    "PROGRAM grid\n",
                                    "g.top");
  REQUIRE(t.nodes.size() == 6);
  REQUIRE(t.connects.size() == 4);
  CHECK(t.connects[0].from.node == "n[0]");
  CHECK(t.connects[0].to.node == "n[1]");
  CHECK(t.connects[2].from.node == "n[3]");
  CHECK(t.connects[3].to.node == "n[5]");
  REQUIRE(t.places.size() == 6);
  CHECK(t.places[4].process == "cell[1][1]");
  CHECK(t.places[4].node == "n[4]");
}

TEST_CASE("the grid example from the format reference parses", "[topology]") {
  const Topology t = parse_topology("VAL rows IS 2 :\n"
                                    "VAL cols IS 3 :\n"
                                    "[rows * cols] NODE cell : T805 SPEED 25\n"
                                    "PAR r = 0 FOR rows\n"
                                    "  PAR c = 0 FOR cols - 1\n"
                                    "    CONNECT cell[(r * cols) + c][link][1] TO cell[(r * cols) + c + 1][link][3]\n"
                                    "PROGRAM grid\n"
                                    "PAR n = 0 FOR rows * cols\n"
                                    "  PLACE worker[n] ON cell[n]\n",
                                    "grid.top");
  CHECK(t.nodes.size() == 6);
  CHECK(t.nodes[5].type == "T805");
  CHECK(t.nodes[5].speed_mhz == "25");
  CHECK(t.connects.size() == 4);
  CHECK(t.places.size() == 6);
}

TEST_CASE("layout: comments, blank lines, CRLF, tabs between tokens, UTF-8 in comments", "[topology]") {
  const Topology t = parse_topology("\r\n-- caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x98\x80\r\n"
                                    "NODE a :\tT800\r\n"
                                    "\r\n"
                                    "   -- an indented comment line is fine\r\n"
                                    "PAR i = 0 FOR 2--comment right after a number\r\n"
                                    "  PLACE x[i] ON a\r\n"
                                    "PROGRAM p",
                                    "l.top");
  CHECK(t.nodes.size() == 1);
  CHECK(t.places.size() == 2);
  CHECK(t.program == "p");
  CHECK(t.program_where.line == 8);
}

TEST_CASE("a processor may loop a link back to another of its own links and run several processes",
          "[topology]") {
  const Topology t = parse_topology(with_base("CONNECT a[link][0] TO a[link][1]\nPLACE helper ON a\n"), "x.top");
  REQUIRE(t.connects.size() == 1);
  CHECK(t.connects[0].from.node == "a");
  CHECK(t.connects[0].to.link == 1);
  CHECK(t.places.size() == 3);
}

TEST_CASE("PARAM keeps numbers and words as written, located at the value", "[topology]") {
  const Topology t = parse_topology(with_base("PARAM a.b_c = -1.5e3\nPARAM plus = +2\nPARAM big = 1E6\n"
                                              "PARAM small = 3.25e-2\nPARAM word = REAL32\n"),
                                    "p.top");
  REQUIRE(t.params.size() == 5);
  CHECK(t.params[0].name == "a.b_c");
  CHECK(t.params[0].value == "-1.5e3");
  CHECK(t.params[0].where.line == 6);
  CHECK(t.params[0].where.column == 15);
  CHECK(t.params[1].value == "+2");
  CHECK(t.params[2].value == "1E6");
  CHECK(t.params[3].value == "3.25e-2");
  CHECK(t.params[4].value == "REAL32");
}

TEST_CASE("a PARAM word may join parts with '-', written without spaces", "[topology]") {
  const Topology t = parse_topology(with_base("PARAM trig = where-written\nPARAM controller = paper-2dof\nPARAM robot = slotine-li\n"),
                                    "p.top");
  REQUIRE(t.params.size() == 3);
  CHECK(t.params[0].value == "where-written");
  CHECK(t.params[1].value == "paper-2dof");
  CHECK(t.params[2].value == "slotine-li");
  CHECK(t.params[1].where.column == 20);
  // A space on either side of the '-' is not one word; a number like 12ab is still malformed.
  CHECK(error_of(with_base("PARAM trig = where- written\n")) ==
        "farm.top:6:21: error: expected a letter or digit after '-' in the parameter value where-, found 'written'");
  CHECK(error_of(with_base("PARAM trig = where -written\n")).find("farm.top:6:20: error:") == 0);
  CHECK(error_of(with_base("VAL n = 3-2x\n")) == "farm.top:6:11: error: malformed number '2x'");
}

TEST_CASE("limits that are reached but not exceeded are accepted", "[topology]") {
  const std::string wide = "[4096] NODE w :\nPROGRAM p\nPAR i = 0 FOR 4096\n  PLACE w[i] ON w[i]\n";
  CHECK(parse_topology(wide, "w.top").nodes.size() == 4096);
  const std::string long_comment = with_base("--" + std::string(4094, 'x') + "\n");
  CHECK_NOTHROW(parse_topology(long_comment, "c.top"));
  const std::string deep = with_base("VAL n IS " + std::string(63, '(') + "1" + std::string(63, ')') + " :\n");
  CHECK_NOTHROW(parse_topology(deep, "d.top"));
}

TEST_CASE("format_error and load_topology", "[topology]") {
  CHECK(format_error({"f.top", 3, 7}, "bad") == "f.top:3:7: error: bad");
  CHECK(format_error({"f.top", 3, 0}, "bad") == "f.top:3: error: bad");
  CHECK(format_error({"f.top", 0, 0}, "bad") == "f.top: error: bad");

  const TopologyError error({"f.top", 2, 5}, "oops");
  CHECK(std::string(error.what()) == "f.top:2:5: error: oops");
  CHECK(error.message() == "oops");
  CHECK(error.where().line == 2);

  const auto path = std::filesystem::temp_directory_path() / "t800emu_topology_test.top";
  {
    std::ofstream out(path, std::ios::binary);
    out << base;
  }
  const Topology t = load_topology(path.string());
  CHECK(t.file == path.string());
  CHECK(t.nodes.size() == 2);
  std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------------- errors

TEST_CASE("error: link index out of range", "[topology][error]") {
  CHECK(error_of("NODE master : T800\n[2] NODE worker : T800\nPROGRAM farm\n"
                 "CONNECT master[link][5] TO worker[0][link][1]\n") ==
        "farm.top:4:22: error: link index 5 is out of range (expected 0..3)");
  CHECK(error_of(with_base("CONNECT a[link][0] TO b[link][-1]\n")) ==
        "farm.top:6:31: error: link index -1 is out of range (expected 0..3)");
}

TEST_CASE("error: unknown processor type", "[topology][error]") {
  CHECK(error_of("NODE a : T900\n") == "farm.top:1:10: error: unknown processor type 'T900' (expected T800 or T805)");
  CHECK(error_of("NODE a : T800 T805\n") == "farm.top:1:15: error: processor type is given twice");
}

TEST_CASE("error: bad processor attributes", "[topology][error]") {
  CHECK(error_of("NODE a : SPEED 21\n") ==
        "farm.top:1:16: error: processor speed 21 MHz is not supported (expected 17.5, 20, 22.5, 25, 30 or 35)");
  CHECK(error_of("NODE a : SPEED fast\n") ==
        "farm.top:1:16: error: expected the processor speed in MHz after SPEED, found 'fast'");
  CHECK(error_of("NODE a : SPEED 20 SPEED 25\n") == "farm.top:1:19: error: SPEED is given twice");
  CHECK(error_of("NODE a : MEMORY dram\n") ==
        "farm.top:1:17: error: expected onchip or external after MEMORY, found 'dram'");
  CHECK(error_of("NODE a : T800 TO\n") ==
        "farm.top:1:15: error: unexpected keyword TO in the processor attributes "
        "(expected T800, T805, SPEED, MEMORY, CODE or WAIT)");
  CHECK(error_of("NODE a : CODE dram\n") == "farm.top:1:15: error: expected onchip or external after CODE, found 'dram'");
  CHECK(error_of("NODE a : CODE external CODE onchip\n") == "farm.top:1:24: error: CODE is given twice");
}

TEST_CASE("error: WAIT without external memory, or out of range", "[topology][error]") {
  CHECK(error_of("NODE a : T800 WAIT 2\n") ==
        "farm.top:1:15: error: WAIT needs MEMORY external or CODE external (on-chip memory has no wait states)");
  CHECK(error_of("NODE a : WAIT 0 MEMORY onchip\n") ==
        "farm.top:1:10: error: WAIT needs MEMORY external or CODE external (on-chip memory has no wait states)");
  CHECK(error_of("NODE a : MEMORY external CODE onchip WAIT 1 CODE onchip\n") == "farm.top:1:45: error: CODE is given twice");
  CHECK(error_of("NODE a : MEMORY external WAIT 16\n") ==
        "farm.top:1:31: error: WAIT 16 is out of range (expected 0..15)");
}

TEST_CASE("error: array size out of range", "[topology][error]") {
  CHECK(error_of("[0] NODE w : T800\n") == "farm.top:1:2: error: array size 0 is out of range (expected 1..4096)");
  CHECK(error_of("VAL n IS 4096 :\n[n + 1] NODE w : T800\n") ==
        "farm.top:2:2: error: array size 4097 is out of range (expected 1..4096)");
}

TEST_CASE("error: duplicate node names, including an array over a scalar", "[topology][error]") {
  CHECK(error_of(with_base("NODE a : T805\n")) == "farm.top:6:6: error: node a is already declared at line 1");
  CHECK(error_of(with_base("[3] NODE b : T800\n")) == "farm.top:6:10: error: node b is already declared at line 2");
}

TEST_CASE("error: reference to an unknown node", "[topology][error]") {
  CHECK(error_of(with_base("PLACE c ON zz\n")) == "farm.top:6:12: error: unknown node zz");
  CHECK(error_of(with_base("CONNECT a[link][0] TO c[link][0]\n")) == "farm.top:6:23: error: unknown node c");
}

TEST_CASE("error: node index out of range or misused", "[topology][error]") {
  CHECK(error_of("[3] NODE w : T800\nPROGRAM p\nCONNECT w[3][link][0] TO w[0][link][0]\n") ==
        "farm.top:3:11: error: index 3 is out of range for w (expected 0..2)");
  CHECK(error_of(with_base("PLACE c ON a[0]\n")) == "farm.top:6:14: error: node a is not an array");
  CHECK(error_of("[2] NODE w : T800\nPROGRAM p\nPLACE x ON w\n") ==
        "farm.top:3:12: error: node w is an array; expected w[index]");
}

TEST_CASE("error: the same link end connected twice", "[topology][error]") {
  CHECK(error_of(with_base("CONNECT a[link][0] TO b[link][0]\nCONNECT b[link][1] TO a[link][0]\n")) ==
        "farm.top:7:23: error: link 0 of a is already connected at line 6");
  CHECK(error_of(with_base("CONNECT a[link][0] TO b[link][0]\nCONNECT a[link][0] TO b[link][1]\n")) ==
        "farm.top:7:9: error: link 0 of a is already connected at line 6");
}

TEST_CASE("error: a link connected to itself", "[topology][error]") {
  CHECK(error_of(with_base("CONNECT a[link][2] TO a[link][2]\n")) ==
        "farm.top:6:23: error: link 2 of a is connected to itself");
}

TEST_CASE("error: unsupported link speed", "[topology][error]") {
  CHECK(error_of(with_base("CONNECT a[link][0] TO b[link][0] SPEED 15\n")) ==
        "farm.top:6:40: error: link speed 15 Mbit/s is not supported (expected 5, 10 or 20)");
}

TEST_CASE("error: missing or repeated PROGRAM", "[topology][error]") {
  CHECK(error_of("NODE a : T800\nPLACE a ON a\n") == "farm.top:1:1: error: missing PROGRAM line");
  CHECK(error_of(with_base("PROGRAM q\n")) == "farm.top:6:1: error: second PROGRAM line (the first is at line 3)");
}

TEST_CASE("error: unknown keyword at the start of a statement", "[topology][error]") {
  CHECK(error_of(with_base("SEQ\n")) ==
        "farm.top:6:1: error: unknown statement 'SEQ' (expected VAL, NODE, CONNECT, PAR, PROGRAM, PLACE or PARAM)");
  CHECK(error_of("node a : T800\n") == "farm.top:1:1: error: unknown statement 'node' (keywords are upper case: NODE)");
  CHECK(error_of(with_base("TO x\n")) ==
        "farm.top:6:1: error: unknown statement keyword TO "
        "(expected VAL, NODE, CONNECT, PAR, PROGRAM, PLACE or PARAM)");
}

TEST_CASE("error: junk after a complete statement", "[topology][error]") {
  CHECK(error_of(with_base("PLACE c ON a PRIORITY high now\n")) ==
        "farm.top:6:28: error: unexpected 'now' after the end of the statement");
  CHECK(error_of("VAL n IS 3 : 4\n") == "farm.top:1:14: error: unexpected '4' after the end of the statement");
  CHECK(error_of(with_base("PROGRAM q r\n")) == "farm.top:6:11: error: unexpected 'r' after the end of the statement");
}

TEST_CASE("error: syntax, showing what was expected", "[topology][error]") {
  CHECK(error_of("NODE a T800\n") == "farm.top:1:8: error: expected ':' after the processor name, found 'T800'");
  CHECK(error_of("NODE TO : T800\n") == "farm.top:1:6: error: expected a processor name after NODE, found keyword TO");
  CHECK(error_of(with_base("CONNECT a[0] TO b\n")) ==
        "farm.top:6:14: error: expected [link][n] after the processor name, found keyword TO");
  CHECK(error_of(with_base("CONNECT a[link][0] b[link][0]\n")) ==
        "farm.top:6:20: error: expected TO between the two link ends, found 'b'");
  CHECK(error_of(with_base("PLACE c ON a PRIORITY urgent\n")) ==
        "farm.top:6:23: error: expected high or low after PRIORITY, found 'urgent'");
  CHECK(error_of(with_base("PAR i = 0 FOR\n  PLACE c ON a\n")) ==
        "farm.top:6:14: error: expected a number, a name or '(' in the expression, found end of line");
  CHECK(error_of("VAL x IS 1.5 :\n") == "farm.top:1:10: error: expected an integer, found '1.5'");
  CHECK(error_of("VAL x IS (1 + 2 :\n") == "farm.top:1:17: error: expected ')' to close the parenthesis, found ':'");
  CHECK(error_of("VAL link IS 1 :\n") ==
        "farm.top:1:5: error: 'link' is reserved for link ends and cannot name a value");
  CHECK(error_of(with_base("PARAM x = #FF\n")) ==
        "farm.top:6:11: error: expected a number or a word as the parameter value, found '#FF'");
}

TEST_CASE("error: syntax is checked in a PAR body that runs zero times", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 0\n  CONNECT a[link][0] TO\n")) ==
        "farm.top:7:24: error: expected a processor name, found end of line");
}

TEST_CASE("error: processor with no process placed", "[topology][error]") {
  CHECK(error_of("NODE a : T800\n[4] NODE w : T800\nPROGRAM p\nPLACE a ON a\n"
                 "PAR i = 0 FOR 3\n  PLACE w[i] ON w[i]\n") ==
        "farm.top:2:10: error: processor w[3] has no process placed");
}

TEST_CASE("error: process placed twice", "[topology][error]") {
  CHECK(error_of(with_base("PLACE a ON b\n")) == "farm.top:6:7: error: process a is already placed at line 4");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n  PLACE x[i \\ 1] ON a\n")) ==
        "farm.top:7:9: error: process x[0] is already placed at line 7");
}

TEST_CASE("error: empty file or no NODE", "[topology][error]") {
  CHECK(error_of("") == "farm.top:1:1: error: file is empty (no statements)");
  CHECK(error_of("-- only a comment\n\n   \n") == "farm.top:1:1: error: file is empty (no statements)");
  CHECK(error_of("PROGRAM p\n") == "farm.top:1:1: error: no NODE declared");
}

TEST_CASE("error: indentation", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 2\nPLACE c ON a\n")) ==
        "farm.top:6:1: error: PAR has no body (expected the next lines indented to column 3)");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n")) ==
        "farm.top:6:1: error: PAR has no body (expected the next lines indented to column 3)");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n   PLACE c[i] ON a\n")) ==
        "farm.top:7:4: error: unexpected indentation (expected column 3)");
  CHECK(error_of(with_base(" PLACE c ON a\n")) == "farm.top:6:2: error: unexpected indentation (expected column 1)");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n  PAR j = 0 FOR 2\n    PLACE c[i][j] ON a\n   PLACE d ON a\n")) ==
        "farm.top:9:4: error: unexpected indentation (expected column 5)");
  CHECK(error_of(with_base(nested(65, "PLACE c ON a"))) ==
        "farm.top:70:129: error: PAR is nested too deeply (limit 64)");
}

TEST_CASE("error: tab in indentation", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 1\n\tPLACE c ON a\n")) ==
        "farm.top:7:1: error: tab in indentation (use spaces)");
  CHECK(error_of(with_base("PAR i = 0 FOR 1\n \tPLACE c ON a\n")) ==
        "farm.top:7:2: error: tab in indentation (use spaces)");
}

TEST_CASE("error: invalid UTF-8, even in a comment", "[topology][error]") {
  CHECK(error_of(with_base("-- caf\xC3\x28\n")) == "farm.top:6:7: error: invalid UTF-8 byte 0xC3");
  CHECK(error_of(with_base("-- overlong \xC0\xAF\n")) == "farm.top:6:13: error: invalid UTF-8 byte 0xC0");
  CHECK(error_of(with_base("-- surrogate \xED\xA0\x80\n")) == "farm.top:6:14: error: invalid UTF-8 byte 0xED");
  CHECK(error_of(with_base("PLACE c ON a -- truncated \xE2\x80")) == "farm.top:6:27: error: invalid UTF-8 byte 0xE2");
}

TEST_CASE("error: non-ASCII outside a comment", "[topology][error]") {
  CHECK(error_of(with_base("PLACE caf\xC3\xA9 ON a\n")) ==
        "farm.top:6:10: error: non-ASCII character outside a comment");
}

TEST_CASE("error: control characters", "[topology][error]") {
  CHECK(error_of(with_base("PLACE c\x01 ON a\n")) == "farm.top:6:8: error: control character 0x01 is not allowed");
  CHECK(error_of(with_base("-- nul \0 here\n"s)) == "farm.top:6:8: error: control character 0x00 is not allowed");
  CHECK(error_of(with_base("PLACE c ON a\rPLACE d ON a\n")) ==
        "farm.top:6:13: error: control character 0x0D is not allowed");
}

TEST_CASE("error: unexpected character or malformed number", "[topology][error]") {
  CHECK(error_of(with_base("PLACE c, d ON a\n")) == "farm.top:6:8: error: unexpected character ','");
  CHECK(error_of(with_base("PARAM x = 12ab\n")) == "farm.top:6:11: error: malformed number '12ab'");
  CHECK(error_of(with_base("PARAM x = 1.\n")) == "farm.top:6:11: error: malformed number '1.'");
  CHECK(error_of(with_base("PLACE c[#] ON a\n")) == "farm.top:6:9: error: expected hexadecimal digits after '#'");
}

TEST_CASE("error: line too long", "[topology][error]") {
  CHECK(error_of(with_base("--" + std::string(4095, 'x') + "\n")) ==
        "farm.top:6:4097: error: line is longer than 4096 bytes");
}

TEST_CASE("error: file too large", "[topology][error]") {
  const std::string huge(topology_limits::max_file_bytes + 1, '\n');
  CHECK(error_of(huge) == "farm.top:1:1: error: file is larger than 16 MiB (16777216 bytes)");
}

TEST_CASE("error: replicator variable redefines a name", "[topology][error]") {
  CHECK(error_of("VAL i IS 2 :\n" + with_base("PAR i = 0 FOR 2\n  PLACE c[i] ON a\n")) ==
        "farm.top:7:5: error: replicator variable i is already defined as a VAL at line 1");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n  PAR i = 0 FOR 2\n    PLACE c[i] ON a\n")) ==
        "farm.top:7:7: error: replicator variable i is already used by an enclosing PAR at line 6");
}

TEST_CASE("error: bad replicator count or range", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 1 - 2\n  PLACE c[i] ON a\n")) ==
        "farm.top:6:15: error: replicator count -1 is negative");
  CHECK(error_of(with_base("PAR i = #7FFFFFFF FOR 2\n  PLACE c[i] ON a\n")) ==
        "farm.top:6:9: error: replicator range 2147483647..2147483648 is outside the INT32 range");
}

TEST_CASE("error: too many statements after expansion", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 1000\n  PAR j = 0 FOR 1000\n    PAR k = 0 FOR 0\n      PLACE c ON a\n")) ==
        "farm.top:8:5: error: more than 1000000 statements after expanding replicators");
  // 2^30 copies of a statement: must fail fast, not hang.
  CHECK(error_of(with_base(nested(30, "PAR z = 0 FOR 0\n" + std::string(62, ' ') + "PLACE c ON a"))) ==
        "farm.top:36:61: error: more than 1000000 statements after expanding replicators");
}

TEST_CASE("a network may hold up to 4096 processors and 16384 placed processes", "[topology][limits]") {
  std::string text = "[4096] NODE w : T800\nPROGRAM p\nPAR i = 0 FOR 4096\n  PAR j = 0 FOR 4\n    PLACE c[i][j] ON w[i]\n";
  const Topology t = parse_topology(text, "big.top");
  CHECK(t.nodes.size() == topology_limits::max_nodes);
  CHECK(t.places.size() == topology_limits::max_places);
}

TEST_CASE("error: a PAR too long to hold", "[topology][error][limits]") {
  // A PAR body is parsed whole before it runs; these would take hundreds of megabytes.
  std::string lines = "PAR i = 0 FOR 0\n";  // the PAR line counts too
  for (int i = 0; i < 99'999; ++i) lines += "  PLACE c ON a\n";
  CHECK_NOTHROW(parse_topology(with_base(lines), "farm.top"));
  CHECK(error_of(with_base(lines + "  PLACE c ON a\n")) ==
        "farm.top:100006:3: error: PAR is too long (more than 100000 lines in one top-level PAR)");
  std::string sum = "1";
  for (int i = 0; i < 1999; ++i) sum += "+1";
  std::string tokens = "PAR i = 0 FOR 0\n";  // 7 tokens with the end of line
  for (int i = 0; i < 250; ++i) tokens += "  PLACE c[" + sum + "] ON a\n";  // 4006 each
  CHECK(error_of(with_base(tokens)) ==
        "farm.top:256:3: error: PAR is too long (more than 1000000 tokens in one top-level PAR)");
}

TEST_CASE("error: more than 4096 processors in the network", "[topology][error][limits]") {
  CHECK(error_of("[4000] NODE w : T800\n[96] NODE v : T800\nNODE x : T800\n") ==
        "farm.top:3:6: error: more than 4096 processors in the network");
  CHECK(error_of("[4000] NODE w : T800\n[97] NODE v : T800\n") ==
        "farm.top:2:11: error: more than 4096 processors in the network");
}

TEST_CASE("error: more than 16384 processes placed", "[topology][error][limits]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 16383\n  PLACE c[i] ON a\n")) ==
        "farm.top:7:3: error: more than 16384 processes placed");
}

TEST_CASE("error: too many expression terms evaluated", "[topology][error]") {
  std::string count = "0";
  for (int i = 0; i < 48; ++i) count += "*1";
  CHECK(error_of(with_base("PAR i = 0 FOR 1000000\n  PAR j = 0 FOR " + count + "\n    PLACE c ON a\n")) ==
        "farm.top:7:23: error: more than 50000000 expression terms evaluated while expanding replicators");
}

TEST_CASE("error: arithmetic", "[topology][error]") {
  CHECK(error_of("VAL big IS #7FFFFFFF + 1 :\n") ==
        "farm.top:1:12: error: value 2147483648 is outside the INT32 range");
  CHECK(error_of("VAL z IS 4 / (2 - 2) :\n") == "farm.top:1:12: error: division by zero");
  CHECK(error_of("VAL z IS 4 \\ 0 :\n") == "farm.top:1:12: error: division by zero");
  CHECK(error_of("VAL o IS #7FFFFFFFFFFFFFFF + 1 :\n") ==
        "farm.top:1:28: error: integer overflow (the value does not fit in 64 bits)");
  CHECK(error_of("VAL o IS -(-#7FFFFFFFFFFFFFFF - 1) :\n") ==
        "farm.top:1:10: error: integer overflow (the value does not fit in 64 bits)");
  CHECK(error_of("VAL l IS 99999999999999999999 :\n") ==
        "farm.top:1:10: error: integer 99999999999999999999 does not fit in 64 bits");
  CHECK(error_of("VAL n IS " + std::string(64, '(') + "1" + std::string(64, ')') + " :\n") ==
        "farm.top:1:74: error: expression is nested too deeply (limit 64)");
}

TEST_CASE("error: unknown name in an expression", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR n\n  PLACE c ON a\n")) ==
        "farm.top:6:15: error: unknown name n in expression");
  CHECK(error_of(with_base("PAR i = 0 FOR 2\n  PLACE c[i] ON a\nPLACE d[i] ON a\n")) ==
        "farm.top:8:9: error: unknown name i in expression");
}

TEST_CASE("error: duplicate VAL or PARAM", "[topology][error]") {
  CHECK(error_of("VAL n IS 1 :\nVAL n IS 2 :\n") == "farm.top:2:5: error: VAL n is already defined at line 1");
  CHECK(error_of(with_base("PARAM x = 1\nPARAM x = 2\n")) == "farm.top:7:7: error: PARAM x is already set at line 6");
}

TEST_CASE("error: statement not allowed inside PAR", "[topology][error]") {
  CHECK(error_of(with_base("PAR i = 0 FOR 1\n  NODE c : T800\n")) ==
        "farm.top:7:3: error: NODE is not allowed inside PAR (only CONNECT, PLACE and PAR are)");
  CHECK(error_of(with_base("PAR i = 0 FOR 1\n  [2] NODE c : T800\n")) ==
        "farm.top:7:3: error: NODE is not allowed inside PAR (only CONNECT, PLACE and PAR are)");
  CHECK(error_of(with_base("PAR i = 0 FOR 1\n  VAL n IS 1 :\n")) ==
        "farm.top:7:3: error: VAL is not allowed inside PAR (only CONNECT, PLACE and PAR are)");
}

TEST_CASE("error: file cannot be opened or read", "[topology][error]") {
  try {
    load_topology("/nonexistent/dir/farm.top");
    FAIL("no error");
  } catch (const TopologyError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/dir/farm.top: error: cannot open file: No such file or directory");
    CHECK(e.where().line == 0);
  }
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    load_topology(dir);
    FAIL("no error");
  } catch (const TopologyError& e) {
    CHECK(std::string(e.what()) == dir + ": error: cannot read file: Is a directory");
  }
}

TEST_CASE("a link to the host's link adapter: CONNECT p[link][n] TO HOST, either way round", "[topology][host]") {
  const Topology t = parse_topology(with_base("CONNECT a[link][0] TO HOST SPEED 20\nCONNECT HOST TO b[link][3]\n"), "h.top");
  REQUIRE(t.connects.size() == 2);
  CHECK(t.connects[0].from.node == "a");
  CHECK(t.connects[0].from.link == 0);
  CHECK(t.connects[0].to.node == "HOST");
  CHECK(t.connects[0].to.link == 0);
  CHECK(t.connects[0].mbit_per_s == 20);
  CHECK(t.connects[1].from.node == "b");
  CHECK(t.connects[1].from.link == 3);
  CHECK(t.connects[1].mbit_per_s == 10);  // the default, as for any link
  REQUIRE(t.host_link("b") != nullptr);
  CHECK(t.host_link("b")->where.line == 7);
  CHECK(t.host_link("c") == nullptr);
}

TEST_CASE("error: HOST misused", "[topology][host][error]") {
  CHECK(error_of(with_base("CONNECT HOST TO HOST\n")) == "farm.top:6:17: error: HOST is connected to HOST; one end must be a processor's link");
  CHECK(error_of(with_base("CONNECT a[link][0] TO HOST\nCONNECT HOST TO a[link][0]\n")) ==
        "farm.top:7:17: error: link 0 of a is already connected at line 6");
  CHECK(error_of(with_base("CONNECT a[link][0] TO HOST SPEED 15\n")) ==
        "farm.top:6:34: error: link speed 15 Mbit/s is not supported (expected 5, 10 or 20)");
  CHECK_THAT(error_of("NODE HOST : T800\n"), Catch::Contains("1:6: error:") && Catch::Contains("keyword HOST"));
}
