#!/usr/bin/env bash
# tests/fuzz/run.sh SECONDS [LIBFUZZER_FLAG...]
#
# Builds the topology fuzzer (fuzz preset, clang) and runs it for SECONDS, seeded with the
# shipped topologies and the bad-input corpus, with the format's dictionary. Exits non-zero on
# any crash, sanitizer report, leak, timeout (one input > 10 s) or memory blow-up (> 2 GiB); the
# input that did it is written to build/fuzz/artifacts/. New inputs found go to build/fuzz/corpus,
# which is kept between runs. Used by .ci/run (60 s); docs/reliability.md has longer runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:?usage: tests/fuzz/run.sh SECONDS [LIBFUZZER_FLAG...]}
shift
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target topology_fuzz
mkdir -p build/fuzz/corpus build/fuzz/artifacts
exec build/fuzz/tests/fuzz/topology_fuzz -dict=tests/fuzz/topology.dict -max_len=8192 -timeout=10 \
  -rss_limit_mb=2048 -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/ \
  "$@" build/fuzz/corpus topologies tests/corpus
