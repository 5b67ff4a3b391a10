#!/bin/sh
# serve_plant.sh T800EMU TOPOLOGIES_DIR PLANT_PY CASE — the two ends of the host link as a user
# runs them, on loopback only (docs/real-time.md). Every process it starts, it stops.
#   lockstep  serve + plant give, byte for byte, the report of the same run in one process
#   realtime  1 ms periods for 2 s held to the host clock; the lag is logged
#   python    the standard-library Python plant closes the loop with serve
#   bad_peer  a peer that sends noise is refused and logged; the next client is served
#   interrupt Ctrl-C stops a waiting server with exit 130
set -u
bin=$1 tops=$2 py=$3 case=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/serve_plant.XXXXXX") || exit 70
server=
cleanup() { [ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- serve's log:"; cat "$tmp/serve.err"; exit 1; }

# start_server ARGS...: serve on a free loopback port; sets $server and $port.
start_server() {
  "$bin" serve --listen 127.0.0.1:0 "$@" > "$tmp/serve.out" 2> "$tmp/serve.err" &
  server=$!
  i=0
  while ! grep -q "listening on" "$tmp/serve.err" 2>/dev/null; do
    i=$((i + 1)); [ $i -gt 200 ] && fail "serve did not start listening"
    kill -0 "$server" 2>/dev/null || fail "serve exited before listening"
    sleep 0.05
  done
  port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$tmp/serve.err")
}
wait_server() {  # wait_server CODE
  wait "$server"; code=$?; server=
  [ "$code" -eq "$1" ] || fail "serve exited $code, expected $1"
}

case $case in
  lockstep)
    start_server "$tops/single-host.top" --periods 200
    "$bin" plant "$tops/single-host.top" --connect "127.0.0.1:$port" --periods 200 > "$tmp/plant.out" || fail "plant failed"
    wait_server 0
    "$bin" run "$tops/single-host.top" --periods 200 > "$tmp/run.out" || fail "run failed"
    cmp "$tmp/run.out" "$tmp/serve.out" || { diff "$tmp/run.out" "$tmp/serve.out"; fail "the served report differs from the run's"; }
    grep -q "^plant: 201 samples taken, 200 torque messages applied$" "$tmp/plant.out" || fail "plant's summary: $(cat "$tmp/plant.out")"
    ;;
  realtime)
    start_server "$tops/single-host.top" --periods 2000 --pacing realtime
    "$bin" plant "$tops/single-host.top" --connect "127.0.0.1:$port" --periods 2000 > /dev/null || fail "plant failed"
    wait_server 0
    grep -Eq "realtime: [0-9]+ periods, lag behind the host clock p50 [0-9]+ us, p99 [0-9]+ us, max [0-9]+ us; [0-9]+ overruns?" "$tmp/serve.err" || fail "no lag report"
    grep -q "^deadline 1000 us: met 2000/2000" "$tmp/serve.out" || fail "no report of 2000 periods"
    ;;
  python)
    start_server "$tops/single-host.top" --periods 200
    python3 "$py" 127.0.0.1 "$port" > "$tmp/py.out" || fail "the Python plant failed: $(cat "$tmp/py.out")"
    wait_server 0
    grep -q "^201 samples; worst tracking error 0\.0" "$tmp/py.out" || fail "python: $(cat "$tmp/py.out")"
    grep -q "tracking (Python plant): worst |q - q_d|" "$tmp/serve.out" || fail "the Python plant's metric is not in the report"
    ;;
  bad_peer)
    start_server "$tops/single-host.top" --periods 50 --clients 2
    python3 -c "import socket,sys; s=socket.create_connection(('127.0.0.1',int(sys.argv[1]))); s.sendall(b'\xff\xff\xff\x7fgarbage'); print(b''.join(iter(lambda: s.recv(4096), b''))); s.close()" "$port" > "$tmp/noise.out" \
      || fail "the noisy peer could not connect"
    "$bin" plant "$tops/single-host.top" --connect "127.0.0.1:$port" --periods 50 > /dev/null || fail "plant failed after the noise"
    wait_server 0
    grep -q "refused: frame length 2147483647" "$tmp/serve.err" || fail "the noise was not logged"
    grep -q "run complete, 50 periods" "$tmp/serve.err" || fail "the next client was not served"
    grep -q "frame length 2147483647" "$tmp/noise.out" || fail "the noisy peer got no error frame: $(cat "$tmp/noise.out")"
    ;;
  interrupt)
    start_server "$tops/single-host.top" --clients 0
    kill -INT "$server"
    wait_server 130
    ;;
  *) echo "unknown case $case"; exit 64 ;;
esac
echo "ok: $case"
