// The memory map (docs/cost-model.md, "The memory map") and the layouts of external memory: the
// workspace a processor's processes use at their peaks, the code bytes its kernels run (each
// routine once), the 4 KB check's sum, and the cycles of code and data outside the chip, also
// for the scheduler's sequences (channels, timers, ALT). Every expected value is summed by hand
// from the instruction sequence written out next to it (cost_table.hpp's code bytes, data words
// and cycles; t800-timing.md §0, §1, §3, §8).
#include <catch2/catch.hpp>

#include <cstdint>

#include "emulator/occam/process.hpp"
#include "emulator/sim/kernel.hpp"
#include "emulator/t800/costed.hpp"
#include "emulator/t800/memory_use.hpp"
#include "emulator/t800/processor.hpp"
#include "occam_kernels/maths/inmos_maths.hpp"

using namespace t800emu;
using t800::CodeOnce;
using t800::MemoryConfig;
using t800::Real32;
using t800::Workspace;

namespace {

// A processor with the given layout and one process on it.
struct Board {
  explicit Board(MemoryConfig m = {}) : cpu(kernel, "cpu", t800::Clock::mhz20(), m), p(cpu.create("t", occam::Priority::high)) {}
  sim::Kernel kernel;
  t800::Processor cpu;
  occam::Process& p;
  const t800::MemoryUse& use() const { return cpu.memory_use(); }
};

// a := b + c, REAL32 at slots <= 15: ldlp b (1 byte); fpldnlsn (2); ldlp c (1); fpldnladdsn (2);
// ldlp a (1); fpstnlsn (2); fpchkerr (2) = 11 code bytes; fpldnlsn, fpldnladdsn and fpstnlsn
// touch one data word each = 3; cycles 1 + 3 + 1 + 9 + 1 + 3 + 2 = 20.
constexpr std::uint64_t kSumBytes = 11, kSumWords = 3, kSumCycles = 20;

}  // namespace

TEST_CASE("the memory map counts a process's workspace at its peak, nested frames included", "[costs][memory]") {
  Board b;
  {
    Workspace ws(b.p, b.cpu.memory());
    Real32 x(ws), y(ws), z(ws);  // 3 words
    {
      Workspace frame(b.p, b.cpu.memory());
      frame.allocate(4);  // a library frame below: 3 + 4 = 7 live
    }
    Real32 w(ws);  // 4 live: below the peak
  }
  // peak 7 words, plus the scheduler's 5 below Wptr (t800-timing.md §8): 12 words = 48 bytes
  const t800::MemoryMap m = t800::memory_map(b.use(), b.cpu.memory());
  CHECK(m.workspace_bytes == (7 + 5) * 4);
  // on-chip: 0x70 reserved below MemStart (§0) + the workspace; no code was charged
  CHECK(m.code_bytes == 0);
  CHECK(m.onchip_bytes == 0x70 + 48);
}

TEST_CASE("a routine's code is counted the first time it runs, a new routine inside a repeat too", "[costs][memory]") {
  Board b;
  Workspace ws(b.p, b.cpu.memory());
  Real32 a(ws), x(ws, 1), y(ws, 2);
  for (int i = 0; i < 3; ++i) {
    const CodeOnce loop(ws, "loop");  // a loop's body: counted in its first iteration only
    a = x + y;
    if (i == 1) {
      const CodeOnce inner(ws, "inner");  // first run in the second iteration: counted
      a = x + y;
    }
  }
  a = x + y;  // outside any routine: counted
  CHECK(b.use().code_bytes() == 3 * kSumBytes);
}

TEST_CASE("a second call of SIN adds only its call site's code to the memory map", "[costs][memory]") {
  Board one, two;
  for (Board* b : {&one, &two}) {
    Workspace ws(b->p, b->cpu.memory());
    Real32 s(ws), x(ws, 0.5f);
    s = kernels::SIN(ws, x);
    if (b == &two) s = kernels::SIN(ws, x);
  }
  // The second statement, at the caller: ldl x (1 byte, VAL REAL32 by value); call with the
  // library offset #400 (1 + 2 pfix = 3); the result stays on the FPU stack; ldlp s (1);
  // fpstnlsn (2); fpchkerr (2) = 9 bytes. SIN's body, frame and return are counted once.
  CHECK(two.use().code_bytes() == one.use().code_bytes() + 9);
  CHECK(one.use().code_bytes() > 100);  // SIN's polynomial alone is 9 loads and ops of 2+ bytes
}

TEST_CASE("with the code in external memory, only instruction fetches cost extra", "[costs][memory]") {
  Board onchip, split(MemoryConfig::code_external(2)), data(MemoryConfig{t800::MemoryPlace::external, t800::MemoryPlace::onchip, 2, nullptr});
  for (Board* b : {&onchip, &split, &data}) {
    Workspace ws(b->p, b->cpu.memory());
    Real32 a(ws), x(ws, 1), y(ws, 2);
    a = x + y;
  }
  // an external access costs 3 + WAIT - 1 = 4 cycles more (§3); 11 code bytes are 2 whole word
  // fetches (§1: 4 bytes a fetch, the remainder carried), the data words 3
  CHECK(onchip.p.pending() == kSumCycles);
  CHECK(split.p.pending() == kSumCycles + 2 * 4);
  CHECK(data.p.pending() == kSumCycles + kSumWords * 4);
  // and the 4 KB holds what is on-chip: the reserved 0x70, the workspace (3 + 5 words), the code
  const auto m = [](const Board& b) { return t800::memory_map(b.use(), b.cpu.memory()); };
  CHECK(m(onchip).onchip_bytes == 0x70 + 32 + kSumBytes);
  CHECK(m(split).onchip_bytes == 0x70 + 32);
  CHECK(m(data).onchip_bytes == 0x70 + kSumBytes);
}

TEST_CASE("the 4 KB check fails when the on-chip part exceeds 4096 bytes", "[costs][memory]") {
  Board b;
  {
    Workspace ws(b.p, b.cpu.memory());
    ws.allocate(995);  // (995 + 5) words = 4000 bytes, + 0x70 = 4112 > 4096
  }
  CHECK_FALSE(t800::memory_map(b.use(), b.cpu.memory()).fits_onchip());
  Board c;
  {
    Workspace ws(c.p, c.cpu.memory());
    ws.allocate(991);  // (991 + 5) * 4 = 3984, + 112 = 4096: fits exactly
  }
  CHECK(t800::memory_map(c.use(), c.cpu.memory()).fits_onchip());
}

TEST_CASE("external memory costs the scheduler's sequences their data words and fetches", "[costs][memory]") {
  using occam::Operation;
  Board onchip, ext(MemoryConfig::external(0)), split(MemoryConfig::code_external(0));
  // tim ? t: ldtimer (3 cycles, 2 bytes, no data word); stl t (1 cycle, 1 byte, 1 word) = 4
  // cycles, 3 bytes. An external access here costs 3 + 0 - 1 = 2 more.
  CHECK(onchip.cpu.cycles(Operation::timer_read) == 4);
  CHECK(ext.cpu.cycles(Operation::timer_read) == 4 + 1 * 2);       // 3 bytes: no whole fetch yet
  CHECK(ext.cpu.cycles(Operation::timer_read) == 4 + 1 * 2 + 2);   // 6 bytes: one fetch
  CHECK(split.cpu.cycles(Operation::timer_read) == 4);
  CHECK(split.cpu.cycles(Operation::timer_read) == 4 + 2);
  // c ? m, 8 bytes on a soft channel: ldlp m (1 cycle, 1 byte); ldl c (2, 1 byte, 1 word); ldc 8
  // (1, 1 byte); in (19 + 2w = 23, 1 byte; words: the channel word read and written, Wptr-1,
  // Wptr-3 = 4, and the copy's 2 reads and 2 writes = 4): 27 cycles, 4 bytes (one fetch), 9 words.
  CHECK(onchip.cpu.cycles(Operation::input, 8) == 27);
  Board fresh(MemoryConfig::external(0));
  CHECK(fresh.cpu.cycles(Operation::input, 8) == 27 + (9 + 1) * 2);
  // ALT start and end: alt (3, 2 bytes, the state word) then altend (5, 2 bytes, Wptr 0)
  Board alt(MemoryConfig::external(1));  // 3 + 1 - 1 = 3 more an access
  CHECK(alt.cpu.cycles(Operation::alt_start) == 3 + 1 * 3);
  CHECK(alt.cpu.cycles(Operation::alt_end) == 5 + 1 * 3 + 1 * 3);  // 4 bytes so far: one fetch
}
