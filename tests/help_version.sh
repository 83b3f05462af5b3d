#!/usr/bin/env bash
# Every tool answers --help (usage on stdout, exit 0) and --version
# ("NAME (marsim X.Y)", X.Y the project() version of CMakeLists.txt, exit 0):
# every executable cmake --install puts in bin/, the build's own tools
# (marsim-inject), marsim-view and the scripts. marsim-log's help names
# every subcommand.
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
version="$(sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
[ -n "$version" ] || fail "no project version in CMakeLists.txt"
prefix="$(installed_prefix)"
tools=("$prefix"/bin/*)
[ ${#tools[@]} -ge 6 ] || fail "only ${#tools[@]} installed executables"
tools+=("$build/bin/marsim-inject" "$here/view/marsim-view")
for s in setup test plots validation compare-commits spy; do tools+=("$here/scripts/$s.sh"); done
failed=0 checked=0
for t in "${tools[@]}"; do
  name="$(basename "$t")"
  if ! timeout 20 "$t" --help > "$tmp/help.txt" 2> "$tmp/help.err" < /dev/null; then
    echo "FAIL $name --help exits $? ($(head -c 200 "$tmp/help.err"))" >&2; failed=$((failed + 1)); continue
  fi
  [ -s "$tmp/help.txt" ] || { echo "FAIL $name --help prints nothing on stdout" >&2; failed=$((failed + 1)); continue; }
  got="$(timeout 20 "$t" --version 2> /dev/null < /dev/null)" || { echo "FAIL $name --version exits $?" >&2; failed=$((failed + 1)); continue; }
  [ "$got" = "$name (marsim $version)" ] || { echo "FAIL $name --version says '$got'" >&2; failed=$((failed + 1)); continue; }
  checked=$((checked + 1))
done
"$prefix/bin/marsim-log" --help > "$tmp/log_help.txt"
for sub in check taylor compare-replay; do
  grep -q "marsim-log $sub" "$tmp/log_help.txt" || { echo "FAIL marsim-log --help omits $sub" >&2; failed=$((failed + 1)); }
done
echo "$checked tools answer --help and --version"
echo "$checked passed, $failed failed"
[ "$failed" = 0 ]
