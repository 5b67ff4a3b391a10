#!/bin/sh
# same_output.sh -- COMMAND_A... -- COMMAND_B...: runs each `t800emu plan SWEEP ...` command
# (or a launcher before it: mpirun) with --csv and --json appended, and fails unless both exit 0
# and write the same bytes to standard output, the CSV and the JSON.
set -u
[ "${1:-}" = "--" ] || { echo "usage: same_output.sh -- A... -- B..." >&2; exit 64; }
shift
tmp=$(mktemp -d "${TMPDIR:-/tmp}/same_output.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT
a=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do a="$a '$1'"; shift; done
[ "${1:-}" = "--" ] || { echo "same_output: no second command" >&2; exit 64; }
shift
status=0
run() {  # run NAME COMMAND...
  name=$1
  shift
  mkdir "$tmp/$name"
  "$@" --csv "$tmp/$name/cases.csv" --json "$tmp/$name/cases.json" >"$tmp/$name/stdout" 2>"$tmp/$name/stderr"
  got=$?
  cat "$tmp/$name/stderr" >&2
  [ "$got" -eq 0 ] || { echo "same_output: '$*' exited with $got" >&2; status=1; }
}
run b "$@"
eval "set -- $a"
run a "$@"
for f in stdout cases.csv cases.json; do
  cmp "$tmp/a/$f" "$tmp/b/$f" || { echo "same_output: $f differs" >&2; status=1; }
done
[ "$(wc -l <"$tmp/a/cases.csv")" -ge 2 ] || { echo "same_output: the CSV holds no row" >&2; status=1; }
head -4 "$tmp/a/stdout"
exit $status
