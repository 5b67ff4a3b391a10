#!/bin/sh
# Runs every fenced example of a Markdown page that has NODE and PROGRAM lines through the real binary
# for a few periods: a documented topology that cannot run is a failing test.
# usage: run_examples.sh T800EMU PAGE.md
set -eu
bin=$1
page=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
awk -v dir="$dir" '
  /^```/ { if (inside) { close(file); inside = 0 } else { inside = 1; n++; file = dir "/example" n ".top" } next }
  inside { print > file }
' "$page"
ran=0
for f in "$dir"/example*.top; do
  [ -e "$f" ] || continue
  grep -q '^PROGRAM ' "$f" && grep -q 'NODE ' "$f" || continue  # whole examples, not syntax fragments
  # an occam program's source lies beside its topology (docs/examples/occam; tests/occam2 runs them)
  grep -q '^PROGRAM occam' "$f" && continue
  if ! "$bin" run "$f" --periods 3 > "$dir/out" 2>&1; then
    echo "example $(basename "$f") of $page does not run:"; cat "$f"; cat "$dir/out"; exit 1
  fi
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "no runnable example in $page"; exit 1; }
echo "$ran examples of $page ran"
