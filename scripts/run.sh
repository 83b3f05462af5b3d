#!/usr/bin/env bash
# Sets up (packages, build) and runs a scenario. Until the distributed run
# lands, this runs marsim-solo: scripts/run.sh [SCENARIO] [marsim-solo options]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" "$build" >/dev/null
scenario="${1:-$here/scenarios/mars_woolley.ini}"
[ $# -gt 0 ] && shift
out="${OUT_DIR:-$here/out/$(basename "$scenario" .ini)}"
mkdir -p "$out"
"$build/sim/marsim-solo" "$scenario" --summary-json "$out/summary.json" \
  --trajectory-csv "$out/trajectory.csv" "$@"
echo "outputs: $out/summary.json $out/trajectory.csv"
