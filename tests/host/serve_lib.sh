# Shared by serve_plant.sh and serve_fuzz.sh (sourced; needs $bin and $tmp): starts
# `t800emu serve` on a free loopback port, and stops whatever it started on exit.
server=
cleanup() { [ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

# start_server ARGS...: sets $server and $port; its stdout and stderr go to $tmp/serve.out, .err.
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
