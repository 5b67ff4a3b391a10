// Costed REAL32/REAL64 arithmetic (emulator/t800/costed.hpp, workspace.hpp), table-driven: every
// case is an occam assignment or expression and the cycles of the instruction sequence an INMOS
// occam 2 compiler emits for it on a T800, summed here by hand from named cost-table entries.
// The sequence is written out in the comment above each expected sum; the sum is checked against
// what the costed code charges into a process.
//
// Conventions, all from costed.hpp and t800-timing.md:
//  - workspace slots are allocated from 0 in declaration order (REAL64: two words); an operand
//    above 15 needs one pfix, above 255 two (one cycle each, §1);
//  - a constant is loaded from the constant table: `ldc #40; ldpi; fpldnl` where #40 needs one
//    pfix (kConstantTableOffset); 0.0 is fpldzero;
//  - a selector-sequence op (fpuabs, ...) is `ldc n; fpentry; op`;
//  - an assignment ends `ldlp a; fpstnl; fpchkerr`, the fpchkerr only in the default error mode.
#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "emulator/t800/costed.hpp"
#include "test_support.hpp"

using namespace t800emu;
using costs_test::cyc;
using costs_test::kPrefix;
using costs_test::Machine;
using t800::CompileOptions;
using t800::Const;
using t800::Fp;
using t800::Instr;
using t800::MemoryConfig;
using t800::Real32;
using t800::Real64;
using t800::Workspace;

namespace {

// The cycle counts of the table entries used below, by instruction name.
namespace cy {
constexpr std::uint64_t ldlp = cyc(Instr::ldlp), ldl = cyc(Instr::ldl), stl = cyc(Instr::stl);
constexpr std::uint64_t ldc = cyc(Instr::ldc), ldpi = cyc(Instr::ldpi);
constexpr std::uint64_t fpldnlsn = cyc(Instr::fpldnlsn), fpldnldb = cyc(Instr::fpldnldb);
constexpr std::uint64_t fpldzerosn = cyc(Instr::fpldzerosn), fpldzerodb = cyc(Instr::fpldzerodb);
constexpr std::uint64_t fpstnlsn = cyc(Instr::fpstnlsn), fpstnldb = cyc(Instr::fpstnldb);
constexpr std::uint64_t fpldnladdsn = cyc(Instr::fpldnladdsn), fpldnladddb = cyc(Instr::fpldnladddb);
constexpr std::uint64_t fpldnlmulsn = cyc(Instr::fpldnlmulsn), fpldnlmuldb = cyc(Instr::fpldnlmuldb);
constexpr std::uint64_t fpadd = cyc(Instr::fpadd), fpsub = cyc(Instr::fpsub);
constexpr std::uint64_t fpmulsn = cyc(Instr::fpmulsn), fpmuldb = cyc(Instr::fpmuldb);
constexpr std::uint64_t fpdivsn = cyc(Instr::fpdivsn), fpdivdb = cyc(Instr::fpdivdb);
constexpr std::uint64_t fprev = cyc(Instr::fprev), fpchkerr = cyc(Instr::fpchkerr);
constexpr std::uint64_t fpentry = cyc(Instr::fpentry), fpuabs = cyc(Instr::fpuabs);
constexpr std::uint64_t fpumulby2 = cyc(Instr::fpumulby2), fpudivby2 = cyc(Instr::fpudivby2);
// `ldc #40` (the constant-table offset): pfix 4; ldc 0.
constexpr std::uint64_t ldc_table = ldc + 1 * kPrefix;
}  // namespace cy

struct Case {
  std::string name;
  std::function<void(Workspace&)> code;
  std::uint64_t expected;
  MemoryConfig memory{};
  CompileOptions compile{};
};

std::uint64_t charged(const Case& c) {
  Machine m;
  Workspace ws(m.p, c.memory, c.compile);
  c.code(ws);
  return m.p.pending();
}

void run_table(const std::vector<Case>& table) {
  for (const Case& c : table) {
    INFO(c.name);
    CHECK(charged(c) == c.expected);
  }
}

// The common tail of a REAL32 / REAL64 assignment: ldlp a; fpstnl; fpchkerr.
constexpr std::uint64_t kStoreSn = cy::ldlp + cy::fpstnlsn + cy::fpchkerr;
constexpr std::uint64_t kStoreDb = cy::ldlp + cy::fpstnldb + cy::fpchkerr;

// Extra cycles per external data word or 4-byte instruction fetch: t800-timing.md §3's
// ext_cycle - 1 with ext_cycle = 3 + wait states (MemoryConfig::extra_cycles_per_word).
constexpr std::uint64_t kExternalExtra2WaitStates = 3 + 2 - 1;  // = 4
constexpr std::uint64_t kExternalExtra0WaitStates = 3 + 0 - 1;  // = 2

const std::vector<Case>& real32_table() {
  static const std::vector<Case> table = {
      // ---- the four operators on variables (a, b, c, d, e at slots 0..4)
      {"a := b + c",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = b + c; },
       // ldlp b; fpldnlsn; ldlp c; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + kStoreSn},
      {"a := b * c",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = b * c; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + cy::fpldnlsn + cy::fpldnlmulsn + kStoreSn},
      {"a := b - c (no fused subtract: both loaded)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = b - c; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpsub + kStoreSn},
      {"a := b / c",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = b / c; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpdivsn; ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpdivsn + kStoreSn},
      {"a := (b * c) + d (fused: the product stays on the stack)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4); a = b * c + d; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlmulsn; ldlp d; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
       3 * cy::ldlp + cy::fpldnlsn + cy::fpldnlmulsn + cy::fpldnladdsn + kStoreSn},

      // ---- constants: ldc #40 (one pfix); ldpi; fpldnl — and 0.0 as fpldzero
      {"a := b + 2.5 (constant operand fused)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b + Const<float>{2.5f}; },
       // ldlp b; fpldnlsn; pfix 4; ldc 0; ldpi; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc_table + cy::ldpi + cy::fpldnladdsn + kStoreSn},
      {"a := 2.5 * b (constant loaded first, variable fused)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = Const<float>{2.5f} * b; },
       // pfix 4; ldc 0; ldpi; fpldnlsn; ldlp b; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldc_table + cy::ldpi + cy::fpldnlsn + cy::ldlp + cy::fpldnlmulsn + kStoreSn},
      {"a := b - 2.5",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b - Const<float>{2.5f}; },
       // ldlp b; fpldnlsn; pfix 4; ldc 0; ldpi; fpldnlsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc_table + cy::ldpi + cy::fpldnlsn + cy::fpsub + kStoreSn},
      {"a := b / 2.5 (a VAL constant)",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2);
         const Real32 k = Real32::val(ws, 2.5f);  // a VAL takes no workspace
         a = b / k;
       },
       // ldlp b; fpldnlsn; pfix 4; ldc 0; ldpi; fpldnlsn; fpdivsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc_table + cy::ldpi + cy::fpldnlsn + cy::fpdivsn + kStoreSn},
      {"a := b - 0.0 (fpldzero, no constant-table load)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b - Const<float>{0.0f}; },
       // ldlp b; fpldnlsn; fpldzerosn; fpsub; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::fpldzerosn + cy::fpsub + kStoreSn},
      {"a := 0.0 * b",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = Const<float>{0.0f} * b; },
       // fpldzerosn; ldlp b; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
       cy::fpldzerosn + cy::ldlp + cy::fpldnlmulsn + kStoreSn},

      {"a := (b - c) + 0.0 (0.0 onto the stack result: fpldzero; fpadd)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = (b - c) + Const<float>{0.0f}; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; fpldzerosn; fpadd; ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpsub + cy::fpldzerosn + cy::fpadd + kStoreSn},

      // ---- 2.0: occ21 mapfpexp puts a 2.0 of * on the right; tfpexp then emits fpumulby2 /
      // fpudivby2, selector #12 / #11 (one pfix on the ldc)
      {"a := 2.0 * b (swapped: fpumulby2)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = Const<float>{2.0f} * b; },
       // ldlp b; fpldnlsn; pfix 1; ldc 2; fpentry; fpumulby2; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpumulby2 + kStoreSn},
      {"a := two * (b - c), two a VAL (fpumulby2 on the stack result)",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2), c(ws, 3);
         const Real32 two = Real32::val(ws, 2.0f);
         a = two * (b - c);
       },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; pfix 1; ldc 2; fpentry; fpumulby2;
       // ldlp a; fpstnlsn; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpsub + cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpumulby2 +
           kStoreSn},
      {"a := 2.0 / b (only a right operand of / is special: loaded, fpdivsn)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = Const<float>{2.0f} / b; },
       // pfix 4; ldc 0; ldpi; fpldnlsn; ldlp b; fpldnlsn; fpdivsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldc_table + cy::ldpi + cy::fpldnlsn + cy::ldlp + cy::fpldnlsn + cy::fpdivsn + kStoreSn},
      {"a := b + 2.0 (only * and / are special: fused add of the constant)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b + Const<float>{2.0f}; },
       // ldlp b; fpldnlsn; pfix 4; ldc 0; ldpi; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc_table + cy::ldpi + cy::fpldnladdsn + kStoreSn},

      // ---- unary minus: fpldzero; x; fpsub — and folding
      {"a := - b",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = -b; },
       // fpldzerosn; ldlp b; fpldnlsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       cy::fpldzerosn + cy::ldlp + cy::fpldnlsn + cy::fpsub + kStoreSn},
      {"a := - (b - c)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = -(b - c); },
       // fpldzerosn; ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; fpsub; ldlp a; fpstnlsn; fpchkerr
       cy::fpldzerosn + 2 * cy::ldlp + 2 * cy::fpldnlsn + 2 * cy::fpsub + kStoreSn},
      {"- VAL is folded: no code",
       [](Workspace& ws) {
         const Real32 k = Real32::val(ws, 2.0f);
         const Fp<float> e = -k;
         (void)e;
       },
       0},
      {"VAL * VAL and (VAL * VAL) + constant are folded: no code",
       [](Workspace& ws) {
         const Real32 two = Real32::val(ws, 2.0f), three = Real32::val(ws, 3.0f);
         const Fp<float> e = two * three;
         const Fp<float> f = (two * three) + Const<float>{1.0f};
         (void)e;
         (void)f;
       },
       0},
      {"a := two * three (folded, stored through the integer registers)",
       [](Workspace& ws) {
         Real32 a(ws);
         const Real32 two = Real32::val(ws, 2.0f), three = Real32::val(ws, 3.0f);
         a = two * three;
       },
       // 6.0 = #40C00000 (8 hex digits): pfix x7; ldc 0; stl a
       cy::ldc + 7 * kPrefix + cy::stl},
      {"a := (two * three) * b (a folded constant is a constant-table operand)",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2);
         const Real32 two = Real32::val(ws, 2.0f), three = Real32::val(ws, 3.0f);
         a = (two * three) * b;
       },
       // pfix 4; ldc 0; ldpi; fpldnlsn; ldlp b; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
       cy::ldc_table + cy::ldpi + cy::fpldnlsn + cy::ldlp + cy::fpldnlmulsn + kStoreSn},

      // ---- intermediates on the FPU stack cost no load
      {"a := (b - c) * d (intermediate on the stack, variable fused)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4); a = (b - c) * d; },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; ldlp d; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
       3 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpsub + cy::fpldnlmulsn + kStoreSn},
      {"a := (b - c) * (d - e) (two intermediates: fpmul)",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4), e(ws, 5);
         a = (b - c) * (d - e);
       },
       // ldlp b; fpldnlsn; ldlp c; fpldnlsn; fpsub; ldlp d; fpldnlsn; ldlp e; fpldnlsn; fpsub;
       // fpmulsn; ldlp a; fpstnlsn; fpchkerr
       4 * cy::ldlp + 4 * cy::fpldnlsn + 2 * cy::fpsub + cy::fpmulsn + kStoreSn},
      {"a := (b * c) / (d * e)",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4), e(ws, 5);
         a = (b * c) / (d * e);
       },
       // ldlp b; fpldnlsn; ldlp c; fpldnlmulsn; ldlp d; fpldnlsn; ldlp e; fpldnlmulsn; fpdivsn;
       // ldlp a; fpstnlsn; fpchkerr
       4 * cy::ldlp + 2 * cy::fpldnlsn + 2 * cy::fpldnlmulsn + cy::fpdivsn + kStoreSn},

      // ---- evaluation order (Sethi–Ullman): slots a=0, x=1, p..w = 2..9
      {"a := x - (p * q): source order fits three registers, no fprev",
       [](Workspace& ws) { Real32 a(ws), x(ws, 1), p(ws, 2), q(ws, 3); a = x - (p * q); },
       // ldlp x; fpldnlsn; ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       3 * cy::ldlp + 2 * cy::fpldnlsn + cy::fpldnlmulsn + cy::fpsub + kStoreSn},
      {"a := x - ((p * q) - (r * s)): the deeper operand first, then fprev",
       [](Workspace& ws) {
         Real32 a(ws), x(ws, 1), p(ws, 2), q(ws, 3), r(ws, 4), s(ws, 5);
         a = x - ((p * q) - (r * s));
       },
       // ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; ldlp r; fpldnlsn; ldlp s; fpldnlmulsn; fpsub;
       // ldlp x; fpldnlsn; fprev; fpsub; ldlp a; fpstnlsn; fpchkerr
       5 * cy::ldlp + 3 * cy::fpldnlsn + 2 * cy::fpldnlmulsn + 2 * cy::fpsub + cy::fprev + kStoreSn},
      {"a := x / ((p * q) - (r * s)): deeper first, fprev before fpdiv",
       [](Workspace& ws) {
         Real32 a(ws), x(ws, 1), p(ws, 2), q(ws, 3), r(ws, 4), s(ws, 5);
         a = x / ((p * q) - (r * s));
       },
       // ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; ldlp r; fpldnlsn; ldlp s; fpldnlmulsn; fpsub;
       // ldlp x; fpldnlsn; fprev; fpdivsn; ldlp a; fpstnlsn; fpchkerr
       5 * cy::ldlp + 3 * cy::fpldnlsn + 2 * cy::fpldnlmulsn + cy::fpsub + cy::fprev + cy::fpdivsn +
           kStoreSn},
      {"a := (t * u) + ((p * q) - (r * s)): deeper first, + commutes so no fprev",
       [](Workspace& ws) {
         Real32 a(ws), t(ws, 1), u(ws, 2), p(ws, 3), q(ws, 4), r(ws, 5), s(ws, 6);
         a = (t * u) + ((p * q) - (r * s));
       },
       // ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; ldlp r; fpldnlsn; ldlp s; fpldnlmulsn; fpsub;
       // ldlp t; fpldnlsn; ldlp u; fpldnlmulsn; fpadd; ldlp a; fpstnlsn; fpchkerr
       6 * cy::ldlp + 3 * cy::fpldnlsn + 3 * cy::fpldnlmulsn + cy::fpsub + cy::fpadd + kStoreSn},
      {"a := ((p * q) - (r * s)) - x: the deeper operand is already first",
       [](Workspace& ws) {
         Real32 a(ws), x(ws, 1), p(ws, 2), q(ws, 3), r(ws, 4), s(ws, 5);
         a = ((p * q) - (r * s)) - x;
       },
       // ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; ldlp r; fpldnlsn; ldlp s; fpldnlmulsn; fpsub;
       // ldlp x; fpldnlsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       5 * cy::ldlp + 3 * cy::fpldnlsn + 2 * cy::fpldnlmulsn + 2 * cy::fpsub + kStoreSn},
      {"a := ((p*q) - (r*s)) - ((t*u) - (v*w)): four deep, one spill to a temporary",
       [](Workspace& ws) {
         Real32 a(ws), p(ws, 1), q(ws, 2), r(ws, 3), s(ws, 4), t(ws, 5), u(ws, 6), v(ws, 7), w(ws, 8);
         a = ((p * q) - (r * s)) - ((t * u) - (v * w));
       },
       // right: ldlp t; fpldnlsn; ldlp u; fpldnlmulsn; ldlp v; fpldnlsn; ldlp w; fpldnlmulsn; fpsub
       // spill: ldlp 9; fpstnlsn            (temporary above the 9 variables)
       // left:  ldlp p; fpldnlsn; ldlp q; fpldnlmulsn; ldlp r; fpldnlsn; ldlp s; fpldnlmulsn; fpsub
       // ldlp 9; fpldnlsn; fpsub; ldlp a; fpstnlsn; fpchkerr
       (4 + 1 + 4 + 1) * cy::ldlp + (2 + 2 + 1) * cy::fpldnlsn + 4 * cy::fpldnlmulsn + 3 * cy::fpsub +
           cy::fpstnlsn + kStoreSn},

      // ---- prefixes for workspace offsets
      {"slots 16, 17, 18: a := b + c (one pfix per operand)",
       [](Workspace& ws) {
         ws.allocate(16);
         Real32 a(ws), b(ws, 2), c(ws, 3);
         a = b + c;
       },
       // pfix 1; ldlp 1 (b=17); fpldnlsn; pfix 1; ldlp 2 (c=18); fpldnladdsn;
       // pfix 1; ldlp 0 (a=16); fpstnlsn; fpchkerr
       2 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + kStoreSn + 3 * kPrefix},
      {"slots 15, 16, 17: a := b + c (15 fits one nibble)",
       [](Workspace& ws) {
         ws.allocate(15);
         Real32 a(ws), b(ws, 2), c(ws, 3);
         a = b + c;
       },
       // pfix 1; ldlp 0 (b=16); fpldnlsn; pfix 1; ldlp 1 (c=17); fpldnladdsn;
       // ldlp 15 (a); fpstnlsn; fpchkerr
       2 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + kStoreSn + 2 * kPrefix},
      {"slots 255, 256, 257: a := b + c (two pfix above 255)",
       [](Workspace& ws) {
         ws.allocate(255);
         Real32 a(ws), b(ws, 2), c(ws, 3);
         a = b + c;
       },
       // pfix 1; pfix 0; ldlp 0 (b=256); fpldnlsn; pfix 1; pfix 0; ldlp 1 (c=257); fpldnladdsn;
       // pfix 15; ldlp 15 (a=255); fpstnlsn; fpchkerr
       2 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + kStoreSn + (2 + 2 + 1) * kPrefix},

      // ---- error checks off
      {"error checks off: a := b + c (no fpchkerr)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3); a = b + c; },
       // ldlp b; fpldnlsn; ldlp c; fpldnladdsn; ldlp a; fpstnlsn
       3 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + cy::fpstnlsn,
       MemoryConfig{},
       CompileOptions{false}},

      // ---- word copies and library-style helpers
      {"a := b (word copy)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b; },
       // ldl b; stl a
       cy::ldl + cy::stl},
      {"a := ABS (b) (selector sequence)",
       [](Workspace& ws) { Real32 a(ws), b(ws, -2); a = abs(b); },
       // ldlp b; fpldnlsn; ldc #0B; fpentry; fpuabs; ldlp a; fpstnlsn; fpchkerr
       cy::ldlp + cy::fpldnlsn + cy::ldc + cy::fpentry + cy::fpuabs + kStoreSn},
  };
  return table;
}

const std::vector<Case>& real64_table() {
  static const std::vector<Case> table = {
      // REAL64 variables take two words: a=0, b=2, c=4, d=6, e=8.
      {"REAL64 a := (b * c) + d",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2), c(ws, 3), d(ws, 4); a = b * c + d; },
       // ldlp b; fpldnldb; ldlp c; fpldnlmuldb; ldlp d; fpldnladddb; ldlp a; fpstnldb; fpchkerr
       3 * cy::ldlp + cy::fpldnldb + cy::fpldnlmuldb + cy::fpldnladddb + kStoreDb},
      {"REAL64 a := b - c",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2), c(ws, 3); a = b - c; },
       // ldlp b; fpldnldb; ldlp c; fpldnldb; fpsub; ldlp a; fpstnldb; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnldb + cy::fpsub + kStoreDb},
      {"REAL64 a := b / c",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2), c(ws, 3); a = b / c; },
       // ldlp b; fpldnldb; ldlp c; fpldnldb; fpdivdb; ldlp a; fpstnldb; fpchkerr
       2 * cy::ldlp + 2 * cy::fpldnldb + cy::fpdivdb + kStoreDb},
      {"REAL64 a := b * 0.1",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2); a = b * Const<double>{0.1}; },
       // ldlp b; fpldnldb; pfix 4; ldc 0; ldpi; fpldnlmuldb; ldlp a; fpstnldb; fpchkerr
       cy::ldlp + cy::fpldnldb + cy::ldc_table + cy::ldpi + cy::fpldnlmuldb + kStoreDb},
      {"REAL64 a := b / 2.0 (fpudivby2)",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2); a = b / Const<double>{2.0}; },
       // ldlp b; fpldnldb; pfix 1; ldc 1; fpentry; fpudivby2; ldlp a; fpstnldb; fpchkerr
       cy::ldlp + cy::fpldnldb + cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpudivby2 + kStoreDb},
      {"REAL64 a := 0.0 + b (fpldzero, then the variable fused)",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2); a = Const<double>{0.0} + b; },
       // fpldzerodb; ldlp b; fpldnladddb; ldlp a; fpstnldb; fpchkerr
       cy::fpldzerodb + cy::ldlp + cy::fpldnladddb + kStoreDb},
      {"REAL64 a := - b",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2); a = -b; },
       // fpldzerodb; ldlp b; fpldnldb; fpsub; ldlp a; fpstnldb; fpchkerr
       cy::fpldzerodb + cy::ldlp + cy::fpldnldb + cy::fpsub + kStoreDb},
      {"REAL64 a := (b - c) * (d - e)",
       [](Workspace& ws) {
         Real64 a(ws), b(ws, 2), c(ws, 3), d(ws, 4), e(ws, 5);
         a = (b - c) * (d - e);
       },
       // ldlp b; fpldnldb; ldlp c; fpldnldb; fpsub; ldlp d; fpldnldb; ldlp e; fpldnldb; fpsub;
       // fpmuldb; ldlp a; fpstnldb; fpchkerr
       4 * cy::ldlp + 4 * cy::fpldnldb + 2 * cy::fpsub + cy::fpmuldb + kStoreDb},
      {"REAL64 a := x - ((p*q) - (r*s)): deeper first, fprev",
       [](Workspace& ws) {
         Real64 a(ws), x(ws, 1), p(ws, 2), q(ws, 3), r(ws, 4), s(ws, 5);
         a = x - ((p * q) - (r * s));
       },
       // ldlp p; fpldnldb; ldlp q; fpldnlmuldb; ldlp r; fpldnldb; ldlp s; fpldnlmuldb; fpsub;
       // ldlp x; fpldnldb; fprev; fpsub; ldlp a; fpstnldb; fpchkerr
       5 * cy::ldlp + 3 * cy::fpldnldb + 2 * cy::fpldnlmuldb + 2 * cy::fpsub + cy::fprev + kStoreDb},
      {"REAL64 four deep with a spill; slots past 15 need a pfix",
       [](Workspace& ws) {
         Real64 a(ws), p(ws, 1), q(ws, 2), r(ws, 3), s(ws, 4), t(ws, 5), u(ws, 6), v(ws, 7), w(ws, 8);
         a = ((p * q) - (r * s)) - ((t * u) - (v * w));
       },
       // a=0 p=2 q=4 r=6 s=8 t=10 u=12 v=14 w=16 (pfix), temporary 18 (pfix)
       // ldlp t; fpldnldb; ldlp u; fpldnlmuldb; ldlp v; fpldnldb; pfix 1; ldlp 0 (w); fpldnlmuldb;
       // fpsub; pfix 1; ldlp 2 (temp); fpstnldb;
       // ldlp p; fpldnldb; ldlp q; fpldnlmuldb; ldlp r; fpldnldb; ldlp s; fpldnlmuldb; fpsub;
       // pfix 1; ldlp 2 (temp); fpldnldb; fpsub; ldlp a; fpstnldb; fpchkerr
       (4 + 1 + 4 + 1) * cy::ldlp + (2 + 2 + 1) * cy::fpldnldb + 4 * cy::fpldnlmuldb + 3 * cy::fpsub +
           cy::fpstnldb + kStoreDb + 3 * kPrefix},
      {"REAL64 a := b * r, r a VAL REAL64 parameter (by reference: ldl)",
       [](Workspace& ws) {
         Real64 a(ws), b(ws, 2);
         const Real64 r = Real64::by_reference(ws, 3.0);
         a = b * r;
       },
       // ldlp b; fpldnldb; ldl r; fpldnlmuldb; ldlp a; fpstnldb; fpchkerr
       cy::ldlp + cy::fpldnldb + cy::ldl + cy::fpldnlmuldb + kStoreDb},
      {"REAL64 error checks off: a := b - c",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2), c(ws, 3); a = b - c; },
       // ldlp b; fpldnldb; ldlp c; fpldnldb; fpsub; ldlp a; fpstnldb
       3 * cy::ldlp + 2 * cy::fpldnldb + cy::fpsub + cy::fpstnldb,
       MemoryConfig{},
       CompileOptions{false}},
      {"REAL64 a := b (two word copies)",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2); a = b; },
       // ldl b; stl a; ldl b+1; stl a+1
       2 * cy::ldl + 2 * cy::stl},
  };
  return table;
}

// External memory (MemoryConfig{true, w}): each data word an instruction reads or writes, and each
// 4 bytes of code fetched (prefix bytes included; the byte count carries over from one instruction
// to the next), cost 3 + w - 1 cycles on top of the on-chip time.
const std::vector<Case>& external_table() {
  static const std::vector<Case> table = {
      {"external, 2 wait states: a := (b * c) + d",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4); a = b * c + d; },
       // as on chip, plus: code bytes ldlp 1 + fpldnlsn 2 + ldlp 1 + fpldnlmulsn 2 + ldlp 1 +
       // fpldnladdsn 2 + ldlp 1 + fpstnlsn 2 + fpchkerr 2 = 14 -> 3 word fetches (2 bytes carried);
       // data words: fpldnlsn, fpldnlmulsn, fpldnladdsn, fpstnlsn = 4
       3 * cy::ldlp + cy::fpldnlsn + cy::fpldnlmulsn + cy::fpldnladdsn + kStoreSn +
           (4 + 3) * kExternalExtra2WaitStates,
       MemoryConfig::external(2)},
      {"external, 2 wait states: a := b + 2.5 (the constant's pfix is a code byte)",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2); a = b + Const<float>{2.5f}; },
       // code bytes ldlp 1 + fpldnlsn 2 + pfix;ldc 2 + ldpi 2 + fpldnladdsn 2 + ldlp 1 +
       // fpstnlsn 2 + fpchkerr 2 = 14 -> 3 fetches; data words: fpldnlsn, fpldnladdsn, fpstnlsn = 3
       cy::ldlp + cy::fpldnlsn + cy::ldc_table + cy::ldpi + cy::fpldnladdsn + kStoreSn +
           (3 + 3) * kExternalExtra2WaitStates,
       MemoryConfig::external(2)},
      {"external, 2 wait states: two statements carry the partial fetch",
       [](Workspace& ws) {
         Real32 a(ws), b(ws, 2), c(ws, 3);
         a = b + c;
         a = b + c;
       },
       // each statement: ldlp 1 + fpldnlsn 2 + ldlp 1 + fpldnladdsn 2 + ldlp 1 + fpstnlsn 2 +
       // fpchkerr 2 = 11 bytes, 3 data words; two statements: 22 bytes -> 5 fetches (not 2 x 2)
       2 * (2 * cy::ldlp + cy::fpldnlsn + cy::fpldnladdsn + kStoreSn) +
           (2 * 3 + 5) * kExternalExtra2WaitStates,
       MemoryConfig::external(2)},
      {"external, 2 wait states: a := b word copy at slots 16, 17",
       [](Workspace& ws) {
         ws.allocate(16);
         Real32 a(ws), b(ws, 2);
         a = b;
       },
       // pfix 1; ldl 1 (b=17); pfix 1; stl 0 (a=16): 4 code bytes -> 1 fetch; data words 2
       cy::ldl + cy::stl + 2 * kPrefix + (2 + 1) * kExternalExtra2WaitStates,
       MemoryConfig::external(2)},
      {"external, no wait states: REAL64 a := b - c",
       [](Workspace& ws) { Real64 a(ws), b(ws, 2), c(ws, 3); a = b - c; },
       // code bytes ldlp 1 + fpldnldb 2 + ldlp 1 + fpldnldb 2 + fpsub 2 + ldlp 1 + fpstnldb 2 +
       // fpchkerr 2 = 13 -> 3 fetches; data words 2 + 2 + 2 = 6
       2 * cy::ldlp + 2 * cy::fpldnldb + cy::fpsub + kStoreDb + (6 + 3) * kExternalExtra0WaitStates,
       MemoryConfig::external(0)},
      {"code external, workspace on-chip, 2 wait states: a := (b * c) + d",
       [](Workspace& ws) { Real32 a(ws), b(ws, 2), c(ws, 3), d(ws, 4); a = b * c + d; },
       // the same 14 code bytes as the first case -> 3 word fetches; the 4 data words are on-chip
       3 * cy::ldlp + cy::fpldnlsn + cy::fpldnlmulsn + cy::fpldnladdsn + kStoreSn + 3 * kExternalExtra2WaitStates,
       MemoryConfig::code_external(2)},
  };
  return table;
}

}  // namespace

TEST_CASE("costed REAL32 arithmetic charges the compiler's instruction sequence", "[costs]") {
  run_table(real32_table());
}

TEST_CASE("costed REAL64 arithmetic charges the compiler's instruction sequence", "[costs]") {
  run_table(real64_table());
}

TEST_CASE("costed arithmetic in external memory adds the extra cycles of each access", "[costs]") {
  run_table(external_table());
}

TEST_CASE("the cost tables hold at least 25 hand-summed cases", "[costs]") {
  CHECK(real32_table().size() + real64_table().size() + external_table().size() >= 25);
}

TEST_CASE("costed arithmetic computes the values in the working precision", "[costs]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Real32 a(ws), b(ws, 0.1f), c(ws, 0.2f), d(ws, 3.0f);
  a = (b + c) * d;
  CHECK(a.value() == (0.1f + 0.2f) * 3.0f);
  a = -(b - c) / d;
  CHECK(a.value() == -(0.1f - 0.2f) / 3.0f);
  Real64 x(ws), y(ws, 0.1), z(ws, 0.2);
  x = y * z - y / z;
  CHECK(x.value() == 0.1 * 0.2 - 0.1 / 0.2);
}

TEST_CASE("prefix_bytes: pfix for positive operands", "[costs][prefix]") {
  using t800::prefix_bytes;
  CHECK(prefix_bytes(0) == 0);
  CHECK(prefix_bytes(15) == 0);
  CHECK(prefix_bytes(16) == 1);   // pfix 1; op 0
  CHECK(prefix_bytes(255) == 1);  // pfix 15; op 15
  CHECK(prefix_bytes(256) == 2);  // pfix 1; pfix 0; op 0
  CHECK(prefix_bytes(0x40) == 1);
  CHECK(prefix_bytes(0x400) == 2);
  CHECK(prefix_bytes(4095) == 2);
  CHECK(prefix_bytes(4096) == 3);
  CHECK(prefix_bytes(0x40C00000) == 7);
  CHECK(prefix_bytes(std::numeric_limits<std::int32_t>::max()) == 7);
}

TEST_CASE("prefix_bytes: one nfix down to -16", "[costs][prefix]") {
  using t800::prefix_bytes;
  CHECK(prefix_bytes(-1) == 1);   // nfix 0; op 15
  CHECK(prefix_bytes(-5) == 1);   // ajw -5 of a library frame
  CHECK(prefix_bytes(-16) == 1);  // nfix 0; op 0
}

// The transputer's operand encoding (Compiler Writer's Guide; also t800-timing.md §1 "every extra
// 4 bits of operand costs one pfix/nfix"):
//   e in 0..15: op e;  e >= 16: prefix(pfix, e >> 4); op e&15;  e < 0: prefix(nfix, (~e) >> 4); op e&15
// so one nfix reaches down to -256 (nfix 15; op 0 = ~15 << 4 = -256) and -257 needs two.
// Example: -17 is `nfix 1; ldc 15`: Oreg = ~1 << 4 = #FFFFFFE0, | 15 = #FFFFFFEF = -17.
TEST_CASE("prefix_bytes: nfix encodes (~n) >> 4, so one nfix reaches -256", "[costs][prefix]") {
  using t800::prefix_bytes;
  CHECK(prefix_bytes(-17) == 1);    // nfix 1; op 15
  CHECK(prefix_bytes(-256) == 1);   // nfix 15; op 0
  CHECK(prefix_bytes(-257) == 2);   // pfix 1; nfix 0; op 15
  CHECK(prefix_bytes(-4096) == 2);  // pfix 15; nfix 15; op 0
  // #C0000000 (the bit pattern of -2.0): (~n) >> 4 = #03FFFFFF needs 6 pfix, plus the nfix.
  CHECK(prefix_bytes(std::numeric_limits<std::int32_t>::min() / 2) == 7);
  CHECK(prefix_bytes(std::numeric_limits<std::int32_t>::min()) == 7);
}

TEST_CASE("a := -2.0 (folded) costs ldc #C0000000 with 7 prefixes, stl", "[costs][prefix]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Real32 a(ws);
  const Real32 two = Real32::val(ws, 2.0f);
  a = -two;
  // -2.0 = #C0000000: (~n) >> 4 = #03FFFFFF: pfix x6; nfix 15; ldc 0; stl a
  CHECK(m.p.pending() == cy::ldc + 7 * kPrefix + cy::stl);
  CHECK(a.value() == -2.0f);
}

// x + 0.0 and x * 0.0 with x a variable: the constant 0.0 is not in the constant table (it is
// fpldzero), so it cannot be the fused operand; the compiler loads it and fuses the variable:
// fpldzerosn; ldlp x; fpldnladdsn.
TEST_CASE("a := b + 0.0 and a := b * 0.0 charge the fpldzero of the constant", "[costs]") {
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    Real32 a(ws), b(ws, 2);
    a = b + Const<float>{0.0f};
    // fpldzerosn; ldlp b; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
    CHECK(m.p.pending() == cy::fpldzerosn + cy::ldlp + cy::fpldnladdsn + kStoreSn);
  }
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    Real32 a(ws), b(ws, 2);
    a = b * Const<float>{0.0f};
    // fpldzerosn; ldlp b; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
    CHECK(m.p.pending() == cy::fpldzerosn + cy::ldlp + cy::fpldnlmulsn + kStoreSn);
  }
}

// Selector codes above 15 need a pfix on their ldc: fpudivby2 is selector #11 and fpumulby2 #12
// (fpuabs #0B, fpur32tor64 #07 and fpur64tor32 #08 fit one nibble). Workspace::fpu_selector
// charges the `ldc` with the selector code as its operand (selector_code, cost_table.hpp).
TEST_CASE("fpudivby2 is ldc #11 with one pfix, then fpentry and fpudivby2", "[costs]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  ws.fpu_selector(Instr::fpudivby2);
  CHECK(m.p.pending() == cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpudivby2);
}

TEST_CASE("fpuabs is ldc #0B with no prefix, then fpentry and fpuabs", "[costs]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  ws.fpu_selector(Instr::fpuabs);
  CHECK(m.p.pending() == cy::ldc + cy::fpentry + cy::fpuabs);
}

// The occ21 code generator (tfpexp, "look for some optimisations") compiles x * 2.0 and x / 2.0
// with a right operand of 2.0 into fpumulby2 / fpudivby2 on a T800: ldc #12; fpentry; fpumulby2.
TEST_CASE("a := b * 2.0 and a := b / 2.0 use fpumulby2 / fpudivby2", "[costs]") {
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    Real32 a(ws), b(ws, 3);
    a = b * Const<float>{2.0f};
    // ldlp b; fpldnlsn; pfix 1; ldc 2; fpentry; fpumulby2; ldlp a; fpstnlsn; fpchkerr
    CHECK(m.p.pending() ==
          cy::ldlp + cy::fpldnlsn + cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpumulby2 + kStoreSn);
  }
  {
    Machine m;
    Workspace ws(m.p, MemoryConfig{}, {});
    Real32 a(ws), b(ws, 3);
    a = b / Const<float>{2.0f};
    // ldlp b; fpldnlsn; pfix 1; ldc 1; fpentry; fpudivby2; ldlp a; fpstnlsn; fpchkerr
    CHECK(m.p.pending() ==
          cy::ldlp + cy::fpldnlsn + cy::ldc + 1 * kPrefix + cy::fpentry + cy::fpudivby2 + kStoreSn);
  }
}

// occ21 tfpexp, a temporary on the right of + or *: "right; ldlp temp; fpstnl; left; ldlp temp;
// fpldnlop" — the reload is the fused load-and-add, not fpldnl then fpadd.
TEST_CASE("a spilled operand of + is reloaded with the fused fpldnladd", "[costs]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Real32 a(ws), p(ws, 1), q(ws, 2), r(ws, 3), s(ws, 4), t(ws, 5), u(ws, 6), v(ws, 7), w(ws, 8);
  a = ((p * q) - (r * s)) + ((t * u) - (v * w));
  // right; ldlp 9; fpstnlsn; left; ldlp 9; fpldnladdsn; ldlp a; fpstnlsn; fpchkerr
  CHECK(m.p.pending() == (4 + 1 + 4 + 1) * cy::ldlp + (2 + 2) * cy::fpldnlsn + 4 * cy::fpldnlmulsn +
                             2 * cy::fpsub + cy::fpstnlsn + cy::fpldnladdsn + kStoreSn);
}

TEST_CASE("a spilled operand of * is reloaded with the fused fpldnlmul", "[costs]") {
  Machine m;
  Workspace ws(m.p, MemoryConfig{}, {});
  Real32 a(ws), p(ws, 1), q(ws, 2), r(ws, 3), s(ws, 4), t(ws, 5), u(ws, 6), v(ws, 7), w(ws, 8);
  a = ((p * q) - (r * s)) * ((t * u) - (v * w));
  // right; ldlp 9; fpstnlsn; left; ldlp 9; fpldnlmulsn; ldlp a; fpstnlsn; fpchkerr
  CHECK(m.p.pending() == (4 + 1 + 4 + 1) * cy::ldlp + (2 + 2) * cy::fpldnlsn + (4 + 1) * cy::fpldnlmulsn +
                             2 * cy::fpsub + cy::fpstnlsn + kStoreSn);
}

// The costed code charges each operator's sequence as one packed Cost (workspace.hpp). That
// must equal charging the instructions one by one, also in external memory, where the fetch
// count carries its remainder from one charge to the next.
TEST_CASE("charging a sequence at once equals charging its instructions one by one", "[costs]") {
  struct Step {
    Instr op;
    std::int64_t operand;
  };
  // an odd mix of code bytes (1 and 2, with and without prefixes) and data words
  const std::vector<Step> steps = {{Instr::ldlp, 17},       {Instr::fpldnlsn, 0}, {Instr::ldc, 0x40},
                                   {Instr::ldpi, 0},        {Instr::fpldnladdsn, 0}, {Instr::ldlp, 3},
                                   {Instr::fpstnlsn, 0},    {Instr::fpchkerr, 0},  {Instr::ldc, -300},
                                   {Instr::stl, 260},       {Instr::fpldnldb, 0},  {Instr::j, 0}};
  for (const MemoryConfig memory : {MemoryConfig{}, MemoryConfig::external(0), MemoryConfig::external(3), MemoryConfig::code_external(2)}) {
    INFO("external " << memory.any_external() << ", code external " << (memory.code == t800::MemoryPlace::external) << ", wait states " << memory.wait_states);
    Machine one_by_one, at_once;
    Workspace a(one_by_one.p, memory, {}), b(at_once.p, memory, {});
    t800::Cost sequence{};
    for (const Step& s : steps) {
      a.op(s.op, s.operand);
      sequence += t800::Cost::of(s.op, s.operand);
    }
    b.charge(sequence);
    CHECK(at_once.p.pending() == one_by_one.p.pending());
    // and again, so that the carried fetch remainder is exercised from a non-zero start
    for (const Step& s : steps) a.op(s.op, s.operand);
    b.charge(sequence);
    CHECK(at_once.p.pending() == one_by_one.p.pending());
  }
  // on chip the packed cycles are the plain sum of the table entries and their prefixes:
  // ldlp 17 (1 + pfix) + fpldnlsn + ldc #40 (1 + pfix) + ldpi + fpldnladdsn + ldlp 3 + fpstnlsn +
  // fpchkerr + ldc -300 (1 + pfix + nfix: (~-300) >> 4 = 18 needs a pfix) + stl 260 (1 + 2 pfix) +
  // fpldnldb + j
  t800::Cost sequence{};
  for (const Step& s : steps) sequence += t800::Cost::of(s.op, s.operand);
  CHECK(sequence.cycles() == 2 * cy::ldlp + cy::fpldnlsn + 2 * cy::ldc + cy::ldpi + cy::fpldnladdsn + cy::fpstnlsn +
                                 cy::fpchkerr + cy::stl + cy::fpldnldb + cyc(Instr::j) + (1 + 1 + 2 + 2) * kPrefix);
}
