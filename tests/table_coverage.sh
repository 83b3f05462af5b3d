#!/usr/bin/env bash
# A table that does not cover the flight says so (docs/scenarios.md,
# above_table): the shipped table cut to its first 12 rows (0 to 5.5 km)
# under the Woolley ascent (to 390 km). warn (the default): exit 0, one
# warning naming the table, its top and the flight's highest altitude, and
# summary.json's above_table, the same solo and distributed; error: the
# flight ends where it rose above the table (ended_by above_table), exit 3,
# a message naming the table file.
source "$(dirname "$0")/lib.sh"
cut="$tmp/cut12.txt"
head -13 "$here/data/mars-gram/MarsGRAMNominal.txt" > "$cut"   # the header and 0.0 .. 5.5 km
[ "$(tail -1 "$cut" | awk '{print $2}')" = 5.50 ] || fail "the cut table does not end at 5.5 km"
set_cut=(--set "atmosphere.table=$cut")

# Solo, warn: exit 0, the warning once, the field.
rc=0; "$solo" "$woolley" "${set_cut[@]}" --frames 2 --no-wall-time --summary-json "$tmp/solo.json" > /dev/null 2> "$tmp/solo.err" || rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/solo.err"; fail "solo over the cut table: exit $rc, want 0"; }
[ "$(grep -c "warning: the atmosphere table $cut ends at 5.500 km, but the flight rose to" "$tmp/solo.err")" -eq 1 ] ||
  { cat "$tmp/solo.err"; fail "solo: not one warning naming $cut and its top"; }
python3 - "$tmp/solo.json" "$tmp/solo.err" <<'PY' || fail "solo: summary.json's above_table does not describe the flight"
import json, re, sys
s = json.load(open(sys.argv[1]))
a = s["above_table"]
assert a["table_top_km"] == 5.5, a
# The coast ends at apoapsis, the flight's highest point; from the first
# crossing to the end the ascent only climbs.
assert a["highest_km"] == s["apoapsis"]["altitude_km"], (a, s["apoapsis"])
assert 0 < a["first_above_t_s"] < s["burnout"]["t_s"], a
assert abs(a["time_above_s"] - (s["apoapsis"]["t_s"] - a["first_above_t_s"])) < 1e-6, a
assert abs(a["span_above_km"] - (a["highest_km"] - 5.5)) < 1e-9, a
w = open(sys.argv[2]).read()
assert "rose to %.3f km" % a["highest_km"] in w and "%.3f s of it" % a["time_above_s"] in w, w
PY

# Distributed, warn: exit 0, the warning once (the integrator's), the same summary.
rc=0; "$runsh" "$woolley" "${set_cut[@]}" --out "$tmp/dist" > /dev/null 2> "$tmp/dist.err" || rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/dist.err"; fail "run.sh over the cut table: exit $rc, want 0"; }
[ "$(grep -c "warning: the atmosphere table $cut ends at 5.500 km" "$tmp/dist.err")" -eq 1 ] ||
  { cat "$tmp/dist.err"; fail "run.sh: not one warning for the run"; }
cmp "$tmp/solo.json" "$tmp/dist/summary.json" || fail "run.sh's summary.json differs from marsim-solo --frames 2"

# A table that covers the flight: no warning, nothing above it.
"$solo" "$woolley" --set coast.until=altitude_km=150 --no-wall-time --summary-json "$tmp/covered.json" > /dev/null 2> "$tmp/covered.err" ||
  { cat "$tmp/covered.err"; fail "a flight to 150 km failed"; }
grep -q "warning: the atmosphere table" "$tmp/covered.err" && { cat "$tmp/covered.err"; fail "a covered flight warns"; }
python3 -c 'import json, sys; a = json.load(open(sys.argv[1]))["above_table"]; assert a["time_above_s"] == 0 and a["first_above_t_s"] is None and a["table_top_km"] == 200, a' \
  "$tmp/covered.json" || fail "a covered flight's above_table"

# error: exit 3, the file named, ended_by above_table; solo and distributed.
rc=0; "$solo" "$woolley" "${set_cut[@]}" --set atmosphere.above_table=error --summary-json "$tmp/err.json" > /dev/null 2> "$tmp/err.err" || rc=$?
[ "$rc" -eq 3 ] || { cat "$tmp/err.err"; fail "solo, above_table = error: exit $rc, want 3"; }
grep -q "ended by above_table.*the atmosphere table $cut ends at 5.500 km; the flight rose above it at t = " "$tmp/err.err" ||
  { cat "$tmp/err.err"; fail "solo, above_table = error: no message naming $cut"; }
grep -q '"ended_by": "above_table"' "$tmp/err.json" || fail "solo, above_table = error: summary's ended_by"
rc=0; "$runsh" "$woolley" "${set_cut[@]}" --set atmosphere.above_table=error --out "$tmp/derr" > /dev/null 2> "$tmp/derr.err" || rc=$?
[ "$rc" -eq 3 ] || { cat "$tmp/derr.err"; fail "run.sh, above_table = error: exit $rc, want 3"; }
grep -q "the atmosphere table $cut ends at 5.500 km" "$tmp/derr.err" || { cat "$tmp/derr.err"; fail "run.sh, above_table = error: no message naming $cut"; }
# A value that is neither: the scenario error names the key.
rc=0; "$solo" "$woolley" --set atmosphere.above_table=maybe --check > /dev/null 2> "$tmp/bad.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "above_table.*'maybe' is not" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "above_table = maybe: exit $rc"; }
pass
