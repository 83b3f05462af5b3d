#!/usr/bin/env bash
# The build installed (the install.prefix fixture, or a temporary prefix), then a tiny project outside the
# tree (tests/consumer) finds it with find_package(marsim), links
# marsim::sim, and flies the installed mars_woolley.ini: its apoapsis is the
# installed marsim-solo's to the bit and the scenario's target, 390 km, to
# 1 km. The install holds what docs/install.md lists.
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
prefix="$(installed_prefix)"
for f in bin/marsim-solo bin/marsim-integrator bin/marsim-log include/sim/flight/run.h \
         include/sim/propagators/compiled/flight_series.h include/marsim/frame_tick_t.hpp \
         share/marsim/lcmtypes/frame_tick_t.lcm share/marsim/scenarios/mars_woolley.ini \
         share/marsim/data/mars-gram/NOTICE.md share/marsim/data/mars-gram/MarsGRAMNominal.txt \
         lib/cmake/marsim/marsimConfig.cmake lib/cmake/marsim/marsimConfigVersion.cmake \
         lib/cmake/marsim/marsimTargets.cmake; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
ls "$prefix"/lib/libmarsim_flight.* > /dev/null 2>&1 || fail "the install has no marsim_flight library"
# Nothing of the build or source tree is needed: build the consumer against the prefix only.
cmake -S "$here/tests/consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "the consumer does not configure"; }
cmake --build "$tmp/consumer" -j2 > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the consumer does not build"; }
woolley="$prefix/share/marsim/scenarios/mars_woolley.ini"
"$tmp/consumer/fly_apoapsis" "$woolley" > "$tmp/consumer.txt" || fail "the consumer's flight failed"
"$prefix/bin/marsim-solo" "$woolley" --summary-json "$tmp/summary.json" > /dev/null || fail "the installed marsim-solo failed"
python3 - "$tmp/consumer.txt" "$tmp/summary.json" <<'PY' || fail "the consumer's apoapsis is wrong"
import json, sys
got = float(open(sys.argv[1]).read().split()[1])
solo = json.load(open(sys.argv[2]))["apoapsis"]["altitude_km"]
print("consumer apoapsis %.6f km, marsim-solo %.6f km" % (got, solo))
sys.exit(0 if got == solo and abs(got - 390.0) < 1.0 else 1)
PY
echo "1 passed, 0 failed"
