// The FPU/CPU overlap model (CompileOptions::fpu_overlap, docs/cost-model.md "FPU/CPU overlap"):
// an FPU arithmetic op keeps the FPU busy for its listed [T4NB] time less one issue cycle; the
// integer instructions after it (ldlp, ldc, ldpi) run meanwhile, up to that many cycles; the next
// FPU instruction waits. Each case writes its sequence out and sums it by hand, off and on, from
// the T4NB times (cost_table.hpp adds one pfix cycle to each opr >= 16).
#include <catch2/catch.hpp>

#include <cstdint>

#include "emulator/t800/costed.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::Machine;
using t800::CompileOptions;
using t800::Const;
using t800::Real32;
using t800::Real64;
using t800::Workspace;

namespace {

// Cycles charged by `code` into a fresh process, with the overlap off or on.
template <class Code>
std::uint64_t charged(bool overlap, Code code) {
  Machine m;
  CompileOptions o;
  o.fpu_overlap = overlap;
  Workspace ws(m.p, {}, o);
  code(ws);
  return m.p.pending();
}

}  // namespace

TEST_CASE("the FPU overlap is off unless asked for") { CHECK_FALSE(CompileOptions{}.fpu_overlap); }

TEST_CASE("with overlap, the ldlp after an FPU multiply and after an add run under them (REAL32)") {
  const auto code = [](Workspace& ws) {
    Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4);
    a = b * c + d;
  };
  // ldlp b 1; fpldnlsn 2+1; ldlp c 1; fpldnlmulsn 13+1; ldlp d 1; fpldnladdsn 8+1;
  // ldlp a 1; fpstnlsn 2+1; fpchkerr 1+1
  const std::uint64_t off = 1 + 3 + 1 + 14 + 1 + 9 + 1 + 3 + 2;
  CHECK(off == 35);
  CHECK(charged(false, code) == off);
  // ldlp d under fpldnlmulsn (busy 13 - 1 = 12): 1 hidden; ldlp a under fpldnladdsn (busy 7): 1
  CHECK(charged(true, code) == off - 1 - 1);
}

TEST_CASE("with overlap, a constant's address (pfix; ldc; ldpi) runs under the previous op (REAL32)") {
  const auto code = [](Workspace& ws) {
    Real32 a(ws), b(ws, 2);
    a = b * Const<float>{2.5f} + Const<float>{1.5f};
  };
  // ldlp b 1; fpldnlsn 3; pfix 1; ldc 1; ldpi 2+1; fpldnlmulsn 14; pfix; ldc; ldpi (5);
  // fpldnladdsn 9; ldlp a 1; fpstnlsn 3; fpchkerr 2
  const std::uint64_t off = 1 + 3 + 5 + 14 + 5 + 9 + 1 + 3 + 2;
  CHECK(off == 43);
  CHECK(charged(false, code) == off);
  // the first constant's 5 cycles come after fpldnlsn, a load: nothing hidden; the second's 5
  // under fpldnlmulsn (busy 12): 5 hidden; ldlp a under fpldnladdsn (busy 7): 1
  CHECK(charged(true, code) == off - 5 - 1);
}

TEST_CASE("with overlap, a selector op's ldc runs under the subtract before it, and a store ends the overlap") {
  const auto code = [](Workspace& ws) {
    Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4);
    a = (b - c) / Const<float>{2.0f};
    d = c + b;
  };
  // ldlp b 1; fpldnlsn 3; ldlp c 1; fpldnlsn 3; fpsub 6+1; pfix 1; ldc #11 1; fpentry 1+1;
  // fpudivby2 6; ldlp a 1; fpstnlsn 3; fpchkerr 2
  const std::uint64_t first = 1 + 3 + 1 + 3 + 7 + 2 + 2 + 6 + 1 + 3 + 2;
  // ldlp c 1; fpldnlsn 3; ldlp b 1; fpldnladdsn 9; ldlp d 1; fpstnlsn 3; fpchkerr 2
  const std::uint64_t second = 1 + 3 + 1 + 9 + 1 + 3 + 2;
  CHECK(charged(false, code) == first + second);
  // pfix; ldc #11 (2) under fpsub (busy 6 - 1 = 5): 2 hidden; ldlp a under fpudivby2 (busy 5): 1.
  // The second statement's ldlp c follows fpchkerr: nothing; ldlp d under fpldnladdsn: 1.
  CHECK(charged(true, code) == first + second - 2 - 1 - 1);
}

TEST_CASE("with overlap, REAL64: the ldlp after fpldnlmuldb and fpldnladddb run under them") {
  const auto code = [](Workspace& ws) {
    Real64 a(ws), b(ws, 2), c(ws, 3), d(ws, 4);
    a = b * c + d;
  };
  // slots a 0, b 2, c 4, d 6. ldlp b 1; fpldnldb 3+1; ldlp c 1; fpldnlmuldb 21+1; ldlp d 1;
  // fpldnladddb 9+1; ldlp a 1; fpstnldb 3+1; fpchkerr 2
  const std::uint64_t off = 1 + 4 + 1 + 22 + 1 + 10 + 1 + 4 + 2;
  CHECK(off == 46);
  CHECK(charged(false, code) == off);
  CHECK(charged(true, code) == off - 1 - 1);
}
