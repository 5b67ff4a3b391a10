#!/bin/sh
# bench-plan.sh [T800EMU]: the planning level's benchmark (not a test): `t800emu plan` on
# tools/bench-plan.toml (1000 cases, each 1000 periods at 1 ms on topologies/single.top) with
# 1, 2, ... up to the machine's cores threads; prints the wall time and cases/s of each, and
# checks that every thread count wrote the same CSV and JSON. docs/planning.md quotes it.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../build/release/tools/t800emu}
sweep=$here/bench-plan.toml
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-plan.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cores=$(nproc)
cases=$("$bin" plan "$sweep" --jobs "$cores" --top 1 --csv "$tmp/warm.csv" | sed -n 's/^sweep .*: \([0-9]*\) cases.*/\1/p')
echo "sweep: $sweep, $cases cases, $cores cores"
jobs=1
while [ "$jobs" -le "$cores" ]; do
  start=$(date +%s.%N)
  "$bin" plan "$sweep" --jobs "$jobs" --top 1 --csv "$tmp/$jobs.csv" --json "$tmp/$jobs.json" >"$tmp/$jobs.out"
  end=$(date +%s.%N)
  awk -v s="$start" -v e="$end" -v n="$cases" -v j="$jobs" 'BEGIN { t = e - s; printf "jobs %d: %.2f s wall, %.1f cases/s\n", j, t, n / t }'
  if [ "$jobs" -gt 1 ]; then
    cmp -s "$tmp/1.csv" "$tmp/$jobs.csv" && cmp -s "$tmp/1.json" "$tmp/$jobs.json" && cmp -s "$tmp/1.out" "$tmp/$jobs.out" ||
      { echo "bench-plan: --jobs $jobs wrote other bytes than --jobs 1" >&2; exit 1; }
  fi
  jobs=$((jobs * 2))
done
