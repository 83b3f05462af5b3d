#!/usr/bin/env bash
# A bad number's error states the range that is checked (issue 19, finding
# 5): launch.ground_speed_m_s=1e7 said "must be > 0" where the accepted
# range is (0, 1e5]. marsim-solo and run.sh alike: exit 2 at once, the
# option, the key and its real range named, no output folder.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
guided="$here/scenarios/mars_guided.ini"
# scenario, --set, the message (the ranges of docs/model.md, Limits)
cases=(
  "$woolley" launch.ground_speed_m_s=1e7 "--set launch.ground_speed_m_s=1e7: [launch] ground_speed_m_s: 1e7 must be in (0, 1e5] (gimbal angles need a velocity direction)"
  "$guided" launch.ground_speed_m_s=1e7 "--set launch.ground_speed_m_s=1e7: [launch] ground_speed_m_s: 1e7 must be in [0, 1e5]"
  "$woolley" burn.duration_s=2e6 "--set burn.duration_s=2e6: [burn] duration_s: 2e6 must be in [0, 1e6]"
  "$woolley" target.apoapsis_km=2e6 "--set target.apoapsis_km=2e6: [target] apoapsis_km: 2e6 must be in (0, 1e6] (above the surface, km MOLA)"
)
for ((i = 0; i < ${#cases[@]}; i += 3)); do
  sc="${cases[i]}" set="${cases[i + 1]}" want="${cases[i + 2]}"
  rc=0; "$solo" "$sc" --set "$set" > "$tmp/solo.out" 2> "$tmp/solo.err" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$tmp/solo.err" >&2; fail "marsim-solo --set $set exits $rc, not 2"; }
  grep -qF -- "$want" "$tmp/solo.err" || { cat "$tmp/solo.err" >&2; fail "marsim-solo --set $set: not '$want'"; }
  rc=0; timeout 30 "$runsh" "$sc" --set "$set" --out "$tmp/run" > "$tmp/run.out" 2> "$tmp/run.err" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$tmp/run.err" >&2; fail "run.sh --set $set exits $rc, not 2"; }
  grep -qF -- "$want" "$tmp/run.err" || { cat "$tmp/run.err" >&2; fail "run.sh --set $set: not '$want'"; }
  [ ! -e "$tmp/run/summary.json" ] || fail "run.sh --set $set wrote a summary"
done
echo "$(( ${#cases[@]} / 3 )) out-of-range values refused with their real range, solo and through run.sh"
pass
