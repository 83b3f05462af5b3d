#!/usr/bin/env bash
# Installs the Debian packages marsim needs (only those missing) and builds it,
# saying what it does, one line a phase, with CMake's build progress.
# Usage: scripts/setup.sh [--run] [--view] [BUILD_DIR [CMAKE OPTIONS...]]   (default: build)
#   --run   what flying needs, no more: the build's and the run's packages
#           (no test, figure, browser, Java or MPI packages) and the run's
#           executables only (marsim-solo, -integrator, -guidance,
#           -atmosphere, -logger, -log): scripts/run.sh's first run.
#   --view  with --run: also what the live view needs (npm's three.js, the
#           Python message types).
#   Without --run: every package of the test suite, the study and the tools,
#   and every target (scripts/test.sh).
# A new build folder is configured for Ninja (ninja-build, one of the
# flying packages) unless CMAKE_GENERATOR says otherwise: Ninja compiles a
# library's files while the libraries below it still build, where make
# waits for each whole target (docs/install.md, "The first run"). A build
# folder configured before keeps its generator.
# --run configures a new build folder without what flying does not use:
# no tests (their configure looks for GTest and Python), no benchmarks, no
# MPI for marsim-sweep, no Java jar; and a unity build (each library's
# files compiled as one source: their headers parsed once; 379 -> 332
# CPU-seconds of a first build (docs/install.md); the kernels stay split);
# and the propagators and kernels for this CPU's best instruction set only
# (MARSIM_ISAS=native: one kernel set, not the baseline's and x86-64-v3's;
# --isa baseline is then refused as not built). Setup without
# --run later turns them back on (and unity off) in that folder
# (BUILD_DIR/.marsim-run-only records the trim).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
run_only=0 view=0
while [ $# -gt 0 ]; do
  case "$1" in
    --run) run_only=1; shift ;;
    --view) view=1; shift ;;
    *) break ;;
  esac
done
build="${1:-$here/build}"

# Flying: the compiler, CMake, LCM, Eigen, Boost, JSON, libsodium, and the
# tools run.sh uses (ip and unshare for its private network namespace).
packages=(build-essential cmake ninja-build liblcm-dev liblcm-bin libeigen3-dev libboost-dev
          libboost-program-options-dev iproute2 bc procps util-linux nlohmann-json3-dev libsodium-dev)
if [ "$run_only" = 0 ]; then
  # The tests and benchmarks; marsim-sweep over MPI (optional at build time).
  packages+=(libgtest-dev libbenchmark-dev libboost-mpi-dev openmpi-bin)
  # Python log reader (python/marsim_log.py); the live view's browser test (Chromium).
  packages+=(python3-numpy python3-jsonschema chromium)
  # The figures: the study's Results chapter (scripts/results.py) and the
  # thesis and workshop figures (scripts/plots.sh, scripts/figures.py).
  packages+=(python3-matplotlib)
  # The Java message types and lcm-spy (java/, scripts/spy.sh).
  packages+=(liblcm-java libjchart2d-java default-jdk-headless)
fi
if [ "$run_only" = 0 ] || [ "$view" = 1 ]; then
  command -v npm >/dev/null || packages+=(npm)  # three.js for the live view (below)
  packages+=(python3)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]} (apt-get)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "setup: packages present"
fi

# The live view's JavaScript: three.js (MIT) from the npm registry into view/node_modules.
if { [ "$run_only" = 0 ] || [ "$view" = 1 ]; } && [ ! -f "$here/view/node_modules/three/package.json" ]; then
  echo "setup: three.js for the live view (npm ci)"
  (cd "$here/view" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
options=()
trim="$build/.marsim-run-only"  # --run configured this folder without the tests' parts
if [ ! -f "$build/CMakeCache.txt" ]; then
  [ -n "${CMAKE_GENERATOR:-}" ] || ! command -v ninja > /dev/null || options+=(-G Ninja)
  if [ "$run_only" = 1 ]; then
    options+=(-DMARSIM_BUILD_TESTS=OFF -DMARSIM_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON
              -DMARSIM_BUILD_JAVA=OFF -DCMAKE_UNITY_BUILD=ON -DMARSIM_ISAS=native)
    mkdir -p "$build" && touch "$trim"
  fi
elif [ "$run_only" = 0 ] && [ -f "$trim" ]; then
  options+=(-DMARSIM_BUILD_TESTS=ON -DMARSIM_BUILD_BENCHMARKS=ON -DCMAKE_DISABLE_FIND_PACKAGE_MPI=OFF
            -DMARSIM_BUILD_JAVA=AUTO -DCMAKE_UNITY_BUILD=OFF -UMARSIM_ISAS)
fi
echo "setup: configuring $build${options[0]:+ (${options[*]})}"
configure_log="$(mktemp)"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "${options[@]+"${options[@]}"}" "${@:2}" > "$configure_log" 2>&1 ||
  { cat "$configure_log"; rm -f "$configure_log"; echo "setup: cmake could not configure $build" >&2; exit 1; }
rm -f "$configure_log"
[ "$run_only" = 1 ] || rm -f "$trim"
if [ "$run_only" = 1 ]; then
  targets=(marsim-solo marsim-integrator marsim-guidance marsim-atmosphere marsim-logger marsim-log)
  [ "$view" = 0 ] || targets+=(marsim_python)
  echo "setup: building ${targets[*]} ($(nproc) jobs)"
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
else
  echo "setup: building everything ($(nproc) jobs)"
  cmake --build "$build" -j"$(nproc)"
fi
echo "setup: done in ${SECONDS} s"
