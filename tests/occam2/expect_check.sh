#!/bin/sh
# expect_check.sh CODE REGEX COMMAND [ARG...]
# Runs COMMAND; fails unless it exits with CODE, writes nothing on standard output, and its
# standard error is empty (REGEX "") or exactly one line matching the extended REGEX.
set -u
want=$1
regex=$2
shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/expect_check.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT
"$@" >"$tmp/out" 2>"$tmp/err"
got=$?
cat "$tmp/err"
status=0
if [ "$got" -ne "$want" ]; then echo "expect_check: exit code $got, expected $want" >&2; status=1; fi
if [ -s "$tmp/out" ]; then echo "expect_check: standard output is not empty:" >&2; cat "$tmp/out" >&2; status=1; fi
if [ -z "$regex" ]; then
  if [ -s "$tmp/err" ]; then echo "expect_check: standard error is not empty" >&2; status=1; fi
else
  lines=$(wc -l <"$tmp/err")
  if [ "$lines" -ne 1 ]; then echo "expect_check: $lines lines on standard error, expected 1" >&2; status=1; fi
  if ! grep -Eq -- "$regex" "$tmp/err"; then echo "expect_check: standard error does not match: $regex" >&2; status=1; fi
fi
exit $status
