#!/bin/sh
# interrupt.sh T800EMU SWEEP: starts `t800emu plan SWEEP --csv`, sends it SIGINT once its CSV
# holds a header and two rows, and fails unless it exits 130, says so, writes no JSON, and leaves
# a CSV whose every line ends in a newline and has the header's number of fields (the rows of
# this sweep hold no quoted commas), with cases 0, 1, 2, ... in order and fewer than all of them.
set -u
bin=$1 sweep=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/interrupt.XXXXXX") || exit 70
pid=""
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
"$bin" plan "$sweep" --jobs 2 --csv "$tmp/cases.csv" --json "$tmp/cases.json" >"$tmp/stdout" 2>"$tmp/stderr" &
pid=$!
i=0
while [ "$(wc -l <"$tmp/cases.csv" 2>/dev/null || echo 0)" -lt 3 ]; do
  i=$((i + 1))
  [ $i -le 600 ] || { echo "interrupt: no rows after 60 s" >&2; exit 1; }
  kill -0 "$pid" 2>/dev/null || { echo "interrupt: the sweep ended before it was interrupted" >&2; cat "$tmp/stderr" >&2; exit 1; }
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"
got=$?
pid=""
cat "$tmp/stderr" >&2
status=0
[ "$got" -eq 130 ] || { echo "interrupt: exit $got, expected 130" >&2; status=1; }
grep -Eq '^t800emu: interrupted: [0-9]+ of [0-9]+ cases done' "$tmp/stderr" || { echo "interrupt: no 'interrupted' message" >&2; status=1; }
[ -e "$tmp/cases.json" ] && { echo "interrupt: a JSON was written" >&2; status=1; }
[ "$(tail -c 1 "$tmp/cases.csv" | od -An -c | tr -d ' ')" = '\n' ] || { echo "interrupt: the CSV does not end a row" >&2; status=1; }
awk -F, 'NR == 1 { n = NF; next }
         NF != n { printf "interrupt: row %d has %d fields, the header %d\n", NR, NF, n; bad = 1 }
         $1 != NR - 2 { printf "interrupt: row %d is case %s\n", NR, $1; bad = 1 }
         END { if (NR < 3) { print "interrupt: fewer than two rows"; bad = 1 } exit bad }' "$tmp/cases.csv" >&2 || status=1
total=$(sed -n 's/.* of \([0-9]*\) cases done.*/\1/p' "$tmp/stderr")
rows=$(($(wc -l <"$tmp/cases.csv") - 1))
[ -n "$total" ] && [ "$rows" -lt "$total" ] || { echo "interrupt: $rows rows of ${total:-?}: nothing was interrupted" >&2; status=1; }
echo "interrupt: $rows whole rows of $total"
exit $status
