#!/usr/bin/env bash
# tests/fuzz/run.sh HARNESS SECONDS [LIBFUZZER_FLAG...]
#
# Builds a fuzz harness (fuzz preset, clang) and runs it for SECONDS, seeded with the shipped
# topologies and the bad-input corpus, with the format's dictionary. HARNESS is topology_fuzz
# (the parser), run_fuzz (parse and emulate one period) or host_frame_fuzz (the host link's
# frame decoder, unseeded). Exits non-zero on any crash, sanitizer report, leak, timeout (one
# input > 10 s, 30 s for run_fuzz) or memory blow-up (> 2 GiB); the input that did it is written
# to build/fuzz/artifacts/. New inputs found go to build/fuzz/corpus-HARNESS, kept between runs.
# Used by .ci/run; docs/reliability.md has longer runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
usage="usage: tests/fuzz/run.sh topology_fuzz|run_fuzz|host_frame_fuzz|occam2_fuzz SECONDS [LIBFUZZER_FLAG...]"
harness=${1:?$usage}
seconds=${2:?$usage}
shift 2
case $harness in
  topology_fuzz) timeout=10 ;;
  run_fuzz) timeout=30 ;;
  host_frame_fuzz) timeout=10 ;;
  occam2_fuzz) timeout=10 dict=tests/fuzz/occam2.dict seeds="tests/occam2/good tests/occam2/bad" ;;
  *) echo "$usage" >&2; exit 64 ;;
esac
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target "$harness"
mkdir -p "build/fuzz/corpus-$harness" build/fuzz/artifacts
if [[ $harness == host_frame_fuzz ]]; then  # binary frames: no text seeds, no dictionary
  exec "build/fuzz/tests/fuzz/$harness" -max_len=4096 -timeout="$timeout" -rss_limit_mb=2048 \
    -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/ "$@" "build/fuzz/corpus-$harness"
fi
exec "build/fuzz/tests/fuzz/$harness" -dict="${dict:-tests/fuzz/topology.dict}" -max_len=8192 -timeout="$timeout" \
  -rss_limit_mb=2048 -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/ \
  "$@" "build/fuzz/corpus-$harness" ${seeds:-topologies tests/corpus}
