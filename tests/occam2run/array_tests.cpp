// Arrays, subscripts, slices and abbreviations run from occam source: the elements worked out
// by hand, the cycles summed from docs/cost-model.md rows A1-A3 and "occam 2 programs"
// (Subscripts, Array assignment) and costed_array.hpp (abbreviations). An array of up to 8 bytes
// lies in the workspace (base `ldlp n`), a larger one in vector space (base `ldl n`, a pointer).
#include <catch2/catch.hpp>

#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// [4]INT v: (16 bytes: vector space, its pointer at slot 0) INT i, x: at 1 and 2; v[k] = 10 k
constexpr const char* kVector = "[4]INT v:\nINT i, x:\n";
constexpr const char* kFill = "SEQ k = 0 FOR 4\n  v[k] := k * 10\ni, x := 2, 7\n";
const std::int64_t lv = cyc(Instr::ldl, 0), li = cyc(Instr::ldl, 1), lx = cyc(Instr::ldl, 2);
// i; ldc 4; csub0; ldl v; wsub: the address of v[i], checked
const std::int64_t element = li + cyc(Instr::ldc, 4) + cyc(Instr::csub0) + lv + cyc(Instr::wsub);

}  // namespace

TEST_CASE("INT array element with a variable subscript is checked by csub0 and addressed by wsub") {
  check({"", kVector, kFill, "x := v[i]\n", print("x")}, "20 ", element + cyc(Instr::ldnl, 0) + cyc(Instr::stl, 2));
  check({"", kVector, kFill, "v[i] := x\n", print("v[2]")}, "7 ", lx + element + cyc(Instr::stnl, 0));
  CHECK(element + cyc(Instr::ldnl, 0) + cyc(Instr::stl, 2) == 13);  // A2: 13, 14
}

TEST_CASE("INT array element with a constant subscript is addressed directly") {
  check({"", kVector, kFill, "x := v[3]\n", print("x")}, "30 ", lv + cyc(Instr::ldnl, 3) + cyc(Instr::stl, 2));
  check({"", kVector, kFill, "v[3] := x\n", print("v[3]")}, "7 ", lx + lv + cyc(Instr::stnl, 3));
  // [2]INT u: 8 bytes, in the workspace at slots 0 and 1: u[1] is the local at slot 1 (A3: 3)
  const std::string decls = "[2]INT u:\nINT i, x:\n";
  const std::string fill = "u[0], u[1] := 4, 9\ni := 1\n";
  check({"", decls, fill, "x := u[1]\n", print("x")}, "9 ", cyc(Instr::ldl, 1) + cyc(Instr::stl, 3));
  // and a variable subscript of it: base ldlp u
  check({"", decls, fill, "x := u[i]\n", print("x")}, "9 ",
        cyc(Instr::ldl, 2) + cyc(Instr::ldc, 2) + cyc(Instr::csub0) + cyc(Instr::ldlp, 0) + cyc(Instr::wsub) + cyc(Instr::ldnl, 0) +
            cyc(Instr::stl, 3));
}

TEST_CASE("BYTE array element is addressed by bsub and read by lb and written by sb") {
  // [8]BYTE bs: in the workspace at slots 0 and 1; BYTE c: at 2; INT i: at 3
  const std::string decls = "[8]BYTE bs:\nBYTE c:\nINT i:\n";
  const std::string fill = "SEQ k = 0 FOR 8\n  bs[k] := BYTE (k + 65)\ni, c := 5, 'z'\n";
  const std::int64_t address = cyc(Instr::ldl, 3) + cyc(Instr::ldc, 8) + cyc(Instr::csub0) + cyc(Instr::ldlp, 0) + cyc(Instr::bsub);
  check({"", decls, fill, "c := bs[i]\n", print("INT c")}, "70 ", address + cyc(Instr::lb) + cyc(Instr::stl, 2));
  check({"", decls, fill, "bs[i] := c\n", print("INT bs[5]")}, "122 ", cyc(Instr::ldl, 2) + address + cyc(Instr::sb));
  // constant subscripts: adc k, or ldnlp k/4 for a whole word (A3: bs[3] := c is 9)
  check({"", decls, fill, "bs[3] := c\n", print("INT bs[3]")}, "122 ",
        cyc(Instr::ldl, 2) + cyc(Instr::ldlp, 0) + cyc(Instr::adc, 3) + cyc(Instr::sb));
  check({"", decls, fill, "c := bs[4]\n", print("INT c")}, "69 ",
        cyc(Instr::ldlp, 0) + cyc(Instr::ldnlp, 1) + cyc(Instr::lb) + cyc(Instr::stl, 2));
  CHECK(address + cyc(Instr::lb) + cyc(Instr::stl, 2) == 14);  // A1: 14, 15
}

TEST_CASE("Slices are a block move from an address with the start checked once") {
  // [8]INT v, w: pointers at 0 and 1; INT i, x: at 2 and 3
  const std::string decls = "[8]INT v, w:\nINT i, x:\n";
  const std::string fill = "SEQ k = 0 FOR 8\n  v[k] := k * 10\ni := 2\n";
  // from; base; wsub and one ldc n; csub0 ("occam 2 programs", Subscripts)
  const std::int64_t from_i = cyc(Instr::ldl, 2) + cyc(Instr::ldl, 0) + cyc(Instr::wsub) + cyc(Instr::ldc, 8) + cyc(Instr::csub0);
  // source; target; ldc bytes; move: 2w + 8 cycles (+ its pfix), w = 4 words
  const std::int64_t move16 = cyc(Instr::ldc, 16) + cyc(Instr::move_base) + 2 * 4;
  check({"", decls, fill, "[w FROM 0 FOR 4] := [v FROM i FOR 4]\n", print("w[0]") + print("w[1]") + print("w[2]") + print("w[3]")},
        "20 30 40 50 ", from_i + cyc(Instr::ldl, 1) + move16);
  // a slice abbreviated: its address in a new slot (4), then s[1] through it, ldl s; ldnl 1
  check({"", decls, fill, "[]INT s IS [v FROM i FOR 4]:\nx := s[1]\n", print("x")}, "30 ",
        from_i + cyc(Instr::stl, 4) + cyc(Instr::ldl, 4) + cyc(Instr::ldnl, 1) + cyc(Instr::stl, 3));
}

TEST_CASE("Array assignment of a whole array is a block move") {
  const std::string decls = "[8]INT v, w:\nINT i, x:\n";
  const std::string fill = "SEQ k = 0 FOR 8\n  v[k] := k * 10\n";
  check({"", decls, fill, "w := v\n", print("w[7]")}, "70 ", cyc(Instr::ldl, 0) + cyc(Instr::ldl, 1) + cyc(Instr::ldc, 32) + cyc(Instr::move_base) + 2 * 8);
}

TEST_CASE("Abbreviation of an element with a variable subscript stores its address and goes through it") {
  // y at slot 3, after v, i, x
  const std::int64_t y = 3;
  const std::string body = "INT y IS v[i]:\nSEQ\n  y := x\n  x := y + 1\n";
  check({"", kVector, kFill, body, print("x") + print("v[2]")}, "8 7 ",
        element + cyc(Instr::stl, y) +                                                     // y IS v[i]
            lx + cyc(Instr::ldl, y) + cyc(Instr::stnl, 0) +                                // y := x
            cyc(Instr::ldl, y) + cyc(Instr::ldnl, 0) + cyc(Instr::adc, 1) + cyc(Instr::stl, 2));  // x := y + 1
}

TEST_CASE("Abbreviation of a whole variable is a name and costs nothing") {
  check({"", kVector, kFill, "INT y IS x:\ny := 3\n", print("x")}, "3 ", cyc(Instr::ldc, 3) + cyc(Instr::stl, 2));
}

TEST_CASE("Abbreviation of an element with a constant subscript names the element") {
  check_value({"", kVector, kFill, "INT y IS v[2]:\ny := x\n", print("v[2]")}, "7 ");
}

// costed_array.hpp: `y IS a[k]` with a constant k "is just a name for the element (no code)",
// so y := x is `ldl x; ldl v; stnl 2` (6), not the element's address stored in a new slot
// (`ldl v; ldnlp 2; stl y`, 4) and written through (`ldl x; ldl y; stnl 0`, 6), 10, as the
// interpreter first charged it.
TEST_CASE("Abbreviation of an element with a constant subscript costs nothing") {
  check_cycles({"", kVector, kFill, "INT y IS v[2]:\ny := x\n", ""}, lx + lv + cyc(Instr::stnl, 2));
}

TEST_CASE("VAL abbreviation of a constant has its value and of an expression is its value in a new local and of a variable a name") {
  // [4]INT v: INT i, x, a, b: slots 0 to 4; a VAL that is not a constant at 5
  const std::string decls = "[4]INT v:\nINT i, x, a, b:\n";
  const std::string setup = "a, b := 7, 3\n";
  const std::int64_t la = cyc(Instr::ldl, 3), lb = cyc(Instr::ldl, 4), stl_x = cyc(Instr::stl, 2);
  check_value({"", decls, setup, "VAL INT k IS 10:\nx := a + k\n", print("x")}, "17 ");
  check({"", decls, setup, "VAL INT z IS a + b:\nx := z + z\n", print("x")}, "20 ",
        la + lb + cyc(Instr::add) + cyc(Instr::stl, 5) + cyc(Instr::ldl, 5) + cyc(Instr::ldl, 5) + cyc(Instr::add) + stl_x);
  // of a variable: a name for it, no code
  check({"", decls, setup, "VAL INT z IS a:\nx := z + 1\n", print("x")}, "8 ", la + cyc(Instr::adc, 1) + stl_x);
}

// A folded VAL's declaration is no code ("a VAL of a constant is a constant in the code",
// docs/cost-model.md "occam 2 programs"), so x := a + k is `ldl a; adc 10; stl x` (4). (The
// interpreter once charged the constant's `ldc 10` where the VAL is declared: 5.)
TEST_CASE("VAL abbreviation of a constant is folded and its declaration costs nothing") {
  check_cycles({"", "[4]INT v:\nINT i, x, a, b:\n", "a, b := 7, 3\n", "VAL INT k IS 10:\nx := a + k\n", ""},
               cyc(Instr::ldl, 3) + cyc(Instr::adc, 10) + cyc(Instr::stl, 2));
}

namespace {
const std::string kValDecls = "[4]INT v:\nINT i, x, a, b:\n";
const std::string kValFill = "SEQ k = 0 FOR 4\n  v[k] := k * 10\ni := 2\n";
}  // namespace

TEST_CASE("VAL abbreviation of an element with a variable subscript has the element's value") {
  check_value({"", kValDecls, kValFill, "VAL INT e IS v[i]:\nx := e + e\n", print("x")}, "40 ");
}

// costed_array.hpp: `VAL INT z IS a[i]:` is z := a[i] (occ21 copies the value to a local):
// `...; wsub; ldnl 0; stl e` (13), then each use `ldl e`: 13 + 6 = 19 (not the element's address
// kept, `...; wsub; stl e`, 11, and read through at each use, `ldl e; ldnl 0`: 21, as the
// interpreter first charged it).
TEST_CASE("VAL abbreviation of an element with a variable subscript copies the element to a local") {
  // e at slot 5, after v, i, x, a, b
  const std::int64_t copy = element + cyc(Instr::ldnl, 0) + cyc(Instr::stl, 5);
  check_cycles({"", kValDecls, kValFill, "VAL INT e IS v[i]:\nx := e + e\n", ""},
               copy + cyc(Instr::ldl, 5) + cyc(Instr::ldl, 5) + cyc(Instr::add) + cyc(Instr::stl, 2));
}
