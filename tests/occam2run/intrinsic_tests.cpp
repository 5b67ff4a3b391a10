// The predefined routines occ21 compiles inline, run from occam source: each value worked out
// by hand from the occam 2 Reference Manual's definition (appendix K: unsigned double-length
// arithmetic), each sequence the one `occ21-asm` prints for a one-routine program (its cycles
// summed here from cost_table.hpp), and their run-time errors.
#include <catch2/catch.hpp>

#include "emulator/occam2/front_end.hpp"
#include "emulator/occam2run/interpreter.hpp"
#include "program_run.hpp"

using namespace occam2run_test;

namespace {

// INT x, y, z, a, b, c: slots 0 to 5 in declaration order. A temporary takes the slot after
// the locals; under 16 it needs no prefix, so `stl t` is 1 cycle and `ldl t` 2 like slot 6.
constexpr const char* kInts = "INT x, y, z, a, b, c:\n";
constexpr std::int64_t x = 0, y = 1, z = 2, a = 3, b = 4, c = 5, t = 6;
constexpr const char* kMain = "PROC main (CHAN OF BYTE keyboard, screen, error)\n";  // line 1

std::int64_t ldl(std::int64_t slot) { return cyc(Instr::ldl, slot); }
std::int64_t stl(std::int64_t slot) { return cyc(Instr::stl, slot); }
// lshl/lshr by n places: the row's n = 0 cost, then n more below 32 places, n - 31 from 32
// (T4NB: n + 3 and n - 28, each + pfix)
std::int64_t long_shift(Instr i, std::int64_t n) { return cyc(i) + (n < 32 ? n : n - 31); }
// ldc n; fpentry; op
std::int64_t selector(Instr op) { return static_cast<std::int64_t>(t800emu::t800::selector_cost(op).cycles()); }

void check_failure(const std::string& body, const std::string& failure) {
  check_failure_of(std::string(kMain) + body + ":\n", failure);
}

}  // namespace

TEST_CASE("LONGADD and LONGSUB are ladd and lsub, signed and checked, the carry's bit 0 taken") {
  // occ21-asm: `ldl c; ldl b; ldl a; ladd` and `ldl c; ldl a; ldl b; lsub`
  const std::int64_t loads = ldl(c) + ldl(b) + ldl(a);
  // 1000000000 + 1000000000 + (3 /\ 1) = 2000000001
  check({"", kInts, "a, b, c := 1000000000, 1000000000, 3\n", "x := LONGADD (a, b, c)\n", print("x")}, "2000000001 ",
        loads + cyc(Instr::ladd) + stl(x));
  // 10 - 3 - 1 = 6; -5 - 7 - 0 = -12
  check({"", kInts, "a, b, c := 10, 3, 1\n", "x := LONGSUB (a, b, c)\n", print("x")}, "6 ", loads + cyc(Instr::lsub) + stl(x));
  check({"", kInts, "a, b, c := -5, 7, 2\n", "x := LONGSUB (a, b, c)\n", print("x")}, "-12 ", loads + cyc(Instr::lsub) + stl(x));
  // three operand expressions: the one loaded last (a + b, needing two registers with two
  // taken) first into a temporary (occ21-asm on LONGADD (a + b, b * c, c - a)):
  // `a; b; add; stl t; c; a; sub; b; c; mul; ldl t; ladd`. 3 + 2 = 5; 2 * 7 = 14; 7 - 3 = 4,
  // bit 0 clear: 19
  check({"", kInts, "a, b, c := 3, 2, 7\n", "x := LONGADD (a + b, b * c, c - a)\n", print("x")}, "19 ",
        ldl(a) + ldl(b) + cyc(Instr::add) + stl(t) + ldl(c) + ldl(a) + cyc(Instr::sub) + ldl(b) + ldl(c) + cyc(Instr::mul) + ldl(t) +
            cyc(Instr::ladd) + stl(x));
}

TEST_CASE("LONGSUM, LONGDIFF and LONGPROD are lsum, ldiff and lmul with both words of the result stored") {
  const std::int64_t loads = ldl(c) + ldl(b) + ldl(a), stores = stl(y) + stl(x);
  // #FFFFFFFF + 1 + 1 = 2^32 + 1: carry 1, sum 1
  check({"", kInts, "a, b, c := -1, 1, 1\n", "x, y := LONGSUM (a, b, c)\n", print("x") + print("y")}, "1 1 ",
        loads + cyc(Instr::lsum) + stores);
  // 0 - 1 - 0 = -1 modulo 2^32 with a borrow; 5 - 3 - 1 = 1, none
  check({"", kInts, "a, b, c := 0, 1, 0\n", "x, y := LONGDIFF (a, b, c)\n", print("x") + print("y")}, "1 -1 ",
        loads + cyc(Instr::ldiff) + stores);
  check({"", kInts, "a, b, c := 5, 3, 1\n", "x, y := LONGDIFF (a, b, c)\n", print("x") + print("y")}, "0 1 ",
        loads + cyc(Instr::ldiff) + stores);
  // 65536 * 65536 + 5 = 2^32 + 5: hi 1, lo 5
  check({"", kInts, "a, b, c := 65536, 65536, 5\n", "x, y := LONGPROD (a, b, c)\n", print("x") + print("y")}, "1 5 ",
        loads + cyc(Instr::lmul) + stores);
  // unsigned: (2^32 - 1)^2 + (2^32 - 1) = 2^64 - 2^32: hi #FFFFFFFF (-1), lo 0
  check({"", kInts, "a, b, c := -1, -1, -1\n", "x, y := LONGPROD (a, b, c)\n", print("x") + print("y")}, "-1 0 ",
        loads + cyc(Instr::lmul) + stores);
  // a constant carry: `ldc 0; ldl b; ldl a; lmul`. 7 * 6 = 42
  check({"", kInts, "a, b := 7, 6\n", "x, y := LONGPROD (a, b, 0)\n", print("x") + print("y")}, "0 42 ",
        cyc(Instr::ldc, 0) + ldl(b) + ldl(a) + cyc(Instr::lmul) + stores);
}

TEST_CASE("LONGDIV is ldiv of the double word by the divisor, quotient and remainder") {
  // occ21-asm: `ldl a; ldl b; ldl c; ldiv`. (1, 0) is 2^32 = 4294967296 = 3 * 1431655765 + 1
  check({"", kInts, "a, b, c := 1, 0, 3\n", "x, y := LONGDIV (a, b, c)\n", print("x") + print("y")}, "1431655765 1 ",
        ldl(a) + ldl(b) + ldl(c) + cyc(Instr::ldiv) + stl(y) + stl(x));
  // unsigned: (0, #FFFFFFFF) / 16 = 268435455 remainder 15
  check({"", kInts, "a, b, c := 0, -1, 16\n", "x, y := LONGDIV (a, b, c)\n", print("x") + print("y")}, "268435455 15 ",
        ldl(a) + ldl(b) + ldl(c) + cyc(Instr::ldiv) + stl(y) + stl(x));
}

TEST_CASE("SHIFTRIGHT and SHIFTLEFT are lshr and lshl, their time the count") {
  const std::int64_t loads = ldl(a) + ldl(b) + ldl(c), stores = stl(y) + stl(x);
  // (1, 0) = 2^32, >> 4 = 2^28: hi 0, lo 268435456; lshr 4: 4 + 3 + pfix
  check({"", kInts, "a, b, c := 1, 0, 4\n", "x, y := SHIFTRIGHT (a, b, c)\n", print("x") + print("y")}, "0 268435456 ",
        loads + long_shift(Instr::lshr_base, 4) + stores);
  CHECK(long_shift(Instr::lshr_base, 4) == 4 + 3 + 1);
  // (256, 0) = 2^40, >> 36 = 16; 36 places: 36 - 28 + pfix = 9 cycles
  check({"", kInts, "a, b, c := 256, 0, 36\n", "x, y := SHIFTRIGHT (a, b, c)\n", print("x") + print("y")}, "0 16 ",
        loads + long_shift(Instr::lshr_base, 36) + stores);
  CHECK(long_shift(Instr::lshr_base, 36) == 36 - 28 + 1);
  // (0, #80000001) << 1 = 2^32 + 2: hi 1, lo 2
  check({"", kInts, "a, b, c := 0, #80000001, 1\n", "x, y := SHIFTLEFT (a, b, c)\n", print("x") + print("y")}, "1 2 ",
        loads + long_shift(Instr::lshl_base, 1) + stores);
  // a constant count: `ldl a; ldl b; ldc 3; lshr`. (0, 64) >> 3 = 8
  check({"", kInts, "a, b := 0, 64\n", "x, y := SHIFTRIGHT (a, b, 3)\n", print("x") + print("y")}, "0 8 ",
        ldl(a) + ldl(b) + cyc(Instr::ldc, 3) + long_shift(Instr::lshr_base, 3) + stores);
}

TEST_CASE("NORMALISE is norm: shifted left until the top bit is set, 64 places for zero") {
  // occ21-asm: `ldl a; ldl b; norm; stl z; stl y; stl x`. (0, 1): 63 places, hi #80000000
  // (MOSTNEG INT), lo 0; norm 63: 63 - 26 + pfix = 38 cycles
  const std::int64_t norm63 = cyc(Instr::norm_base) + (63 - 31);
  CHECK(norm63 == 63 - 26 + 1);
  check({"", kInts, "a, b := 0, 1\n", "x, y, z := NORMALISE (a, b)\n", print("x") + print("y") + print("z")}, "63 -2147483648 0 ",
        ldl(a) + ldl(b) + norm63 + stl(z) + stl(y) + stl(x));
  // (1, 0): 31 places: hi #80000000; norm 31: 31 + 5 + pfix
  check({"", kInts, "a, b := 1, 0\n", "x, y, z := NORMALISE (a, b)\n", print("x") + print("y") + print("z")}, "31 -2147483648 0 ",
        ldl(a) + ldl(b) + cyc(Instr::norm_base) + 31 + stl(z) + stl(y) + stl(x));
  check({"", kInts, "a, b := 0, 0\n", "x, y, z := NORMALISE (a, b)\n", print("x") + print("y") + print("z")}, "64 0 0 ",
        ldl(a) + ldl(b) + cyc(Instr::norm_zero) + stl(z) + stl(y) + stl(x));
}

TEST_CASE("ASHIFTRIGHT and ASHIFTLEFT widen with xdble and shift the double word, the left one checked by csngl") {
  // a variable count checked into 0..32 first, kept in a temporary (occ21-asm):
  // `ldl b; ldc 33; csub0; stl t; ldl a; xdble; ldl t; lshr`. -64 >> 3 = -8
  const std::int64_t count = ldl(b) + cyc(Instr::ldc, 33) + cyc(Instr::csub0) + stl(t);
  check({"", kInts, "a, b := -64, 3\n", "x := ASHIFTRIGHT (a, b)\n", print("x")}, "-8 ",
        count + ldl(a) + cyc(Instr::xdble) + ldl(t) + long_shift(Instr::lshr_base, 3) + stl(x));
  // 32 places: the sign word
  check({"", kInts, "a, b := -5, 32\n", "x := ASHIFTRIGHT (a, b)\n", print("x")}, "-1 ",
        count + ldl(a) + cyc(Instr::xdble) + ldl(t) + long_shift(Instr::lshr_base, 32) + stl(x));
  // a constant count: `ldl a; xdble; ldc 3; lshr` and `ldl a; xdble; ldc 3; lshl; csngl`
  check({"", kInts, "a := 100\n", "x := ASHIFTRIGHT (a, 3)\n", print("x")}, "12 ",
        ldl(a) + cyc(Instr::xdble) + cyc(Instr::ldc, 3) + long_shift(Instr::lshr_base, 3) + stl(x));
  check({"", kInts, "a := 5\n", "x := ASHIFTLEFT (a, 3)\n", print("x")}, "40 ",
        ldl(a) + cyc(Instr::xdble) + cyc(Instr::ldc, 3) + long_shift(Instr::lshl_base, 3) + cyc(Instr::csngl) + stl(x));
  // -1 * 2^31 = MOSTNEG INT, still a word
  check({"", kInts, "a, b := -1, 31\n", "x := ASHIFTLEFT (a, b)\n", print("x")}, "-2147483648 ",
        count + ldl(a) + cyc(Instr::xdble) + ldl(t) + long_shift(Instr::lshl_base, 31) + cyc(Instr::csngl) + stl(x));
}

TEST_CASE("ROTATERIGHT and ROTATELEFT shift a double word made of the argument") {
  // occ21-asm: `ldl a; ldl b; ldc 33; csub0; ldl a; rev; lshr` and `ldc 0; ldl b; ldc 33;
  // csub0; ldl a; rev; lshl; or`. 1 rotated right by 1: #80000000; #80000000 left by 1: 1
  const std::int64_t count = ldl(b) + cyc(Instr::ldc, 33) + cyc(Instr::csub0);
  check({"", kInts, "a, b := 1, 1\n", "x := ROTATERIGHT (a, b)\n", print("x")}, "-2147483648 ",
        ldl(a) + count + ldl(a) + cyc(Instr::rev) + long_shift(Instr::lshr_base, 1) + stl(x));
  check({"", kInts, "a, b := #80000000, 1\n", "x := ROTATELEFT (a, b)\n", print("x")}, "1 ",
        cyc(Instr::ldc, 0) + count + ldl(a) + cyc(Instr::rev) + long_shift(Instr::lshl_base, 1) + cyc(Instr::or_) + stl(x));
  // constant counts: `ldl a; ldl a; ldc 4; lshr` and `ldc 0; ldl a; ldc 4; lshl; or`.
  // #12345678 right by 4 = #81234567 = 2166572391 - 2^32 = -2128394905; left by 4 = #23456781
  // = 591751041
  check({"", kInts, "a := #12345678\n", "x := ROTATERIGHT (a, 4)\n", print("x")}, "-2128394905 ",
        ldl(a) + ldl(a) + cyc(Instr::ldc, 4) + long_shift(Instr::lshr_base, 4) + stl(x));
  check({"", kInts, "a := #12345678\n", "x := ROTATELEFT (a, 4)\n", print("x")}, "591751041 ",
        cyc(Instr::ldc, 0) + ldl(a) + cyc(Instr::ldc, 4) + long_shift(Instr::lshl_base, 4) + cyc(Instr::or_) + stl(x));
  // an expression is evaluated once (occ21-asm on ROTATERIGHT (a + c, b) and ROTATELEFT):
  // `a; c; add; b; ldc 33; csub0; ldc 0; rev; lshr; or` ((x, 0) shifted right, its words or-ed)
  // and `b; ldc 33; csub0; stl t; ldc 0; a; c; add; ldl t; lshl; or`. 1 + 1 = 2: right by 1 is
  // 1, left by 1 is 4; by a constant, `a; c; add; dup; ldc 1; lshr`
  const std::int64_t sum = ldl(a) + ldl(c) + cyc(Instr::add);
  check({"", kInts, "a, b, c := 1, 1, 1\n", "x := ROTATERIGHT (a + c, b)\n", print("x")}, "1 ",
        sum + count + cyc(Instr::ldc, 0) + cyc(Instr::rev) + long_shift(Instr::lshr_base, 1) + cyc(Instr::or_) + stl(x));
  check({"", kInts, "a, b, c := 1, 1, 1\n", "x := ROTATELEFT (a + c, b)\n", print("x")}, "4 ",
        count + stl(t) + cyc(Instr::ldc, 0) + sum + ldl(t) + long_shift(Instr::lshl_base, 1) + cyc(Instr::or_) + stl(x));
  check({"", kInts, "a, c := 1, 1\n", "x := ROTATERIGHT (a + c, 1)\n", print("x")}, "1 ",
        sum + cyc(Instr::dup) + cyc(Instr::ldc, 1) + long_shift(Instr::lshr_base, 1) + stl(x));
}

TEST_CASE("FRACMUL is fmul: the product of two fractions of 2^31, rounded to nearest even") {
  // occ21-asm: `ldl b; ldl a; fmul`. 0.5 * 0.5 = 0.25: #40000000 * #40000000 / 2^31 = #20000000
  const std::int64_t code = ldl(b) + ldl(a) + cyc(Instr::fmul) + stl(x);
  check({"", kInts, "a, b := #40000000, #40000000\n", "x := FRACMUL (a, b)\n", print("x")}, "536870912 ", code);
  // ties: 1 * 2^30 / 2^31 = 0.5 -> 0 (even); 3 * 2^30 / 2^31 = 1.5 -> 2; -1 * 2^30 / 2^31 =
  // -0.5 -> 0 (even)
  check({"", kInts, "a, b := 1, #40000000\n", "x := FRACMUL (a, b)\n", print("x")}, "0 ", code);
  check({"", kInts, "a, b := 3, #40000000\n", "x := FRACMUL (a, b)\n", print("x")}, "2 ", code);
  check({"", kInts, "a, b := -1, #40000000\n", "x := FRACMUL (a, b)\n", print("x")}, "0 ", code);
  // -1.0 * 0.5 = -0.5: MOSTNEG INT * 2^30 / 2^31 = -2^30
  check({"", kInts, "a, b := MOSTNEG INT, #40000000\n", "x := FRACMUL (a, b)\n", print("x")}, "-1073741824 ", code);
  CHECK(cyc(Instr::fmul) == 35 + 1);  // the rounding figure of t800-timing.md §2b, + pfix
}

TEST_CASE("REAL MULBY2, DIVBY2 and FPINT are fpumulby2, fpudivby2 and fpint on the loaded value") {
  // REAL32 r, s: slots 0, 1; occ21-asm: `ldlp r; fpldnlsn; fpumulby2; ldlp s; fpchkerr; fpstnlsn`
  const std::string decls = "REAL32 r, s:\nREAL64 d, e:\n";  // d at 2, e at 4
  const std::int64_t lr = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn), ld = cyc(Instr::ldlp, 2) + cyc(Instr::fpldnldb);
  const std::int64_t store_s = cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr);
  const std::int64_t store_e = cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr);
  const std::string shown_s = print("INT ROUND (s * 1000.0(REAL32))"), shown_e = print("INT ROUND (e * 1000.0(REAL64))");
  check({"", decls, "r := 1.5(REAL32)\n", "s := MULBY2 (r)\n", shown_s}, "3000 ", lr + selector(Instr::fpumulby2) + store_s);
  check({"", decls, "r := 1.5(REAL32)\n", "s := DIVBY2 (r)\n", shown_s}, "750 ", lr + selector(Instr::fpudivby2) + store_s);
  check({"", decls, "d := 1.5(REAL64)\n", "e := DMULBY2 (d)\n", shown_e}, "3000 ", ld + selector(Instr::fpumulby2) + store_e);
  check({"", decls, "d := 1.5(REAL64)\n", "e := DDIVBY2 (d)\n", shown_e}, "750 ", ld + selector(Instr::fpudivby2) + store_e);
  // to the nearest integral value, ties to even: 2.5 -> 2.0, -3.7 -> -4.0
  check({"", decls, "r := 2.5(REAL32)\n", "s := FPINT (r)\n", shown_s}, "2000 ", lr + cyc(Instr::fpint) + store_s);
  check({"", decls, "d := -3.7(REAL64)\n", "e := DFPINT (d)\n", shown_e}, "-4000 ", ld + cyc(Instr::fpint) + store_e);
}

TEST_CASE("REAL ISNAN, NOTFINITE and ORDERED are fpnan, fpnotfinite and fpordered, the answer in A") {
  // REAL32 r, s at 0, 1; REAL64 d, e at 2, 4; BOOL p at 6. occ21-asm: `ldlp r; fpldnlsn;
  // fpnan; stl p`; ORDERED: `ldlp r; fpldnlsn; ldlp s; fpldnlsn; fpordered; stl p`
  const std::string decls = "REAL32 r, s:\nREAL64 d, e:\nBOOL p:\n";
  const std::int64_t lr = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn), ls = cyc(Instr::ldlp, 1) + cyc(Instr::fpldnlsn);
  const std::int64_t ld = cyc(Instr::ldlp, 2) + cyc(Instr::fpldnldb), le = cyc(Instr::ldlp, 4) + cyc(Instr::fpldnldb);
  const std::int64_t stl_p = stl(6);
  const std::string shown = print("INT p");
  check({"", decls, "r := 1.5(REAL32)\n", "p := ISNAN (r)\n", shown}, "0 ", lr + cyc(Instr::fpnan) + stl_p);
  check({"", decls, "d := 1.5(REAL64)\n", "p := DNOTFINITE (d)\n", shown}, "0 ", ld + cyc(Instr::fpnotfinite) + stl_p);
  check({"", decls, "r, s := 1.5(REAL32), 2.0(REAL32)\n", "p := ORDERED (r, s)\n", shown}, "1 ",
        lr + ls + cyc(Instr::fpordered) + stl_p);
  check({"", decls, "d, e := 1.5(REAL64), 2.0(REAL64)\n", "p := DORDERED (d, e)\n", shown}, "1 ",
        ld + le + cyc(Instr::fpordered) + stl_p);
  // a NaN and an infinity from their bit patterns (a REAL32 retyping INT n at slot 0, BOOL p
  // at 1): #7FC00000 is a quiet NaN, #7F800000 is +infinity (IEEE 754 single)
  const std::string bits = "INT n:\nREAL32 q RETYPES n:\nBOOL p:\n";
  const std::int64_t lq = cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn);
  check({"", bits, "n := #7FC00000\n", "p := ISNAN (q)\n", shown}, "1 ", lq + cyc(Instr::fpnan) + stl(1));
  check({"", bits, "n := #7FC00000\n", "p := NOTFINITE (q)\n", shown}, "1 ", lq + cyc(Instr::fpnotfinite) + stl(1));
  check({"", bits, "n := #7F800000\n", "p := ISNAN (q)\n", shown}, "0 ", lq + cyc(Instr::fpnan) + stl(1));
  check({"", bits, "n := #7F800000\n", "p := NOTFINITE (q)\n", shown}, "1 ", lq + cyc(Instr::fpnotfinite) + stl(1));
  check({"", bits, "n := #7FC00000\n", "p := ORDERED (q, q)\n", shown}, "0 ", lq + lq + cyc(Instr::fpordered) + stl(1));
}

TEST_CASE("REAL MINUSX flips the sign bit with integer code, no FPU operation") {
  // occ21-asm: REAL32 `ldl r; mint; xor; stl t`, then t loaded and stored: `ldlp t; fpldnlsn;
  // ldlp s; fpstnlsn`. occ21 leaves out the fpchkerr after a bare load; the store here keeps
  // it (2 cycles over occ21, docs/cost-model.md). 1.5 -> -1.5; REAL64 d, e at 2, 4, t at 6
  const std::string decls = "REAL32 r, s:\nREAL64 d, e:\n";
  const std::int64_t flip = cyc(Instr::mint) + cyc(Instr::xor_);
  check({"", decls, "r := 1.5(REAL32)\n", "s := MINUSX (r)\n", print("INT ROUND (s * 1000.0(REAL32))")}, "-1500 ",
        ldl(0) + flip + stl(t) + cyc(Instr::ldlp, t) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 1) + cyc(Instr::fpstnlsn) +
            cyc(Instr::fpchkerr));
  // an expression: stored from the FPU first, `r; s; fpldnladdsn; ldlp t; fpchkerr; fpstnlsn;
  // ldl t; mint; xor; stl t` (occ21-asm on MINUSX (a + b)). 1.5 + 1.5 = 3 -> -3
  check({"", decls, "r, s := 1.5(REAL32), 1.5(REAL32)\n", "s := MINUSX (r + s)\n", print("INT ROUND (s * 1000.0(REAL32))")}, "-3000 ",
        cyc(Instr::ldlp, 0) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 1) + cyc(Instr::fpldnladdsn) + cyc(Instr::ldlp, t) + cyc(Instr::fpchkerr) +
            cyc(Instr::fpstnlsn) + ldl(t) + flip + stl(t) + cyc(Instr::ldlp, t) + cyc(Instr::fpldnlsn) + cyc(Instr::ldlp, 1) +
            cyc(Instr::fpstnlsn) + cyc(Instr::fpchkerr));
  // REAL64: `ldl d; stl t; ldl d+1; stl t+1; ldl t+1; mint; xor; stl t+1; ldlp t; fpldnldb; ldlp e; fpstnldb`
  check({"", decls, "d := -2.25(REAL64)\n", "e := DMINUSX (d)\n", print("INT ROUND (e * 1000.0(REAL64))")}, "2250 ",
        ldl(2) + stl(t) + ldl(3) + stl(t + 1) + ldl(t + 1) + flip + stl(t + 1) + cyc(Instr::ldlp, t) + cyc(Instr::fpldnldb) +
            cyc(Instr::ldlp, 4) + cyc(Instr::fpstnldb) + cyc(Instr::fpchkerr));
}

TEST_CASE("Run-time error: LONGADD, LONGSUB, ASHIFTLEFT and FRACMUL overflow, LONGDIV's quotient too wide") {
  check_failure("  INT a, b, x:\n"                 // 2
                "  SEQ\n"                          // 3
                "    a, b := MOSTPOS INT, 0\n"     // 4
                "    x := LONGADD (a, b, 1)\n",    // 5
                "t.occ:5:5: run-time error: LONGADD arithmetic overflow");
  check_failure("  INT a, b, x:\n"
                "  SEQ\n"
                "    a, b := MOSTNEG INT, 0\n"
                "    x := LONGSUB (a, b, 1)\n",
                "t.occ:5:5: run-time error: LONGSUB arithmetic overflow");
  check_failure("  INT a, x:\n"
                "  SEQ\n"
                "    a := #40000000\n"
                "    x := ASHIFTLEFT (a, 1)\n",
                "t.occ:5:5: run-time error: ASHIFTLEFT arithmetic overflow");
  check_failure("  INT a, x:\n"
                "  SEQ\n"
                "    a := MOSTNEG INT\n"
                "    x := FRACMUL (a, a)\n",
                "t.occ:5:5: run-time error: FRACMUL arithmetic overflow");
  // (3, 0) / 3: the quotient 2^32 needs two words; a zero divisor likewise
  check_failure("  INT a, b, q, r:\n"
                "  SEQ\n"
                "    a, b := 3, 0\n"
                "    q, r := LONGDIV (a, b, 3)\n",
                "t.occ:5:5: run-time error: LONGDIV quotient overflow");
  check_failure("  INT a, b, q, r:\n"
                "  SEQ\n"
                "    a, b := 0, 7\n"
                "    q, r := LONGDIV (a, b, 0)\n",
                "t.occ:5:5: run-time error: LONGDIV quotient overflow");
  // a variable count outside 0..32 fails its csub0
  check_failure("  INT a, n, x:\n"
                "  SEQ\n"
                "    a, n := 1, 33\n"
                "    x := ROTATELEFT (a, n)\n",
                "t.occ:5:5: run-time error: shift count out of range");
}

TEST_CASE("DSCALEB, a library call in occ21, is refused before the run, saying so") {
  for (const std::string call : {"DSCALEB (d, 2)"}) {
    const std::string name = call.substr(0, call.find(' '));
    const bool single = name[0] != 'D';
    t800emu::occam2::Compilation c = t800emu::occam2::compile_text(
        "t.occ", std::string(kMain) + "  REAL32 r:\n  REAL64 d:\n  SEQ\n    r, d := 1.0(REAL32), 1.0(REAL64)\n    " +
                     (single ? "r" : "d") + " := " + call + "\n:\n");
    INFO(call);
    CHECK_THROWS_WITH(t800emu::occam2run::Interpreter{c},
                      Catch::Contains(name + " is not costed yet (occ21 calls its library routine, not inline code)"));
  }
}
