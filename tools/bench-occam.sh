#!/bin/sh
# bench-occam.sh [T800EMU]: the occam interpreter's benchmark (not a test). Runs the occam 2-DOF
# controller every 1 ms for 100000 periods (tools/bench-controller.occ: the shipped controller's
# own workspace and levels, high priority) and the C++ kernel on topologies/single.top for as
# many periods, each three times, and prints for each the best host time and how much faster
# than real time it runs: the emulated time over the host time, and the processor's busy time
# (the T800 work emulated) over the host time. docs/occam.md quotes it. Same machine, same
# run: only the ratios compare.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
periods=100000  # tools/bench-controller.occ's
bin=${1:-$here/../build/release/tools/t800emu}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-occam.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
best() {  # best of three wall times of "$@", in seconds
  b=""
  for _ in 1 2 3; do
    s=$(date +%s.%N)
    "$@"
    e=$(date +%s.%N)
    b=$(awk -v s="$s" -v e="$e" -v b="$b" 'BEGIN { t = e - s; if (b == "" || t < b) b = t; printf "%.6f", b }')
  done
  echo "$b"
}
occam_s=$(best sh -c '"$0" run "$1" --priority high --max-time 1000 --report "$2" </dev/null >/dev/null 2>&1' "$bin" \
  "$here/bench-controller.occ" "$tmp/occam.json")
cpp_s=$(best sh -c '"$0" run "$1" --periods "$2" --format json -o "$3" >/dev/null 2>&1' "$bin" \
  "$here/../topologies/single.top" "$periods" "$tmp/cpp.json")
ideal_s=$(best sh -c '"$0" run "$1" --periods "$2" --param plant.timing=ideal --format json -o "$3" >/dev/null 2>&1' "$bin" \
  "$here/../topologies/single.top" "$periods" "$tmp/ideal.json")
python3 - "$tmp/occam.json" "$tmp/cpp.json" "$occam_s" "$cpp_s" "$periods" "$tmp/ideal.json" "$ideal_s" <<'PY'
import json, sys
occam, cpp = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
occam_s, cpp_s, periods = float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
o_emul, o_busy = occam["emulated_us"] * 1e-6, occam["busy_us"] * 1e-6
print(f"occam bench-controller.occ, {periods} periods: host {occam_s:.3f} s; emulated {o_emul:.3f} s "
      f"({o_emul / occam_s:.0f}x real time), T800 busy {o_busy:.3f} s ({o_busy / occam_s:.0f}x)")
c_emul = cpp["emulated_s"]
c_busy = sum(p["busy_share"] for p in cpp["processors"]) * c_emul
busy = f", T800 busy {c_busy:.3f} s ({c_busy / cpp_s:.0f}x)"
print(f"C++ single.top, {periods} periods: host {cpp_s:.3f} s; emulated {c_emul:.3f} s "
      f"({c_emul / cpp_s:.0f}x real time){busy}")
ideal, ideal_s = json.load(open(sys.argv[6])), float(sys.argv[7])
i_emul = ideal["emulated_s"]
print(f"C++ single.top, plant.timing=ideal (no robot simulation between samples), {periods} periods: host {ideal_s:.3f} s; "
      f"emulated {i_emul:.3f} s ({i_emul / ideal_s:.0f}x real time)")
PY
