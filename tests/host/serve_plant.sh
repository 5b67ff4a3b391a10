#!/bin/sh
# serve_plant.sh T800EMU TOPOLOGIES_DIR PLANT_PY CASE — the two ends of the host link as a user
# runs them, on loopback only (docs/real-time.md). Every process it starts, it stops.
#   lockstep  serve + plant give, byte for byte, the report of the same run in one process
#   realtime  1 ms periods for 2 s held to the host clock; the lag is logged
#   python    the standard-library Python plant closes the loop with serve
#   bad_peer  a peer that sends noise is refused and logged; the next client is served
#   plant_quits  a plant that disconnects mid-run: logged, the report of the periods so far printed
#   interrupt Ctrl-C stops a waiting server with exit 130
set -u
bin=$1 tops=$2 py=$3 case=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/serve_plant.XXXXXX") || exit 70
fail() { echo "FAIL: $*"; echo "--- serve's log:"; cat "$tmp/serve.err"; exit 1; }
. "$(dirname "$0")/serve_lib.sh"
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
  plant_quits)
    # A plant that answers five requests, then goes away: the run's report of its periods so far.
    start_server "$tops/single-host.top" --periods 50
    python3 - "$port" <<'PY' || fail "the quitting plant could not run"
import socket, struct, sys
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])))
def frame():
    n = struct.unpack("<I", s.recv(4, socket.MSG_WAITALL))[0]
    return s.recv(n, socket.MSG_WAITALL)
hello = frame()
body = bytearray(hello[1:]); body[2] = 1          # the same hello, as the plant
s.sendall(struct.pack("<IB", len(body) + 1, 1) + bytes(body))
answered = 0
while answered < 5:
    f = frame()
    if f[0] == 2:                                  # a request: period k's sample
        k = struct.unpack_from("<Q", f, 1)[0]
        s.sendall(struct.pack("<IBQH8d", 1 + 8 + 2 + 64, 3, k, 8, 0.3, 0.6, 0.3, 0.6, 0, 0, 0, 0))
        answered += 1
s.close()
PY
    wait_server 0
    grep -Eq "run failed: .*the peer (closed the connection|went away)" "$tmp/serve.err" || fail "the disconnect was not logged"
    grep -Eq "the run ended after [0-9]+ of 50 periods" "$tmp/serve.out" || fail "no report of the periods so far: $(cat "$tmp/serve.out")"
    ;;
  interrupt)
    start_server "$tops/single-host.top" --clients 0
    kill -INT "$server"
    wait_server 130
    ;;
  *) echo "unknown case $case"; exit 64 ;;
esac
echo "ok: $case"
