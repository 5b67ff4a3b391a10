#!/bin/sh
# serve_fuzz.sh T800EMU TOPOLOGIES_DIR SERVE_FUZZ FRAMES — issue 14's fuzz test: FRAMES random and
# mutated frames at one `t800emu serve` (loopback only), which must answer or close every bad
# one, keep its memory flat, and still serve a real plant afterwards.
set -u
bin=$1 tops=$2 fuzz=$3 frames=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/serve_fuzz.XXXXXX") || exit 70
fail() { echo "FAIL: $*"; tail -20 "$tmp/serve.err"; exit 1; }
rss_kb() { sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\) kB/\1/p' "/proc/$server/status"; }
. "$(dirname "$0")/serve_lib.sh"

# Under AddressSanitizer freed memory waits in a quarantine (256 MB by default), which would
# read as growth: keep it small, so resident memory measures what the server keeps.
ASAN_OPTIONS="${ASAN_OPTIONS:-}:quarantine_size_mb=1:thread_local_quarantine_size_kb=64"
export ASAN_OPTIONS
start_server "$tops/single-host.top" --clients 0 --periods 1000
# The paper's controller (its hello names it paper-2dof): 8 sample values, 2 torques, 1 ms.
"$fuzz" "$port" 2000 1 paper-2dof 8 2 1000000 || fail "warm-up"
before=$(rss_kb)
"$fuzz" "$port" "$frames" 2 paper-2dof 8 2 1000000 || fail "fuzz"
after=$(rss_kb)
echo "serve's resident memory: $before kB after 2000 bad frames, $after kB after $frames more"
[ $((after - before)) -lt 16384 ] || fail "memory grew by $((after - before)) kB"
"$bin" plant "$tops/single-host.top" --connect "127.0.0.1:$port" --periods 1000 > /dev/null || fail "a real plant was not served after the fuzz"
grep -q "run complete, 1000 periods" "$tmp/serve.err" || fail "the real plant's run did not complete"
kill -INT "$server"
wait "$server"; code=$?; server=
[ "$code" -eq 130 ] || fail "serve exited $code after Ctrl-C, expected 130"
echo "ok"
