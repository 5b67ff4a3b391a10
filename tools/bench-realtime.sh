#!/usr/bin/env sh
# The realtime host link's lag (docs/real-time.md): `serve --pacing realtime` holds each period's
# request to the host's steady clock; this runs it against `plant` on loopback for SECONDS and
# prints the lag distribution serve logs. A benchmark, run on purpose: the numbers are the host's.
#   tools/bench-realtime.sh [SECONDS] [TOPOLOGY] [build/release/tools/t800emu]
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-10}
top=${2:-topologies/single-host.top}
bin=${3:-build/release/tools/t800emu}
periods=$((seconds * 1000))
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$bin" serve "$top" --listen 127.0.0.1:0 --pacing realtime --periods "$periods" > /dev/null 2> "$log" &
server=$!
while ! grep -q "listening on" "$log"; do sleep 0.05; done
port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$log")
"$bin" plant "$top" --connect "127.0.0.1:$port" --periods "$periods" > /dev/null
wait "$server"
echo "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $top, $periods periods of 1 ms:"
grep "realtime:" "$log" | sed 's/^t800emu: serve: [^ ]* //'
