#!/bin/sh
# same_output_twice.sh T800EMU TOPOLOGY FORMAT PERIODS
#
# Runs `T800EMU run TOPOLOGY --format FORMAT --periods PERIODS` twice and fails unless both runs
# succeed and their reports are identical byte for byte. The second run has a different
# environment on purpose: glibc fills fresh heap memory with a pattern (MALLOC_PERTURB_), and the
# address layout differs anyway, so a report that depends on uninitialised memory or on pointer
# order shows up as a difference. TOPOLOGY "-" means the embedded default (no file argument).
set -u
[ $# -eq 4 ] || { echo "usage: same_output_twice.sh T800EMU TOPOLOGY FORMAT PERIODS" >&2; exit 64; }
bin=$1 topology=$2 format=$3 periods=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/same_output.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT

set -- --format "$format" --periods "$periods"
[ "$topology" = - ] || set -- run "$topology" "$@"
"$bin" "$@" >"$tmp/first" || { echo "first run failed: $bin $*" >&2; exit 1; }
MALLOC_PERTURB_=165 "$bin" "$@" >"$tmp/second" || { echo "second run failed: $bin $*" >&2; exit 1; }
[ -s "$tmp/first" ] || { echo "empty report: $bin $*" >&2; exit 1; }
if ! cmp -s "$tmp/first" "$tmp/second"; then
  echo "the two reports differ: $bin $*" >&2
  diff "$tmp/first" "$tmp/second" >&2
  exit 1
fi
echo "identical reports ($(wc -c <"$tmp/first") bytes): $bin $*"
