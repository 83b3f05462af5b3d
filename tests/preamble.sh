# The start of a single-process test script: strict mode, the source and
# build folders, a temporary folder removed at exit, and fail().
#   source "$(dirname "$0")/preamble.sh"
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The build installed under a prefix: the install.prefix fixture's
# ($MARSIM_TEST_PREFIX, made once for the tests that read it), else a
# cmake --install of our own into $tmp/prefix.
#   prefix="$(installed_prefix)"
installed_prefix() {
  if [ -n "${MARSIM_TEST_PREFIX:-}" ] && [ -x "$MARSIM_TEST_PREFIX/bin/marsim-solo" ]; then
    echo "$MARSIM_TEST_PREFIX"
    return
  fi
  cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
  echo "$tmp/prefix"
}
