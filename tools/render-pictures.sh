#!/usr/bin/env sh
# Regenerates the pictures docs/ embeds (docs/pictures.md): each drawn by t800emu as SVG, then
# rendered to PNG in headless Chromium (tools/render-png.sh). Run after a change that moves them:
#   tools/render-pictures.sh [build/release/tools/t800emu]
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build/release/tools/t800emu}
out=docs/pictures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
"$bin" run topologies/single.top --periods 20 --svg "$tmp/single-timeline.svg" >/dev/null
"$bin" run topologies/pipeline4.top --periods 20 --svg "$tmp/pipeline4-timeline.svg" >/dev/null
"$bin" run topologies/farm3.top --periods 20 --svg "$tmp/farm3-timeline.svg" >/dev/null
"$bin" run topologies/puma560-pipeline6.top --periods 6 --trace-periods 2:3 --param plant.timing=ideal --svg "$tmp/puma560-pipeline6-timeline.svg" >/dev/null
"$bin" compare topologies/single.top topologies/pipeline4.top topologies/farm3.top topologies/farm7.top topologies/tree7.top \
  --periods 20 --svg "$tmp/compare.svg" >/dev/null
for svg in "$tmp"/*.svg; do
  name=$(basename "$svg" .svg)
  sh tools/render-png.sh "$svg" "$out/$name.png"
  echo "$out/$name.png"
done
