#!/usr/bin/env bash
# Sets up (packages, build) and runs the whole test suite with CTest.
# Usage: scripts/test.sh [--sanitize] [--build-only | --tests-only] [CTEST ARGS...]
#   --sanitize  builds a second tree (build-asan, or $BUILD_DIR_ASAN) with
#               AddressSanitizer and UndefinedBehaviorSanitizer
#               (-DMARSIM_SANITIZE=ON; -O1 with line tables, no benchmarks,
#               no Java jar; each library a unity source, as the first run
#               builds them (setup.sh --run): 909 -> 785 CPU-s, and the suite
#               then sees a unity build break while the normal tree still
#               compiles every file on its own)
#               and runs the tests labelled unit and sanitize there (the
#               in-process tests, the hostile-bus and fault tests:
#               tests/CMakeLists.txt); any sanitizer report fails the test
#               that triggered it. CTEST ARGS replace the label filter.
#               With MARSIM_KERNELS_PREBUILT=DIR (.ci/run: the normal
#               build) it links the Taylor kernels DIR compiled instead of
#               compiling them again (cmake/MarsimPrebuiltKernels.cmake).
#   --build-only  sets up and builds, runs no test (.ci/run builds the
#               sanitizer tree while the normal suite runs).
#   --tests-only  runs the tests of a tree set up and built already (.ci/run,
#               after --build-only), without setting it up again.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
sanitize=0 build_only=0 setup=1
if [ "${1:-}" = "--sanitize" ]; then
  sanitize=1
  shift
fi
if [ "${1:-}" = "--build-only" ]; then  # set up and build, run no test (.ci/run)
  build_only=1
  shift
elif [ "${1:-}" = "--tests-only" ]; then  # the tree is set up and built (.ci/run)
  setup=0
  shift
fi
if [ "$sanitize" = 1 ]; then
  build="${BUILD_DIR_ASAN:-$here/build-asan}"
  # Reports end the process (abort_on_error gives a signal a test cannot
  # mistake for an ordinary exit status); leaks are reported too. liblcm and
  # glib are not instrumented: their reports are suppressed by name only
  # (scripts/sanitizer.supp says which and why).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/scripts/sanitizer.supp:print_suppressions=0}"
  # No Java jar either: no test of the two labels uses it.
  [ "$setup" = 0 ] || "$here/scripts/setup.sh" "$build" -DMARSIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DMARSIM_BUILD_BENCHMARKS=OFF -DMARSIM_BUILD_JAVA=OFF -DCMAKE_UNITY_BUILD=ON \
    "-DMARSIM_KERNELS_PREBUILT=${MARSIM_KERNELS_PREBUILT:-}"
  [ $# -gt 0 ] || set -- -L 'unit|sanitize'
else
  build="${BUILD_DIR:-$here/build}"
  [ "$setup" = 0 ] || "$here/scripts/setup.sh" "$build"
fi
[ "$setup" = 1 ] || [ -f "$build/CTestTestfile.cmake" ] || { echo "test.sh: $build is not set up (scripts/test.sh without --tests-only)" >&2; exit 2; }
[ "$build_only" = 0 ] || exit 0
cd "$build"
# The sanitizer suite runs two tests a core: its system tests wait on their
# processes about half the time (alone at -j2 on 2 cores: 74 s, 78 CPU-s),
# so the unit tests fill the wait (the whole suite on a clone of 7d7c1f1,
# longest first: 131 s at -j2, 107 at -j3, 71-81 at -j4). The normal suite
# shares the machine with the sanitizer build in CI (.ci/run), which takes
# whatever it leaves.
jobs="$(nproc)"
[ "$sanitize" = 0 ] || jobs=$((2 * jobs))
ctest --output-on-failure -j"$jobs" "$@"
