#!/usr/bin/env bash
# The build options of docs/install.md configure: tests and benchmarks off
# (no GTest, no Google Benchmark needed; every test target behind its
# guard). Configure only: a full second build would take minutes. One
# configure with both off: benchmarks off with tests on is the sanitizer
# build's own configuration (scripts/test.sh --sanitize), and each guard
# is independent of the other.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
opts=(-DMARSIM_BUILD_TESTS=OFF -DMARSIM_BUILD_BENCHMARKS=OFF)
cmake -S "$here" -B "$tmp/b" -DCMAKE_BUILD_TYPE=Release "${opts[@]}" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; echo "FAIL: cmake ${opts[*]} does not configure" >&2; exit 1; }
! grep -rq "gtest" "$tmp/b/CTestTestfile.cmake" 2>/dev/null ||
  { echo "FAIL: ${opts[*]} still registers GoogleTest tests" >&2; exit 1; }
echo "1 passed, 0 failed"
