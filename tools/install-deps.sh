#!/usr/bin/env bash
# Installs t800emu's build and test dependencies from Debian's archive (idempotent).
set -euo pipefail
packages=(g++ cmake ninja-build libboost-dev libboost-program-options-dev libfmt-dev catch2
          nlohmann-json3-dev liborocos-kdl-dev clang libclang-rt-14-dev graphviz
          chromium fonts-dejavu-core libpng-dev
          libtomlplusplus-dev libopenmpi-dev openmpi-bin python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get install -y --no-install-recommends "${missing[@]}" || {
  $sudo apt-get update
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}
