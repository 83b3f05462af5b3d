# Shared by the multi-process tests: every test runs inside a private
# network namespace of its own, with a loopback multicast route, so no LCM
# traffic leaves the machine and tests running at once never meet.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
export BUILD_DIR="$build"
if [ "${MARSIM_TEST_NETNS:-}" != 1 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    exec env MARSIM_TEST_NETNS=1 unshare -n -- bash "$0" "$@"
  else
    exec env MARSIM_TEST_NETNS=1 unshare -rn -- bash "$0" "$@"
  fi
fi
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
# run.sh: built already (no setup.sh); it makes its own namespaces inside this one.
export MARSIM_SKIP_SETUP=1
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
woolley="$here/scenarios/mars_woolley.ini"
solo="$build/bin/marsim-solo"
runsh="$here/scripts/run.sh"

fail() { echo "FAIL: $*" >&2; exit 1; }
# The build under test was made with -DMARSIM_SANITIZE=ON.
sanitized_build() { grep -q '^MARSIM_SANITIZE:BOOL=ON' "$build/CMakeCache.txt"; }
pass() { echo "1 passed, 0 failed"; }
