# The start of a single-process test script: strict mode, the source and
# build folders, a temporary folder removed at exit, and fail().
#   source "$(dirname "$0")/preamble.sh"
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$here/tests/prefix.sh"  # installed_prefix
