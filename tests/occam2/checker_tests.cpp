// The checker: the type of every expression, constants, calls, protocols and the usage rules.
// Expected types and values are worked out by hand from the occam 2 Reference Manual.
#include <catch2/catch.hpp>

#include "tests/occam2/support.hpp"

using namespace occam2_test;
using t800emu::occam2::types::Prim;

namespace {
// The value expression of the last assignment `x := e` in `main`'s body after checking.
const Expr& assigned(const Compilation& c) {
  const Process* p = c.program.specs.back()->body.get();
  while (p->kind == ProcessKind::Scoped) p = p->body[0].get();
  return *p->values.at(0);
}
bool ok(const std::string& text) { return failure(text).message.empty(); }
}  // namespace

TEST_CASE("literals take the type their context wants and keep their range") {
  const Compilation c = checked(in_proc("  BYTE b:\n  b := 255\n"));
  CHECK(assigned(c).type.prim == Prim::Byte);
  CHECK(*assigned(c).constant == 255);
  const Compilation h = checked(in_proc("  INT x:\n  x := #FFFFFFFF\n"));
  CHECK(*assigned(h).constant == -1);  // a bit pattern: 32 ones
  const Compilation r = checked(in_proc("  REAL64 r:\n  r := 2.5\n"));
  CHECK(assigned(r).type.prim == Prim::Real64);
  CHECK(failure(in_proc("  INT16 x:\n  x := 32768\n")).error_class == ErrorClass::Type);
  CHECK(ok(in_proc("  INT16 x:\n  x := 32767\n")));
}

TEST_CASE("constants fold through VAL abbreviations and SIZE and MOSTNEG") {
  const Compilation c = checked(in_proc("  VAL INT n IS 6:\n  [n * 2]INT a:\n  INT x:\n  x := (SIZE a) + (INT (MOSTNEG INT16))\n"));
  // 12 + (-32768), by hand
  CHECK(*assigned(c).constant == 12 - 32768);
  const Compilation m = checked(in_proc("  INT x:\n  x := (MOSTPOS INT) PLUS 1\n"));
  CHECK(*assigned(m).constant == -2147483647 - 1);  // modulo: wraps to MOSTNEG INT
  CHECK(failure(in_proc("  INT x:\n  x := (MOSTPOS INT) + 1\n")).error_class == ErrorClass::Type);  // + is checked
}

TEST_CASE("occam has no implicit conversions: INT + REAL32 is an error, a conversion mends it") {
  const Failure f = failure(in_proc("  INT i:\n  REAL32 r:\n  r := r + i\n"));
  CHECK(f.error_class == ErrorClass::Type);
  CHECK(f.message == "t.occ:4:10: error: the operands of '+' are REAL32 and INT, expected the same type (occam has no implicit conversions)");
  CHECK(ok(in_proc("  INT i:\n  REAL32 r:\n  r := r + (REAL32 ROUND i)\n")));
  CHECK(ok(in_proc("  REAL32 r:\n  REAL64 d:\n  d := REAL64 r\n")));  // exact: no mode
  CHECK(failure(in_proc("  INT i:\n  INT16 s:\n  i := INT ROUND s\n")).error_class == ErrorClass::Type);
}

TEST_CASE("comparisons give BOOL, AND and OR need BOOL, shifts take an INT count") {
  const Compilation c = checked(in_proc("  BOOL b:\n  b := 1.0(REAL32) < 2.0(REAL32)\n"));
  CHECK(assigned(c).type.prim == Prim::Bool);
  CHECK(ok(in_proc("  BYTE x:\n  x := x << 2\n")));
  CHECK(failure(in_proc("  INT x:\n  x := x AND x\n")).error_class == ErrorClass::Type);
  CHECK(failure(in_proc("  REAL32 x:\n  x := x PLUS x\n")).error_class == ErrorClass::Type);  // modulo ops: integers only
}

TEST_CASE("arrays: subscripts, slices and SIZE have the element's, the slice's and INT's types") {
  const Compilation c = checked(in_proc("  [4][3]REAL32 m:\n  [2][3]REAL32 part:\n  part := [m FROM 1 FOR 2]\n"));
  CHECK(assigned(c).type.dims == std::vector<std::int64_t>{2, 3});
  CHECK(failure(in_proc("  [4]INT a:\n  [3]INT b:\n  b := [a FROM 2 FOR 3]\n")).error_class == ErrorClass::Type);  // 2+3 > 4
  CHECK(ok(in_proc("  [4]INT a:\n  a[3] := SIZE a\n")));
}

TEST_CASE("calls are checked against the PROC's and FUNCTION's parameters") {
  const std::string defs = "PROC p (VAL INT a, INT b, CHAN OF INT c, []BYTE s)\n  SKIP\n:\n";
  CHECK(ok(defs + in_proc("  INT x:\n  CHAN OF INT c:\n  [5]BYTE s:\n  p (1, x, c, s)\n")));
  CHECK(failure(defs + in_proc("  INT x:\n  CHAN OF INT c:\n  [5]INT s:\n  p (1, x, c, s)\n")).error_class == ErrorClass::Type);
  CHECK(failure(defs + in_proc("  VAL INT x IS 2:\n  CHAN OF INT c:\n  [5]BYTE s:\n  p (1, x, c, s)\n")).error_class ==
        ErrorClass::Usage);
  const Compilation f = checked("INT, INT FUNCTION two (VAL INT x)\n  VALOF\n    SKIP\n    RESULT x, x + 1\n:\n" +
                                in_proc("  INT a, b:\n  a, b := two (1)\n"));
  CHECK(assigned(f).results.size() == 2);
  CHECK(ok(in_proc("  REAL32 x:\n  REAL64 y:\n  SEQ\n    x := SIN (x)\n    y := DCOS (DSQRT (y))\n")));
  CHECK(failure(in_proc("  REAL32 x:\n  x := DSIN (x)\n")).error_class == ErrorClass::Type);  // DSIN is REAL64
}

TEST_CASE("protocols: sequential, counted and tagged items are checked at ! and ?") {
  const std::string defs = "PROTOCOL P IS INT; REAL32:\nPROTOCOL S IS BYTE::[]BYTE:\nPROTOCOL T\n  CASE\n    go; INT\n    halt\n:\n";
  CHECK(ok(defs + in_proc("  CHAN OF P p:\n  CHAN OF S s:\n  CHAN OF T t:\n  [8]BYTE buf:\n  BYTE n:\n  PAR\n    p ! 1; 2.0(REAL32)\n"
                          "    s ! 3 :: \"abc\"\n    SEQ\n      t ! go; 4\n      t ! halt\n    s ? n :: buf\n")));
  CHECK(failure(defs + in_proc("  CHAN OF P p:\n  p ! 2.0(REAL32); 1\n")).error_class == ErrorClass::Type);
  CHECK(failure(defs + in_proc("  CHAN OF S s:\n  s ! 3\n")).error_class == ErrorClass::Type);
  CHECK(failure(defs + in_proc("  CHAN OF T t:\n  t ! go\n")).error_class == ErrorClass::Type);
  const Compilation c = checked(defs + in_proc("  CHAN OF T t:\n  INT x:\n  t ? CASE\n    go; x\n      SKIP\n    halt\n      SKIP\n"));
  const Process* p = c.program.specs.back()->body.get();
  while (p->kind == ProcessKind::Scoped) p = p->body[0].get();
  CHECK(p->variants[1].tag_index == 1);
}

TEST_CASE("a timer input is a TimerRead of an INT, ? AFTER needs a timer") {
  const Compilation c = checked(in_proc("  TIMER t:\n  INT now:\n  t ? now\n"));
  const Process* p = c.program.specs.back()->body.get();
  while (p->kind == ProcessKind::Scoped) p = p->body[0].get();
  CHECK(p->kind == ProcessKind::TimerRead);
  CHECK(failure(in_proc("  CHAN OF INT c:\n  c ? AFTER 3\n")).error_class == ErrorClass::Type);
}

TEST_CASE("usage: parallel assignment and shared channel ends are errors, disjoint elements are not") {
  CHECK(failure(in_proc("  INT x:\n  PAR\n    x := 1\n    x := 2\n")).error_class == ErrorClass::Usage);
  CHECK(ok(in_proc("  [2]INT a:\n  PAR\n    a[0] := 1\n    a[1] := 2\n")));
  CHECK(ok(in_proc("  [5]CHAN OF INT c:\n  PAR\n    c[4] ! 1\n    PAR i = 0 FOR 4\n      c[i] ! i\n")));          // 4 vs 0..3
  CHECK(failure(in_proc("  [5]CHAN OF INT c:\n  PAR\n    c[3] ! 1\n    PAR i = 0 FOR 4\n      c[i] ! i\n")).error_class ==
        ErrorClass::Usage);  // 3 is among 0..3
  CHECK(ok(in_proc("  CHAN OF INT c:\n  INT x:\n  PAR\n    c ! 1\n    c ? x\n")));  // one writer, one reader
  CHECK(ok(in_proc("  TIMER t:\n  INT a, b:\n  PAR\n    t ? a\n    t ? b\n")));     // timers may be shared
  // through a PROC: its channel parameter's direction counts at the call
  const std::string send = "PROC send (CHAN OF INT out)\n  out ! 1\n:\n";
  CHECK(failure(send + in_proc("  CHAN OF INT c:\n  PAR\n    send (c)\n    send (c)\n")).error_class == ErrorClass::Usage);
}

TEST_CASE("FUNCTIONs have no side effects, VALs and replicator indices are not assigned") {
  CHECK(failure("INT FUNCTION f (INT x) IS x :\n").error_class == ErrorClass::Usage);
  CHECK(failure(in_proc("  VAL INT n IS 1:\n  n := 2\n")).error_class == ErrorClass::Usage);
  CHECK(failure(in_proc("  SEQ i = 0 FOR 2\n    i := 1\n")).error_class == ErrorClass::Usage);
  CHECK(ok("INT FUNCTION f (VAL INT x) IS x + 1 :\n" + in_proc("  INT y:\n  y := f (2)\n")));
}

TEST_CASE("ALT guards: inputs, timeouts and SKIP with boolean preconditions") {
  CHECK(ok(in_proc("  CHAN OF INT c:\n  TIMER t:\n  INT x, now:\n  BOOL b:\n  SEQ\n    t ? now\n    b := TRUE\n    ALT\n"
                   "      b & c ? x\n        SKIP\n      t ? AFTER now PLUS 100\n        SKIP\n      TRUE & SKIP\n        SKIP\n")));
  CHECK(failure(in_proc("  TIMER t:\n  INT x:\n  ALT\n    t ? x\n      SKIP\n")).error_class == ErrorClass::Type);
  CHECK(failure(in_proc("  CHAN OF INT c:\n  INT x:\n  ALT\n    1 & c ? x\n      SKIP\n")).error_class == ErrorClass::Type);
}

TEST_CASE("the shipped test programs check clean") {
  for (const char* name : {"commstime.occ", "sieve.occ", "sort_pump.occ", "ring.occ"}) {
    INFO(name);
    CHECK_NOTHROW(compile_file(std::string(OCCAM2_GOOD_DIR) + "/" + name));
  }
}
