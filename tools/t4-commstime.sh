#!/usr/bin/env bash
# tools/t4-commstime.sh [T4]: COMMSTIME on T4 and on t800emu, alternated, host ns per iteration.
#
# T4 (github pahihu/t4) is an instruction-level T800 emulator: it interprets every instruction
# of the INMOS occam compiler's code. It is a yardstick for issue 16, never a dependency: this
# script downloads nothing and exits 0 with "T4 not found; ..." when it is not there.
#
#   T4            the t4 binary (argument, or environment variable T4); or T4's source tree,
#                 with the binary built as t4 at its top
#   T4_COMSTIME   the directory of comstime.btl (default: examples/comstime beside the binary)
#   BENCH         t800emu's benchmark (default: build/release/tools/t800emu-bench of this tree;
#                 cmake --build build/release --target t800emu-bench)
#   ROUNDS        pairs of runs, T4 then ours (default 5)
#
# Both run the same program: Welch's COMMSTIME with a PAR delta, at low priority, on soft
# channels of one T800. T4's comstime.btl (examples/comstime/comstime.occ) times 10 runs of
# 20 000 iterations with its low-priority TIMER and prints "Average = N ns / iteration".
# T4's timers follow the host's clock (gettimeofday; ClockReg[1] counts 64 us of host time),
# not an emulated one, so that figure is host time per iteration, read at the 64 us timer's
# resolution over each run of 20 000 iterations (3.2 ns an iteration). The script also times
# the whole t4 process from the shell and divides by the 200 000 iterations, subtracting
# nothing (boot, the host server and start-up included): the "whole run" column, an upper
# bound. Ours: `t800emu-bench --suite --only "commstime PAR low"`, the host time of
# session::run (build, run, report) over its iterations.
#
# The ratio is ours / T4's ("Average" figure), pair by pair, and its median over the rounds;
# below 1 means t800emu is faster. Wall-clock figures depend on the machine's load: read the
# median, on a quiet machine.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
t4=${1:-${T4:-}}
if [[ -n "$t4" && -d "$t4" ]]; then t4="$t4/t4"; fi
if [[ -z "$t4" || ! -x "$t4" ]]; then
  echo "T4 not found; give the t4 binary as the argument or in T4 (github pahihu/t4, built from its source) to compare COMMSTIME"
  exit 0
fi
t4=$(cd "$(dirname "$t4")" && pwd)/$(basename "$t4")
comstime=${T4_COMSTIME:-$(dirname "$t4")/examples/comstime}
if [[ ! -f "$comstime/comstime.btl" ]]; then
  echo "T4 not found; no comstime.btl in $comstime (set T4_COMSTIME to T4's examples/comstime)"
  exit 0
fi
bench=${BENCH:-$here/build/release/tools/t800emu-bench}
if [[ ! -x "$bench" ]]; then
  echo "t4-commstime.sh: no $bench; build it: cmake --build build/release --target t800emu-bench" >&2
  exit 2
fi
rounds=${ROUNDS:-5}
t4_iterations=200000  # comstime.occ: runs 10 x repeat 20000

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

printf '%-6s %18s %20s %18s %14s\n' round "T4 ns/iteration" "T4 whole run ns/it" "ours ns/iteration" "ours / T4"
t4_ns=() t4_whole=() ours_ns=() ratios=()
for ((r = 1; r <= rounds; ++r)); do
  start=$(date +%s%N)
  out=$(cd "$comstime" && "$t4" -s8 -sb comstime.btl -ss -se </dev/null)
  end=$(date +%s%N)
  t4_it=$(awk '/^Average =.*PAR Delta/ { sub(/ns.*/, "", $3); print $3; exit }' <<<"$out")
  if [[ -z "$t4_it" ]]; then
    echo "t4-commstime.sh: T4's output has no 'Average = ... (PAR Delta)' line:" >&2
    echo "$out" >&2
    exit 1
  fi
  whole=$(awk -v ns=$((end - start)) -v n=$t4_iterations 'BEGIN { printf "%.0f", ns / n }')
  ours=$("$bench" --suite --only "commstime PAR low" | awk '$1 == "commstime" && $2 == "PAR" && $3 == "low" { print $6 }')
  if [[ -z "$ours" ]]; then
    echo "t4-commstime.sh: $bench printed no 'commstime PAR low' line" >&2
    exit 1
  fi
  ratio=$(awk -v a="$ours" -v b="$t4_it" 'BEGIN { printf "%.2f", a / b }')
  printf '%-6s %18s %20s %18s %14s\n' "$r" "$t4_it" "$whole" "$ours" "$ratio"
  t4_ns+=("$t4_it") t4_whole+=("$whole") ours_ns+=("$ours") ratios+=("$ratio")
done
printf '%-6s %18s %20s %18s %14s\n' median "$(printf '%s\n' "${t4_ns[@]}" | median)" \
  "$(printf '%s\n' "${t4_whole[@]}" | median)" "$(printf '%s\n' "${ours_ns[@]}" | median)" \
  "$(printf '%s\n' "${ratios[@]}" | median)"
