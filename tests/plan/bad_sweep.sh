#!/bin/sh
# bad_sweep.sh T800EMU SWEEP MESSAGE: `t800emu plan SWEEP --csv --json` must exit 2 with MESSAGE
# (an extended regular expression for the whole of standard error), print nothing on standard
# output and write neither file.
set -u
bin=$1 sweep=$2 message=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bad_sweep.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/out"
"$bin" plan "$sweep" --csv "$tmp/out/cases.csv" --json "$tmp/out/cases.json" >"$tmp/stdout" 2>"$tmp/stderr"
got=$?
cat "$tmp/stderr" >&2
status=0
[ "$got" -eq 2 ] || { echo "bad_sweep: exit $got, expected 2" >&2; status=1; }
[ "$(wc -l <"$tmp/stderr")" -eq 1 ] && grep -Eq -- "^$message\$" "$tmp/stderr" ||
  { echo "bad_sweep: standard error is not the one line /^$message\$/" >&2; status=1; }
[ -s "$tmp/stdout" ] && { echo "bad_sweep: standard output is not empty" >&2; status=1; }
[ -z "$(ls -A "$tmp/out")" ] || { echo "bad_sweep: files written: $(ls -A "$tmp/out")" >&2; status=1; }
exit $status
