#!/bin/sh
# run_program.sh T800EMU PROGRAM.occ EXPECTED [STDIN [OPTION...]]
# Runs `t800emu run PROGRAM.occ [OPTION...] < STDIN` and checks it exits 0 and its standard
# output: equal to EXPECTED (a .expected file), or line by line matching EXPECTED (a .regex
# file, one extended regular expression per line, as many lines as the output).
set -u
bin=$1 program=$2 expected=$3
input=${4:-/dev/null}
shift 3
[ $# -gt 0 ] && shift
out=$(mktemp) || exit 1
trap 'rm -f "$out"' EXIT
"$bin" run "$program" "$@" <"$input" >"$out"
code=$?
if [ "$code" -ne 0 ]; then echo "exit $code, expected 0" >&2; exit 1; fi
case $expected in
  *.expected) cmp "$out" "$expected" || { echo "stdout differs:" >&2; cat "$out" >&2; exit 1; } ;;
  *.regex)
    [ "$(wc -l <"$out")" -eq "$(wc -l <"$expected")" ] || { echo "line count differs:" >&2; cat "$out" >&2; exit 1; }
    n=0
    while IFS= read -r pattern; do
      n=$((n + 1))
      sed -n "${n}p" "$out" | grep -Eq -- "$pattern" || { echo "line $n does not match $pattern:" >&2; cat "$out" >&2; exit 1; }
    done <"$expected"
    ;;
  *) echo "EXPECTED must be .expected or .regex" >&2; exit 2 ;;
esac
