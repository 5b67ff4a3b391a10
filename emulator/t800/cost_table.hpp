#pragma once
// The one table of T800 numbers: instruction cycle counts, FPU times, timers, scheduler,
// memory and links, each with its source and confidence (../shared/reference/t800-timing.md,
// whose source tags are used here). docs/cost-model.md explains the choices; `t800emu costs`
// prints this table. Nothing else in the emulator may hold a T800 number.
#include <array>
#include <bit>
#include <cstdint>
#include <string_view>

namespace t800emu::t800 {

enum class Instr : std::uint8_t {
  // direct functions (t800-timing.md §2a)
  j, ldlp, ldnl, ldc, ldnlp, ldl, adc, call, cj_taken, cj_not_taken, ajw, eqc, stl, stnl,
  // operations (§2b)
  rev, add, sub, diff, sum, and_, or_, xor_, not_, gt, mul, div, rem, ldpi, ret, dup, wsub,
  prod_base, shl_base, shr_base, lsum, ldiff, lmul, ldiv, norm_base, norm_zero, lshl_base, lshr_base,
  xdble, csngl, mint, ldtimer, tin_past, tin_wait, alt, talt, altend, altwt_ready, altwt_wait,
  taltwt_ready, taltwt_wait, enbc_ready, enbc_not_ready, enbs, enbt, disc, diss, dist,
  startp, endp, stopp, runp, in_base, out_base, outword, in_link, out_link, outword_link, testerr,
  // integer code of the kernel SDK (costed_int.hpp, control_flow.hpp, ...)
  bsub, lb, sb, csub0, ladd, lsub, wsubdb, bcnt, lend_loop, lend_exit, gcall,
  // FPU (§4); REAL32 = sn, REAL64 = db; "typ" column
  fpldnlsn, fpldnldb, fpldzerosn, fpldzerodb, fpstnlsn, fpstnldb, fpstnli32,
  fpldnladdsn, fpldnladddb, fpldnlmulsn, fpldnlmuldb,
  fpadd, fpsub, fpmulsn, fpmuldb, fpdivsn, fpdivdb,
  fpgt, fpeq, fpnan, fpnotfinite, fprev, fpdup, fpint, fprtoi32, fpi32tor32, fpi32tor64,
  fpchkerr, fpentry,
  // selector-sequence ops (ldc n; fpentry): listed op time only, fpentry added by the encoder
  fpuabs, fpur32tor64, fpur64tor32, fpumulby2, fpudivby2,
  // block move (§2b): 2w+8, w words; the base row is w = 0, the 2w added by the caller
  move_base,
  // square root, selector ops (§4): REAL32 first, 2 steps, last; REAL64 first, 5 steps, last
  fpusqrtfirst, fpusqrtstep, fpusqrtlast,
  // remainder (§4a): fpremfirst, then fpremstep while the quotient has bits left
  fpremfirst, fpremstep,
  // ORDERED (x, y) of the maths library's IEEECOMPARE and of occam (§4); FRACMUL's fractional
  // multiply (§2b): occ21-asm emits both inline
  fpordered, fmul,
  count
};

struct InstrInfo {
  std::string_view name;
  std::uint16_t cycles;      // on-chip memory, no operand prefixes
  std::uint8_t code_bytes;   // instruction bytes before operand prefixes (opr >= 16 needs a pfix)
  std::uint8_t data_words;   // data memory words read or written (for external-memory cost)
  std::string_view source;
  char confidence;           // H, M or L as in t800-timing.md
};

// Cycle counts include the pfix of a two-byte operation (t800-timing.md §1: "add one cycle for
// the prefix"), so code_bytes == 2 entries already carry that cycle.
inline constexpr std::array<InstrInfo, static_cast<std::size_t>(Instr::count)> kInstructions = {{
    {"j", 3, 1, 0, "T4NB §2a", 'M'},
    {"ldlp", 1, 1, 0, "T4NB §2a", 'M'},
    {"ldnl", 2, 1, 1, "T4NB §2a", 'M'},
    {"ldc", 1, 1, 0, "T4NB §2a", 'M'},
    {"ldnlp", 1, 1, 0, "T4NB §2a", 'M'},
    {"ldl", 2, 1, 1, "T4NB §2a", 'M'},
    {"adc", 1, 1, 0, "T4NB §2a", 'M'},
    {"call", 7, 1, 4, "T4NB §2a (stores Iptr, A, B, C)", 'M'},
    {"cj (taken)", 4, 1, 0, "T4NB §2a", 'M'},
    {"cj (not taken)", 2, 1, 0, "T4NB §2a", 'M'},
    {"ajw", 1, 1, 0, "T4NB §2a", 'M'},
    {"eqc", 2, 1, 0, "T4NB §2a", 'M'},
    {"stl", 1, 1, 1, "T4NB §2a", 'M'},
    {"stnl", 2, 1, 1, "T4NB §2a", 'M'},
    {"rev", 1, 1, 0, "T4NB §2b (opr 0)", 'M'},
    {"add", 1, 1, 0, "T4NB §2b (opr 5)", 'M'},
    {"sub", 1, 1, 0, "T4NB §2b (opr 12)", 'M'},
    {"diff", 1, 1, 0, "T4NB §2b (opr 4)", 'M'},
    {"sum", 2, 2, 0, "T4NB §2b 1 + pfix (opr #52)", 'M'},
    {"and", 2, 2, 0, "T4NB §2b 1 + pfix (opr #46)", 'M'},
    {"or", 2, 2, 0, "T4NB §2b 1 + pfix (opr #4B)", 'M'},
    {"xor", 2, 2, 0, "T4NB §2b 1 + pfix (opr #33)", 'M'},
    {"not", 2, 2, 0, "T4NB §2b 1 + pfix (opr #32)", 'M'},
    {"gt", 2, 1, 0, "T4NB §2b (opr 9)", 'M'},
    {"mul", 39, 2, 0, "38 (datasheet recollection, preferred in t800-timing.md §9; T4NB 40, DZ 38) + pfix", 'L'},
    {"div", 40, 2, 0, "T4NB 39 + pfix (DZ says 42)", 'L'},
    {"rem", 38, 2, 0, "T4NB 37 + pfix", 'M'},
    {"ldpi", 3, 2, 0, "T4NB 2 + pfix (opr #1B)", 'M'},
    {"ret", 6, 2, 0, "T4NB 5 + pfix (opr #20)", 'M'},
    {"dup", 2, 2, 0, "T4NB 1 + pfix (opr #5A)", 'M'},
    {"wsub", 2, 1, 0, "T4NB §2b (opr #A); t800-timing.md §2b", 'M'},
    {"prod (+b)", 4, 1, 0, "T4NB b+4, b = highest set bit of A (opr 8)", 'M'},
    {"shl (+n)", 3, 2, 0, "T4NB n+2 + pfix (opr #41)", 'M'},
    {"shr (+n)", 3, 2, 0, "T4NB n+2 + pfix (opr #40)", 'M'},
    {"lsum", 3, 2, 0, "T4NB 2 + pfix", 'M'},
    {"ldiff", 3, 2, 0, "T4NB 2 + pfix", 'M'},
    {"lmul", 34, 2, 0, "T4NB 33 + pfix", 'M'},
    {"ldiv", 36, 2, 0, "T4NB 35 + pfix", 'M'},
    {"norm (+n)", 6, 2, 0, "T4NB n+5 (n < 32) + pfix; n >= 32: norm_extra", 'M'},
    {"norm (A = B = 0)", 4, 2, 0, "T4NB 3 (n = 64) + pfix", 'M'},
    {"lshl (+n)", 4, 2, 0, "T4NB n+3 (n < 32) + pfix; n >= 32: long_shift_extra", 'M'},
    {"lshr (+n)", 4, 2, 0, "T4NB n+3 (n < 32) + pfix; n >= 32: long_shift_extra", 'M'},
    {"xdble", 3, 2, 0, "T4NB 2 + pfix", 'M'},
    {"csngl", 4, 2, 0, "T4NB 3 + pfix", 'M'},
    {"mint", 2, 2, 0, "T4NB 1 + pfix (opr #42)", 'M'},
    {"ldtimer", 3, 2, 0, "T4NB 2 + pfix (opr #22)", 'M'},
    {"tin (time past)", 5, 2, 0, "T4NB 4 + pfix (opr #2B)", 'M'},
    {"tin (waits)", 31, 2, 3, "T4NB 30 + pfix; words: Wptr-5 time, Wptr-4 and a neighbour's timer link (§8, L)", 'M'},
    {"alt", 3, 2, 1, "T4NB 2 + pfix; words: the ALT state at Wptr-3 (§8, L)", 'M'},
    {"talt", 5, 2, 2, "T4NB §2b/§8 4 + pfix (opr #4E); starts an ALT with a timer guard; words: Wptr-3, Wptr-4 (§8, L)", 'M'},
    {"altend", 5, 2, 1, "T4NB 4 + pfix; words: the chosen offset at Wptr 0 (L)", 'M'},
    {"altwt (guard ready)", 6, 2, 2, "T4NB 5 + pfix; words: Wptr 0, Wptr-3 (§8, L)", 'M'},
    {"altwt (waits)", 18, 2, 3, "T4NB 17 + pfix; words: Wptr 0, Wptr-3, Iptr at Wptr-1 (§8, L)", 'M'},
    {"taltwt (time past)", 16, 2, 3, "T4NB §2b/§8 15 + pfix (opr #51); also when a guard is ready; words: Wptr 0, -3, -5 (§8, L)", 'M'},
    {"taltwt (waits)", 49, 2, 5, "T4NB §2b/§8 48 (time in future, deschedules) + pfix (opr #51); words: Wptr 0, -1, -3, -4, -5 (§8, L)", 'M'},
    {"enbc (ready)", 8, 2, 2, "T4NB 7 + pfix; words: the channel word, Wptr-3 (§8, L)", 'M'},
    {"enbc (not ready)", 6, 2, 2, "T4NB 5 + pfix; words: the channel word read, then written (§8, L)", 'M'},
    {"enbs", 4, 2, 1, "T4NB 3 + pfix; words: Wptr-3 (§8, L)", 'M'},
    {"enbt", 9, 2, 2, "T4NB 8 + pfix; words: Wptr-4, Wptr-5 (§8, L)", 'M'},
    {"disc", 9, 2, 3, "T4NB 8 + pfix; words: the channel word, Wptr 0 read and written (§8, L)", 'M'},
    {"diss", 5, 2, 2, "T4NB 4 + pfix; words: Wptr 0 read and written (L)", 'M'},
    {"dist", 24, 2, 3, "T4NB 23 + pfix; words: Wptr-5, Wptr 0 read and written (§8, L)", 'M'},
    {"startp", 12, 1, 2, "T4NB (opr 13); words: the new Iptr at its Wptr-1, the queue link (§8, L)", 'M'},
    {"endp", 13, 1, 3, "T4NB (opr 3); words: the join count read and written, the label read (L)", 'M'},
    {"stopp", 12, 2, 0, "T4NB 11 + pfix", 'M'},
    {"runp", 11, 2, 0, "T4NB 10 + pfix", 'M'},
    {"in (+2w)", 19, 1, 4, "T4NB 2w+19, w = words (opr 7); words: the channel word read and written, Wptr-1, Wptr-3 (§8, L); the copy's 2w apart", 'M'},
    {"out (+2w)", 19, 1, 4, "T4NB 2w+19, w = words (opr 11); words as in", 'M'},
    {"outword", 23, 1, 7, "T4NB 23 (DZ says 25); opr #F, one byte: no pfix (t800-timing.md §1); words: as out, its word stored at Wptr 0, and copied (2)", 'L'},
    // On a link channel the CPU sets up the link engine's registers and deschedules; the link
    // moves the bytes by DMA (§6 "Link engine" [DZ-links]). So the CPU's part is 2w+19 less the
    // 2w of the word copy it does for a soft channel (§2b: w = words copied): derived, L.
    {"in (link channel)", 19, 1, 2, "T4NB 2w+19 less the 2w copy, done by the link's DMA [DZ-links] (derived); words: Wptr-1, Wptr-3 (L)", 'L'},
    {"out (link channel)", 19, 1, 2, "T4NB 2w+19 less the 2w copy, done by the link's DMA [DZ-links] (derived); words: Wptr-1, Wptr-3 (L)", 'L'},
    {"outword (link channel)", 21, 1, 3, "T4NB outword 23 less one word's copy (2), done by the link's DMA (derived); words: Wptr-1, Wptr-3, its word at Wptr 0 (L)", 'L'},
    {"testerr", 3, 2, 0, "T4NB 2 + pfix", 'M'},
    {"bsub", 1, 1, 0, "T4NB §2b (opr 2)", 'M'},
    {"lb", 5, 1, 1, "T4NB §2b (opr 1)", 'M'},
    {"sb", 5, 2, 1, "T4NB §2b 4 + pfix (opr #3B)", 'M'},
    {"csub0", 3, 2, 0, "T4NB §2b 2 + pfix (opr #13)", 'M'},
    {"ladd", 3, 2, 0, "T4NB §2b 2 + pfix (opr #16)", 'M'},
    {"lsub", 3, 2, 0, "T4NB §2b 2 + pfix (opr #38)", 'M'},
    {"wsubdb", 4, 2, 0, "T4NB §2b 3 + pfix (opr #81, T800)", 'M'},
    {"bcnt", 3, 2, 0, "T4NB §2b 2 + pfix (opr #34)", 'M'},
    {"lend (loops)", 11, 2, 4, "T4NB, DZ §2b 10 + pfix (opr #21); count and index read and written", 'M'},
    {"lend (exits)", 6, 2, 2, "T4NB, DZ §2b 5 + pfix (opr #21); count read and written", 'M'},
    {"gcall", 4, 1, 0, "T4NB §2b (opr 6)", 'M'},
    {"fpldnlsn", 3, 2, 1, "T4NB §4 2 + pfix", 'M'},
    {"fpldnldb", 4, 2, 2, "T4NB §4 3 + pfix", 'M'},
    {"fpldzerosn", 3, 2, 0, "T4NB §4 2 + pfix", 'M'},
    {"fpldzerodb", 3, 2, 0, "T4NB §4 2 + pfix", 'M'},
    {"fpstnlsn", 3, 2, 1, "T4NB §4 2 + pfix", 'M'},
    {"fpstnldb", 4, 2, 2, "T4NB §4 3 + pfix", 'M'},
    {"fpstnli32", 5, 2, 1, "T4NB §4 4 + pfix", 'M'},
    {"fpldnladdsn", 9, 2, 1, "T4NB §4 8 (typ) + pfix", 'M'},
    {"fpldnladddb", 10, 2, 2, "T4NB §4 9 (typ) + pfix", 'M'},
    {"fpldnlmulsn", 14, 2, 1, "T4NB §4 13 (typ) + pfix", 'M'},
    {"fpldnlmuldb", 22, 2, 2, "T4NB §4 21 (typ) + pfix", 'M'},
    {"fpadd", 7, 2, 0, "T4NB §4 6 (typ) + pfix", 'M'},
    {"fpsub", 7, 2, 0, "T4NB §4 6 (typ) + pfix", 'M'},
    {"fpmul (REAL32)", 12, 2, 0, "T4NB §4 11 (typ; '11/ 8' typo corrected) + pfix", 'M'},
    {"fpmul (REAL64)", 19, 2, 0, "T4NB §4 18 (typ) + pfix", 'M'},
    {"fpdiv (REAL32)", 17, 2, 0, "T4NB §4 16 (typ) + pfix", 'M'},
    {"fpdiv (REAL64)", 32, 2, 0, "T4NB §4 31 (typ) + pfix", 'M'},
    {"fpgt", 5, 2, 0, "T4NB §4 4 (typ) + pfix", 'M'},
    {"fpeq", 4, 2, 0, "T4NB §4 3 (typ) + pfix", 'M'},
    {"fpnan", 3, 2, 0, "T4NB §4 2 + pfix", 'M'},
    {"fpnotfinite", 3, 2, 0, "T4NB §4 2 + pfix", 'M'},
    {"fprev", 2, 2, 0, "T4NB §4 1 + pfix", 'M'},
    {"fpdup", 2, 2, 0, "T4NB §4 1 + pfix", 'M'},
    {"fpint", 6, 2, 0, "T4NB §4 5 + pfix", 'M'},
    {"fprtoi32", 8, 2, 0, "T4NB §4 7 + pfix", 'M'},
    {"fpi32tor32", 9, 2, 1, "T4NB §4 8 + pfix (loads the INT32 from memory)", 'M'},
    {"fpi32tor64", 9, 2, 1, "T4NB §4 8 + pfix (loads the INT32 from memory)", 'M'},
    {"fpchkerr", 2, 2, 0, "T4NB §4 1 + pfix", 'M'},
    {"fpentry", 2, 2, 0, "T4NB §4 1 + pfix (opr #AB)", 'M'},
    {"fpuabs", 2, 0, 0, "T4NB §4 (selector op: + ldc + fpentry)", 'M'},
    {"fpur32tor64", 3, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"fpur64tor32", 6, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"fpumulby2", 6, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"fpudivby2", 6, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"move (w = 0)", 9, 2, 0, "T4NB 2w+8 (t800-timing.md §2b) + pfix; the 2w and the words' memory added per move", 'M'},
    {"fpusqrtfirst", 27, 0, 0, "T4NB §4 (selector op); the step count a square root takes is a recollection (t800-timing.md §4, L)", 'M'},
    {"fpusqrtstep", 42, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"fpusqrtlast", 8, 0, 0, "T4NB §4 (selector op)", 'M'},
    {"fpremfirst", 37, 2, 0, "T4NB §4 36 (typ) + pfix (opr #8F, not a selector op)", 'M'},
    {"fpremstep", 33, 2, 0, "T4NB §4 32 (typ) + pfix (opr #90)", 'M'},
    {"fpordered", 4, 2, 0, "T4NB §4 3 + pfix (opr #92)", 'M'},
    // t800-timing.md §2b lists fmul as "38 (no rounding) / 35 (rounding)", a transcription that
    // looks inverted (§9). fmul always rounds (occam's FRACMUL is "rounded to nearest"), so the
    // figure the transcription gives for rounding is taken (docs/cost-model.md).
    {"fmul", 36, 2, 0, "T4NB 35 (the transcription's 'rounding' figure; conflicts with 38, t800-timing.md §9) + pfix (opr #72)", 'L'},
}};

constexpr const InstrInfo& info(Instr i) { return kInstructions[static_cast<std::size_t>(i)]; }

// The table is indexed by Instr: a row out of place would price another instruction.
static_assert(info(Instr::testerr).name == "testerr" && info(Instr::outword_link).name == "outword (link channel)" && info(Instr::bsub).name == "bsub" &&
              info(Instr::lend_exit).name == "lend (exits)" && info(Instr::gcall).name == "gcall" && info(Instr::fpldnlsn).name == "fpldnlsn" &&
              info(Instr::fpudivby2).name == "fpudivby2" && info(Instr::move_base).name == "move (w = 0)" &&
              info(Instr::fpusqrtlast).name == "fpusqrtlast" && info(Instr::norm_zero).name == "norm (A = B = 0)" &&
              info(Instr::fpremstep).name == "fpremstep" && info(Instr::fpordered).name == "fpordered" &&
              info(Instr::fmul).name == "fmul");

// The operand-dependent part of the double-length shifts and of norm (t800-timing.md §2b,
// [T4NB]), added to their rows' base (n = 0) with Workspace::op_plus. lshl/lshr take n+3 cycles
// for n < 32 places and n-28 for n >= 32; norm takes n+5 for n < 32 and n-26 for n >= 32 (the
// row "norm (A = B = 0)" is the 64-place case of a zero operand). With the base row's pfix, the
// part above the base is n below 32 and n - 31 from 32.
constexpr std::uint32_t long_shift_extra(std::uint32_t places) { return places < 32 ? places : places - 31; }
constexpr std::uint32_t norm_extra(std::uint32_t places) { return places < 32 ? places : places - 31; }
static_assert(info(Instr::lshl_base).cycles + long_shift_extra(31) == 31 + 3 + 1 &&
              info(Instr::lshl_base).cycles + long_shift_extra(32) == 32 - 28 + 1 &&
              info(Instr::norm_base).cycles + norm_extra(40) == 40 - 26 + 1);

// Numbers that are not instruction times.
struct Fact {
  std::string_view name;
  std::int64_t value;
  std::string_view unit;
  std::string_view source;
  char confidence;
};

namespace facts {
inline constexpr std::int64_t clock_in_khz = 5'000;           // §0 [T805DS-feat]
inline constexpr std::int64_t timer0_tick_ns = 1'000;         // §5 [T4NB], [ED-pc]
inline constexpr std::int64_t timer1_tick_ns = 64'000;        // §5 [T4NB], [NC-tem]
inline constexpr std::int64_t timeslice_ns = 1'024'000;       // §5: 5120 ClockIn cycles [T4NB], [UZ-703]
inline constexpr std::int64_t timeslice_ticks_to_yield = 2;   // §9: descheduled at a j/lend after 2 ticks
inline constexpr std::int64_t preempt_latency_cycles = 19;    // §5: interrupt latency typ 19 [T4NB]
// §5: the maximum, "depending on the instruction interrupted" (on-chip RAM) [T4NB]. Not charged:
// a burst does not know which instruction is in progress (docs/cost-model.md, "Scheduler costs").
inline constexpr std::int64_t preempt_latency_max_cycles = 58;
inline constexpr std::int64_t onchip_bytes = 4096;            // §0 [DZ-memloc]
inline constexpr std::int64_t external_min_cycles = 3;        // §3: one word per 3 cycles [T805DS-feat]
// §0 [DZ-memloc]: link and event words, the timer queue heads and the interrupt save area take
// on-chip RAM up to MemStart = 0x80000070; a program's workspace and code start there.
inline constexpr std::int64_t onchip_reserved_bytes = 0x70;
// §8 [DZ-cpu], [DZ-const]: the scheduler keeps a process's Iptr, queue link, ALT state, timer
// link and time in the five words below its Wptr.
inline constexpr std::int64_t process_reserved_words = 5;
// §1 [T4NB]: instructions are fetched a word (4 bytes) at a time.
inline constexpr std::int64_t fetch_bytes = 4;
inline constexpr std::int64_t link_data_bits = 11;            // §6: start, 1, 8 data, stop [DZ-links]
inline constexpr std::int64_t link_ack_bits = 2;              // §6 [DZ-links]
// §6: a T8 answers a data start bit with an ack after ~5-6 bit times, and sends its next data
// byte ~5-6 bit periods after receiving an ack [UZ-661], read as from the ack's start bit. With
// 5.5 and 6 a one-way stream is 11.5 bit times a byte (Table 8.1 @20: 1740 KB/s); both ways,
// where an ack waits for the opposite wire's data packet, 11 + 6 = 17 bit times a byte per
// direction (Table 8.1 @20: 2350 KB/s total). Half bit times keep the values integral.
inline constexpr std::int64_t link_ack_delay_half_bits = 11;    // 5.5 bit times after the start bit
inline constexpr std::int64_t link_ack_to_data_half_bits = 12;  // 6 bit times from an ack's start
inline constexpr std::array<int, 3> link_speeds_mbit_per_s = {5, 10, 20};  // §6 [DZ-links] (T805 §8)
inline constexpr int default_link_mbit_per_s = 10;  // §6: the standard speed, LinkSpecial low
// §0 [T400DS-p8]: the speed grades, each k x 2.5 MHz from the 5 MHz ClockIn (the PLL).
struct SpeedGrade {
  std::string_view mhz;
  unsigned k;
};
inline constexpr std::array<SpeedGrade, 6> speed_grades = {{
    {"17.5", 7}, {"20", 8}, {"22.5", 9}, {"25", 10}, {"30", 12}, {"35", 14},
}};
inline constexpr int max_wait_states = 15;  // §3: MemWait 0..15 extra cycles [T805DS-feat]
// §4b FPU/CPU overlap, a modelling suggestion (L), used only with CompileOptions::fpu_overlap:
// the integer unit spends one cycle issuing an FPU op (its opr; a pfix before it is the
// integer unit's too), and the FPU the rest of the op's listed time.
inline constexpr std::int64_t fpu_issue_cycles = 1;
// §4a [MB-fprem]: fpremfirst performs at most 32 iterations (quotient bits) and each fpremstep
// continues, up to 8 steps for REAL32 and 65 for REAL64: read as 32 quotient bits each, which
// gives those maxima for the largest exponent differences, 276 and 2097 (L, derived).
inline constexpr std::int64_t fprem_quotient_bits = 32;
}  // namespace facts

inline constexpr std::array<Fact, 20> kFacts = {{
    {"ClockIn", facts::clock_in_khz, "kHz", "§0 [T805DS-feat]", 'H'},
    {"timer 0 tick (high priority)", facts::timer0_tick_ns, "ns", "§5 [T4NB], [ED-pc]", 'H'},
    {"timer 1 tick (low priority)", facts::timer1_tick_ns, "ns", "§5 [T4NB], [NC-tem]", 'H'},
    {"timeslice period", facts::timeslice_ns, "ns", "§5 5120 ClockIn cycles [T4NB], [UZ-703]", 'H'},
    {"timeslice ticks before a j/lend deschedules", facts::timeslice_ticks_to_yield, "ticks", "§5/§9 [ED-pc], [UZ-703]", 'M'},
    {"preemption latency (high over low)", facts::preempt_latency_cycles, "cycles", "§5 interrupt latency typ [T4NB]", 'M'},
    {"preemption latency, maximum (not charged)", facts::preempt_latency_max_cycles, "cycles", "§5 interrupt latency max [T4NB]", 'M'},
    {"on-chip RAM", facts::onchip_bytes, "bytes", "§0 [DZ-memloc]", 'M'},
    {"external memory cycle, minimum", facts::external_min_cycles, "cycles", "§3 [T805DS-feat], [T400DS-feat]", 'M'},
    {"on-chip RAM below MemStart (reserved)", facts::onchip_reserved_bytes, "bytes", "§0 [DZ-memloc]", 'M'},
    {"words below a process's Wptr (scheduler)", facts::process_reserved_words, "words", "§8 [DZ-cpu], [DZ-const]", 'M'},
    {"instruction fetch", facts::fetch_bytes, "bytes", "§1 [T4NB]: a word at a time", 'M'},
    {"link data packet", facts::link_data_bits, "bit times", "§6 [DZ-links], [MAME-link]", 'H'},
    {"link acknowledge packet", facts::link_ack_bits, "bit times", "§6 [DZ-links], [MAME-link]", 'H'},
    {"ack sent after data start bit", facts::link_ack_delay_half_bits, "half bit times", "§6 [UZ-661] ~5-6 bit times", 'M'},
    {"next data byte after an ack's start bit", facts::link_ack_to_data_half_bits, "half bit times", "§6 [UZ-661] ~5-6 bit periods; Table 8.1 @20 one way and both ways", 'M'},
    {"speed grades", 0, "MHz", "§0 [T400DS-p8]: 17.5 20 22.5 25 30 35", 'H'},
    {"link speeds", 0, "Mbit/s", "§6 [DZ-links]: 5 10 20", 'H'},
    {"FPU op issue (overlap model only)", facts::fpu_issue_cycles, "cycles", "§4b modelling suggestion; [T4xxDS-p63] states the concurrency only", 'L'},
    {"REM quotient bits per fpremfirst / fpremstep", facts::fprem_quotient_bits, "bits", "§4a [MB-fprem]: at most 32 iterations; 8 / 65 steps at most (derived)", 'L'},
}};

// FPU/CPU overlap (§4b, L; docs/cost-model.md): the cycles an FPU arithmetic op keeps the FPU
// busy after the integer unit has issued it, its listed [T4NB] time less the issue. A direct
// op's row holds its pfix too; a selector op's row is the op alone (ldc and fpentry apart).
// Loads, stores, compares and conversions are taken as not overlapping (0).
constexpr std::uint32_t fpu_busy_cycles(Instr i) {
  constexpr std::uint32_t pfix = 1, issue = facts::fpu_issue_cycles;
  switch (i) {
    case Instr::fpadd: case Instr::fpsub: case Instr::fpmulsn: case Instr::fpmuldb: case Instr::fpdivsn:
    case Instr::fpdivdb: case Instr::fpldnladdsn: case Instr::fpldnladddb: case Instr::fpldnlmulsn:
    case Instr::fpldnlmuldb:
      return info(i).cycles - pfix - issue;
    case Instr::fpumulby2: case Instr::fpudivby2: return info(i).cycles - issue;
    default: return 0;
  }
}
static_assert(fpu_busy_cycles(Instr::fpadd) == 6 - 1 && fpu_busy_cycles(Instr::fpmuldb) == 18 - 1 &&
              fpu_busy_cycles(Instr::fpumulby2) == 6 - 1 && fpu_busy_cycles(Instr::fpldnlsn) == 0);

// Number of pfix/nfix bytes needed to encode operand n (t800-timing.md §1: each extra 4 bits of
// operand costs one prefix, one cycle).
constexpr int prefix_bytes(std::int64_t n) {
  // Transputer encoding: a positive n > 15 is pfix (n >> 4) then the op, so one pfix per
  // nibble after the first; a negative n is nfix ((~n) >> 4) then the op, and that nfix's own
  // operand (>= 0) is encoded the same way. ((w - 1) / 4 is 0 for w = 0.)
  const auto pfixes = [](std::uint64_t m) { return (static_cast<int>(std::bit_width(m)) - 1) / 4; };
  if (n >= 0) return pfixes(static_cast<std::uint64_t>(n));
  return 1 + pfixes(static_cast<std::uint64_t>((~n) >> 4));
}

// Selector codes of the sequence ops (ldc code; fpentry), from the T800 opcode list [T4NB];
// a code of 16 or more needs a pfix on its ldc.
constexpr std::int64_t selector_code(Instr i) {
  switch (i) {
    case Instr::fpur32tor64: return 0x07;
    case Instr::fpur64tor32: return 0x08;
    case Instr::fpuabs: return 0x0B;
    case Instr::fpusqrtfirst: return 0x01;
    case Instr::fpusqrtstep: return 0x02;
    case Instr::fpusqrtlast: return 0x03;
    case Instr::fpudivby2: return 0x11;
    case Instr::fpumulby2: return 0x12;
    default: return 0;
  }
}

}  // namespace t800emu::t800
