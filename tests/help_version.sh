#!/usr/bin/env bash
# Every tool answers --help (its usage on stdout, exit 0) and --version
# ("NAME (marsim X.Y)", X.Y the project() version of CMakeLists.txt, exit 0;
# the tools that fly add "isa: ..." on a second line):
# every executable of the build (build/bin), every one cmake --install puts
# in bin/, marsim-view, and every executable script of scripts/ (*.sh, *.py).
# --help must be the tool's own words: they name the tool or marsim's
# version (study.sh --help printed mkdir's usage, --version mkdir's).
# marsim-log's help names every subcommand.
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
version="$(sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
[ -n "$version" ] || fail "no project version in CMakeLists.txt"
prefix="$(installed_prefix)"
installed=("$prefix"/bin/*)
[ ${#installed[@]} -ge 6 ] || fail "only ${#installed[@]} installed executables"
# Not tools, not checked: the unit tests (Google Test programs, run by ctest;
# --help is Google Test's) and gen_kernels, the build step that writes the
# compiled Taylor kernels (sim/propagators/compiled; --version is its usage, exit 2).
not_tool() { case "$1" in *_test|gen_kernels) return 0 ;; esac; return 1; }
tools=()
for t in "$build"/bin/* "${installed[@]}" "$here/view/marsim-view" "$here"/scripts/*.sh "$here"/scripts/*.py; do
  [ -f "$t" ] && [ -x "$t" ] || continue  # (scripts/tool_info.sh and .py are sourced, not run)
  # An installed tool is checked as installed, not a second time from build/bin.
  [ "${t#"$build"/bin/}" != "$t" ] && [ -e "$prefix/bin/$(basename "$t")" ] && continue
  not_tool "$(basename "$t")" || tools+=("$t")
done
for must in marsim-solo marsim-inject sweep_bench marsim-view marsim-run marsim-spy marsim-sweep run.sh study.sh plots.sh results.py; do
  printf '%s\n' "${tools[@]}" | grep -q "/$must\$" || fail "$must is not among the tools checked"
done
failed=0 checked=0
bad() { echo "FAIL $*" >&2; failed=$((failed + 1)); }
for t in "${tools[@]}"; do
  name="$(basename "$t")"
  ok=1
  rc=0; timeout 20 "$t" --help > "$tmp/help.txt" 2> "$tmp/help.err" < /dev/null || rc=$?
  if [ "$rc" -ne 0 ]; then
    bad "$name --help exits $rc ($(head -c 200 "$tmp/help.err"))"; ok=0
  elif [ ! -s "$tmp/help.txt" ]; then
    bad "$name --help prints nothing on stdout"; ok=0
  elif ! grep -qF -e "$name" -e "marsim $version" "$tmp/help.txt"; then
    bad "$name --help names neither $name nor marsim $version: $(head -c 120 "$tmp/help.txt")"; ok=0
  fi
  rc=0; got="$(timeout 20 "$t" --version 2> "$tmp/version.err" < /dev/null)" || rc=$?
  if [ "$rc" -ne 0 ]; then
    bad "$name --version exits $rc ($(head -c 200 "$tmp/version.err"))"; ok=0
  elif [ "$(printf '%s\n' "$got" | head -n 1)" != "$name (marsim $version)" ]; then
    bad "$name --version says '$(printf '%s' "$got" | head -c 200)'"; ok=0
  else
    # The tools that fly say on a second line the instruction set they would
    # fly in (docs/tsi.md, "Instruction sets"); the others say nothing more.
    second="$(printf '%s\n' "$got" | sed -n 2,99p)"
    case "$name" in
      marsim-solo|marsim-integrator|marsim-sweep|tsi_vs_rkf78)
        printf '%s\n' "$second" | grep -Eqx 'isa: (baseline|x86-64-v3|x86-64-v4) \(auto; built: [a-z0-9 -]+; this cpu runs: [a-z0-9 -]+\)' ||
          { bad "$name --version gives no isa line: '$(printf '%s' "$second" | head -c 200)'"; ok=0; } ;;
      *) [ -z "$second" ] || { bad "$name --version says more than its name: '$(printf '%s' "$got" | head -c 200)'"; ok=0; } ;;
    esac
  fi
  [ "$ok" = 0 ] || checked=$((checked + 1))
done
"$prefix/bin/marsim-log" --help > "$tmp/log_help.txt"
for sub in check taylor compare-replay; do
  grep -q "marsim-log $sub" "$tmp/log_help.txt" || bad "marsim-log --help omits $sub"
done
echo "$checked of ${#tools[@]} tools answer --help and --version"
echo "$checked passed, $failed failed"
[ "$failed" = 0 ]
