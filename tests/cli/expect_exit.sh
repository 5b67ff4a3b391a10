#!/bin/sh
# expect_exit.sh CODE [-o REGEX]... [-e REGEX]... [-n] [--] COMMAND [ARG...]
#
# Runs COMMAND and fails (exit 1) unless it exits with CODE, its standard output matches every
# -o extended regular expression and its standard error every -e one (grep -E, line by line).
# With -n ("nothing written"), standard output must also be empty, and COMMAND is run a second
# time with "--output DIR/report" appended: it must exit with CODE again and leave DIR empty
# (no report, no temporary file). The command's output is passed through for the test log.
# Used by tests/cli and tests/corpus: a plain add_test with PASS_REGULAR_EXPRESSION would ignore
# the exit code.
set -u

usage() {
  echo "usage: expect_exit.sh CODE [-o REGEX]... [-e REGEX]... [-n] [--] COMMAND [ARG...]" >&2
  exit 64
}

[ $# -ge 2 ] || usage
want=$1
shift
case $want in
  '' | *[!0-9]*) usage ;;
esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/expect_exit.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/o" "$tmp/e" "$tmp/written" || exit 70

# Patterns are kept one a file, so they may hold any character.
n=0
nothing_written=0
while [ $# -gt 0 ]; do
  case $1 in
    -n) nothing_written=1; shift ;;
    -o | -e)
      [ $# -ge 2 ] || usage
      n=$((n + 1))
      printf '%s' "$2" >"$tmp/${1#-}/$n"
      shift 2
      ;;
    --) shift; break ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || usage

"$@" >"$tmp/out" 2>"$tmp/err"
got=$?
cat "$tmp/out"
cat "$tmp/err" >&2

status=0
if [ "$got" -ne "$want" ]; then
  echo "expect_exit: '$*' exited with $got, expected $want" >&2
  status=1
fi
for stream in o e; do
  if [ "$stream" = o ]; then file=$tmp/out name="standard output"; else file=$tmp/err name="standard error"; fi
  for p in "$tmp/$stream"/*; do
    [ -f "$p" ] || continue
    re=$(cat "$p")
    if ! grep -Eq -- "$re" "$file"; then
      echo "expect_exit: $name does not match /$re/" >&2
      status=1
    fi
  done
done
if [ "$nothing_written" -eq 1 ]; then
  if [ -s "$tmp/out" ]; then
    echo "expect_exit: standard output is not empty" >&2
    status=1
  fi
  "$@" --output "$tmp/written/report" >"$tmp/out2" 2>"$tmp/err2"
  got=$?
  if [ "$got" -ne "$want" ]; then
    echo "expect_exit: '$* --output ...' exited with $got, expected $want" >&2
    status=1
  fi
  if [ -s "$tmp/out2" ]; then
    echo "expect_exit: standard output is not empty with --output" >&2
    status=1
  fi
  if [ -n "$(ls -A "$tmp/written")" ]; then
    echo "expect_exit: --output left files behind: $(ls -A "$tmp/written")" >&2
    status=1
  fi
fi
exit $status
