#!/usr/bin/env bash
# The build installed (the install.prefix fixture, or a temporary prefix)
# holds what docs/install.md lists and works from the prefix alone: with no
# environment but PATH, in a folder outside the trees,
# - every tool of P/bin answers --version ("NAME (marsim X.Y)") and --help;
# - marsim-run (scripts/run.sh) flies its default scenario, the installed
#   mars_woolley.ini, through all the processes (in private namespaces of
#   its own, inside this test's) into ./out/mars_woolley: its summary.json is
#   the installed marsim-solo's --frames 2 to the bit;
# - the Python types and marsim_log import with PYTHONPATH=P/share/marsim/python
#   alone and read that run's log: its apoapsis event is at the summary's
#   apoapsis time;
# - the worked example (P/share/marsim/examples/fly_scenario) builds against
#   the prefix (find_package(marsim)) and writes marsim-solo's summary.json
#   byte for byte, its apoapsis the scenario's target, 390 km, to 1 km.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
source "$here/tests/prefix.sh"
prefix="$(installed_prefix)"
version="$(sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt")"
share="$prefix/share/marsim"
tools=(marsim-solo marsim-integrator marsim-guidance marsim-atmosphere marsim-logger marsim-log marsim-sweep
       marsim-run marsim-spy marsim-view)
for f in "${tools[@]/#/bin/}" include/sim/flight/run.h include/guidance/fly.h \
         include/sim/propagators/compiled/flight_series.h include/marsim/frame_tick_t.hpp \
         lib/cmake/marsim/marsimConfig.cmake lib/cmake/marsim/marsimConfigVersion.cmake \
         lib/cmake/marsim/marsimTargets.cmake share/marsim/VERSION share/marsim/lcmtypes/frame_tick_t.lcm \
         share/marsim/scenarios/mars_woolley.ini share/marsim/study/sweeps/f2_fpa.sweep \
         share/marsim/data/mars-gram/NOTICE.md share/marsim/data/mars-gram/MarsGRAMNominal.txt \
         share/marsim/python/marsim_log.py share/marsim/python/marsim/__init__.py \
         share/marsim/python/marsim/event_t.py share/marsim/view/web/index.html \
         share/marsim/examples/fly_scenario/CMakeLists.txt share/marsim/examples/fly_scenario/fly_scenario.cc; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
ls "$prefix"/lib/libmarsim_flight.* > /dev/null 2>&1 || fail "the install has no marsim_flight library"

bare=(env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin)
mkdir "$tmp/away"
cd "$tmp/away"
n=0
for t in "$prefix"/bin/*; do
  name="$(basename "$t")"
  got="$("${bare[@]}" "$t" --version 2> "$tmp/err")" || fail "$name --version from the prefix: $(head -c 300 "$tmp/err")"
  # (the tools that fly add the instruction set on a second line, tests/help_version.sh)
  [ "$(printf '%s\n' "$got" | head -n 1)" = "$name (marsim $version)" ] || fail "$name --version from the prefix says '$got'"
  "${bare[@]}" "$t" --help > "$tmp/help.txt" 2> "$tmp/err" || fail "$name --help from the prefix: $(head -c 300 "$tmp/err")"
  grep -qF -e "$name" -e "marsim $version" "$tmp/help.txt" || fail "$name --help from the prefix: $(head -c 200 "$tmp/help.txt")"
  n=$((n + 1))
done
echo "$n installed tools answer --version and --help from the prefix"

woolley="$share/scenarios/mars_woolley.ini"
"${bare[@]}" "$prefix/bin/marsim-run" > "$tmp/run.out" 2> "$tmp/run.err" ||
  { cat "$tmp/run.out" "$tmp/run.err"; fail "marsim-run from the prefix failed"; }
run="$tmp/away/out/mars_woolley"
[ -f "$run/summary.json" ] && [ -f "$run/run.lcmlog" ] || fail "marsim-run wrote no ./out/mars_woolley: $(ls -R "$tmp/away")"
"${bare[@]}" "$prefix/bin/marsim-solo" "$woolley" --frames 2 --no-wall-time --summary-json "$tmp/solo_frames.json" > /dev/null
cmp "$tmp/solo_frames.json" "$run/summary.json" || fail "marsim-run's summary.json differs from marsim-solo --frames 2"

"${bare[@]}" PYTHONPATH="$share/python" python3 - "$run/run.lcmlog" "$run/summary.json" <<'PY' ||
import json, sys
import marsim, marsim_log
apo = [m.t_s for _, ch, m in marsim_log.messages(sys.argv[1]) if ch == "MARSIM_EVENT" and m.kind == "apoapsis"]
want = json.load(open(sys.argv[2]))["apoapsis"]["t_s"]
print("the log's apoapsis event at", apo, "s; summary.json", want, "s")
sys.exit(0 if apo == [want] and isinstance(marsim.event_t(), marsim.event_t) else 1)
PY
  fail "the installed Python package misreads marsim-run's log"

"${bare[@]}" cmake -S "$share/examples/fly_scenario" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$prefix" \
  > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "the installed example does not configure"; }
"${bare[@]}" cmake --build "$tmp/example" -j2 > "$tmp/build.log" 2>&1 ||
  { cat "$tmp/build.log"; fail "the installed example does not build"; }
"${bare[@]}" "$tmp/example/fly_scenario" "$woolley" "$tmp/example.json" || fail "the example's flight failed"
"${bare[@]}" "$prefix/bin/marsim-solo" "$woolley" --no-wall-time --summary-json "$tmp/solo.json" > /dev/null
cmp "$tmp/solo.json" "$tmp/example.json" || fail "the example's summary.json differs from marsim-solo's"
python3 - "$tmp/example.json" <<'PY' || fail "the example's apoapsis is not the scenario's 390 km"
import json, sys
apo = json.load(open(sys.argv[1]))["apoapsis"]["altitude_km"]
print("example apoapsis %.6f km (marsim-solo's, byte for byte)" % apo)
sys.exit(0 if abs(apo - 390.0) < 1.0 else 1)
PY
pass
