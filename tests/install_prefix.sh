#!/usr/bin/env bash
# The install.prefix fixture: cmake --install of the build into
# $MARSIM_TEST_PREFIX, once, for the tests that read an install
# (install.consumer, tools.help_version).
set -euo pipefail
build="${BUILD_DIR:?}"
prefix="${MARSIM_TEST_PREFIX:?}"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
[ -x "$prefix/bin/marsim-solo" ] || { echo "FAIL: the install has no bin/marsim-solo" >&2; exit 1; }
echo "1 passed, 0 failed"
