#!/usr/bin/env bash
# The build options of docs/install.md configure: tests and benchmarks off
# (no GTest, no Google Benchmark needed; every test target behind its
# guard). Configure only: a full second build would take minutes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for opts in "-DMARSIM_BUILD_TESTS=OFF -DMARSIM_BUILD_BENCHMARKS=OFF" "-DMARSIM_BUILD_TESTS=OFF" \
            "-DMARSIM_BUILD_BENCHMARKS=OFF"; do
  rm -rf "$tmp/b"
  # shellcheck disable=SC2086
  cmake -S "$here" -B "$tmp/b" -DCMAKE_BUILD_TYPE=Release $opts > "$tmp/log" 2>&1 ||
    { cat "$tmp/log"; echo "FAIL: cmake $opts does not configure" >&2; exit 1; }
  case "$opts" in
    *TESTS=OFF*) ! grep -rq "gtest" "$tmp/b/CTestTestfile.cmake" 2>/dev/null ||
                   { echo "FAIL: $opts still registers GoogleTest tests" >&2; exit 1; } ;;
  esac
done
echo "1 passed, 0 failed"
