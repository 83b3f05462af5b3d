#!/usr/bin/env bash
# Installs the Debian packages marsim needs (only those missing) and builds it.
# Usage: scripts/setup.sh [BUILD_DIR [CMAKE OPTIONS...]]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
build="${1:-$here/build}"

packages=(build-essential cmake liblcm-dev liblcm-bin libeigen3-dev libboost-dev
          libboost-program-options-dev libgtest-dev libbenchmark-dev iproute2 bc procps
          util-linux nlohmann-json3-dev libsodium-dev)
# marsim-sweep over MPI (optional at build time), the study's figures.
packages+=(libboost-mpi-dev openmpi-bin gnuplot-nox)
# Python log reader (python/marsim_log.py); the live view's browser test (Chromium).
packages+=(python3-numpy python3-jsonschema chromium)
# The Java message types and lcm-spy (java/, scripts/spy.sh).
packages+=(liblcm-java libjchart2d-java default-jdk-headless)
command -v npm >/dev/null || packages+=(npm)  # three.js for the live view (below)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The live view's JavaScript: three.js (MIT) from the npm registry into view/node_modules.
if [ ! -f "$here/view/node_modules/three/package.json" ]; then
  (cd "$here/view" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "${@:2}" >/dev/null
cmake --build "$build" -j"$(nproc)"
