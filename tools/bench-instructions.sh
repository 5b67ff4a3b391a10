#!/usr/bin/env bash
# tools/bench-instructions.sh [BENCH] [SCALE]: host instructions per unit of each case of
# `t800emu-bench --suite`, counted by Callgrind, which counts instructions and so does not
# depend on the machine's load (the suite's nanoseconds do, by ±30 % here).
#
# Each case runs twice, at SCALE and at 2 × SCALE (default 0.01 of the suite's sizes); the
# difference in instructions over the difference in units leaves out start-up, building the
# network and the report. BENCH defaults to this tree's build/release/tools/t800emu-bench, so
# two binaries (before and after a change) can be compared case by case.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bench=${1:-$here/build/release/tools/t800emu-bench}
scale=${2:-0.01}
command -v valgrind >/dev/null || { echo "bench-instructions: valgrind is needed" >&2; exit 2; }
[[ -x "$bench" ]] || { echo "bench-instructions: no $bench (cmake --build build/release --target t800emu-bench)" >&2; exit 2; }
cases=("single.top" "pipeline4.top" "farm7.top" "farm64.top" "commstime SEQ low" "commstime SEQ high"
       "commstime PAR low" "commstime PAR high" "ping-pong (fast)" "ping-pong (per-byte)")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Prints "units instructions" for one case at one scale.
count() {
  local out
  out=$(valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$bench" --suite --only "$1" --scale "$2" 2>"$tmp/err")
  local units ir
  # The units: the first whole number on the case's line (its name may hold words in brackets).
  units=$(awk -v name="$1" 'index($0, name) == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^[0-9]+$/) { print $i; exit } }' <<<"$out")
  ir=$(sed -n 's/.*I *refs: *//p' "$tmp/err" | tr -d ',')
  echo "$units $ir"
}
printf '%-24s %14s\n' "benchmark" "instr/unit"
for c in "${cases[@]}"; do
  read -r u1 i1 < <(count "$c" "$scale")
  read -r u2 i2 < <(count "$c" "$(awk -v s="$scale" 'BEGIN { print 2 * s }')")
  awk -v c="$c" -v u1="$u1" -v i1="$i1" -v u2="$u2" -v i2="$i2" 'BEGIN { printf "%-24s %14.0f\n", c, (i2 - i1) / (u2 - u1) }'
done
