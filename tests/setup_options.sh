#!/usr/bin/env bash
# scripts/setup.sh's configure options, with cmake, ninja and dpkg-query
# replaced by stand-ins that record their arguments (nothing is installed,
# configured or built): a new folder under --run is configured for Ninja
# without the tests' parts; a second --run adds nothing; setup without
# --run turns them back on once; CMAKE_GENERATOR and a folder configured
# before keep their generator.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir "$tmp/bin"
cat > "$tmp/bin/cmake" <<'SH'
#!/usr/bin/env bash
if [ "$1" = -S ]; then
  echo "$*" >> "$CALLS"
  b=""; prev=""; for a in "$@"; do [ "$prev" = -B ] && b="$a"; prev="$a"; done
  mkdir -p "$b" && touch "$b/CMakeCache.txt"
fi
SH
printf '#!/bin/sh\necho "install ok installed"\n' > "$tmp/bin/dpkg-query"
printf '#!/bin/sh\nexit 0\n' > "$tmp/bin/ninja"
printf '#!/bin/sh\nexit 0\n' > "$tmp/bin/npm"
chmod +x "$tmp/bin/"*
export CALLS="$tmp/calls" PATH="$tmp/bin:$PATH"
unset CMAKE_GENERATOR
b="$tmp/build"
trim=(-DMARSIM_BUILD_TESTS=OFF -DMARSIM_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON -DMARSIM_BUILD_JAVA=OFF -DCMAKE_UNITY_BUILD=ON -DMARSIM_ISAS=native)
untrim=(-DMARSIM_BUILD_TESTS=ON -DMARSIM_BUILD_BENCHMARKS=ON -DCMAKE_DISABLE_FIND_PACKAGE_MPI=OFF -DMARSIM_BUILD_JAVA=AUTO -DCMAKE_UNITY_BUILD=OFF -UMARSIM_ISAS)
step() {  # step EXPECTED SETUP-ARGS...: the configure's options after -DCMAKE_BUILD_TYPE=Release
  local want="$1"; shift
  : > "$CALLS"
  "$here/scripts/setup.sh" "$@" > "$tmp/out" 2>&1 || { cat "$tmp/out"; fail "setup.sh $* failed"; }
  local got; got="$(cat "$CALLS")"
  [ "$got" = "-S $here -B $b -DCMAKE_BUILD_TYPE=Release$want" ] ||
    fail "setup.sh $*: configured with '$got', expected '$want'"
}
step " -G Ninja ${trim[*]}" --run "$b"
[ -f "$b/.marsim-run-only" ] || fail "first --run left no $b/.marsim-run-only"
step "" --run "$b"
step " ${untrim[*]}" "$b"
[ ! -f "$b/.marsim-run-only" ] || fail "setup without --run left $b/.marsim-run-only"
step "" "$b"
step "" --run "$b"
# A new folder without --run: Ninja, nothing trimmed; CMAKE_GENERATOR wins over Ninja.
rm -rf "$b"; step " -G Ninja" "$b"
rm -rf "$b"; CMAKE_GENERATOR="Unix Makefiles" step " ${trim[*]}" --run "$b"
echo "PASS: setup.sh's configure options"
