#!/usr/bin/env bash
# Honest endings, the same solo and distributed (issue 19, finding 5):
# - an unreachable guidance target ends the flight target_unreachable, exit
#   3, with a summary.json, in marsim-solo and through run.sh alike (solo
#   exited 1, "internal error", with no summary; run.sh 4, blaming the logger);
# - a long frame is not a lost process: the near-vertical profile takes
#   [integrator] max_steps steps in frame 0, longer to fly and to send than
#   the participants' --timeout, and ends step_cap, exit 3, as solo does,
#   with the same summary and trajectory.csv (run.sh exited 4 after 7.2 s,
#   "integrator stopped answering", 0 frames logged). The finding's own
#   1,000,000 steps take 47 s solo and a 1 GB log; here 20,000 steps
#   against a 1 s timeout make the same long frame in a few seconds.
# - a guided burn the guidance did not end is a failure (issue 21, item 4):
#   propellant_exhausted, exit 3, solo and distributed alike (solo said
#   apoapsis, exit 0, where the sweep said propellant_exhausted).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/bin.sh"
py="$(marsim_python)" || fail "python3 with numpy is missing"
guided="$here/scenarios/mars_guided.ini"
marsim_log="$build/bin/marsim-log"
field() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }

# solo NAME SCENARIO ARGS...: marsim-solo, exit 3, summary and trajectory in $tmp/NAME.*
solo_off_plan() {
  local name="$1" scenario="$2" rc=0
  shift 2
  "$solo" "$scenario" "$@" --no-wall-time --summary-json "$tmp/$name.json" --trajectory-csv "$tmp/$name.csv" \
    > "$tmp/$name.out" 2> "$tmp/$name.err" || rc=$?
  [ "$rc" -eq 3 ] || { cat "$tmp/$name.err" >&2; fail "$name: marsim-solo exits $rc, not 3"; }
  [ -f "$tmp/$name.json" ] || fail "$name: marsim-solo wrote no summary.json"
}
# distributed NAME SCENARIO ARGS...: run.sh, exit 3, a whole run in $tmp/NAME_d
distributed_off_plan() {
  local name="$1" scenario="$2" rc=0 d="$tmp/${1}_d"
  shift 2
  "$runsh" "$scenario" "$@" --out "$d" > "$tmp/${name}_d.out" 2> "$tmp/${name}_d.err" || rc=$?
  [ "$rc" -eq 3 ] || { cat "$tmp/${name}_d.err" >&2; fail "$name: run.sh exits $rc, not 3"; }
  [ -f "$d/summary.json" ] || fail "$name: run.sh left no summary.json"
  [ ! -e "$d/FAILED" ] || { cat "$d/FAILED" >&2; fail "$name: run.sh left FAILED"; }
  ! grep -q "stopped answering\|aborted\|giving up" "$tmp/${name}_d.err" || { cat "$tmp/${name}_d.err" >&2; fail "$name: an abort"; }
  cmp "$tmp/$name.json" "$d/summary.json" || fail "$name: summary.json differs from marsim-solo's"
  cmp "$tmp/$name.csv" "$d/trajectory.csv" || fail "$name: trajectory.csv differs from marsim-solo's"
  "$marsim_log" check "$d/run.lcmlog" > "$tmp/${name}_check.txt" || { cat "$tmp/${name}_check.txt" >&2; fail "$name: log check"; }
}

# An unreachable target: the guidance gives up at t = 142 s (the propellant
# runs out within the poll, with 23 s to go).
unreachable=(--set guidance.target_horizontal_speed_m_s=1e-12)
solo_off_plan unreachable "$guided" "${unreachable[@]}"
[ "$(field "$tmp/unreachable.json" ended_by)" = target_unreachable ] || fail "unreachable: ended_by $(field "$tmp/unreachable.json" ended_by)"
[ "$(field "$tmp/unreachable.json" planned)" = False ] || fail "unreachable: planned"
grep -q "the flight ended by target_unreachable, not as the scenario plans: the target is out of reach" "$tmp/unreachable.err" ||
  { cat "$tmp/unreachable.err" >&2; fail "unreachable: marsim-solo does not say how the flight ended"; }
distributed_off_plan unreachable "$guided" "${unreachable[@]}"
grep -q "marsim-integrator: the flight ended by target_unreachable, not as the scenario plans: the target is out of reach" \
  "$tmp/unreachable_d.err" || { cat "$tmp/unreachable_d.err" >&2; fail "unreachable: the integrator does not say how the flight ended"; }
grep -q "ended by target_unreachable: the target is out of reach" "$tmp/unreachable_d.out" ||
  { cat "$tmp/unreachable_d.out" >&2; fail "unreachable: run.sh does not say how the flight ended"; }
# The log ends as the summary does: the command that gave up is logged with its reason.
"$py" - "$tmp/unreachable_d/run.lcmlog" <<'PY' || fail "unreachable: the log"
import sys
import marsim_log
cmds = [m for _, ch, m in marsim_log.messages(sys.argv[1]) if ch == "MARSIM_COMMAND"]
gave_up = [c for c in cmds if c.target_unreachable]
assert len(gave_up) == 1 and gave_up[0] is cmds[-1], [c.frame for c in gave_up]
assert "out of reach" in gave_up[0].target_unreachable and gave_up[0].t_s == 142.0, (gave_up[0].t_s, gave_up[0].target_unreachable)
PY

# A long frame: frame 0 flies 20,000 steps of about 2e-9 s and sends as many
# Taylor steps (paced, 16 a millisecond or two: over a second), against a
# 1 s timeout. Solo flies the same frames (profile guidance: 2 s frames).
long=(--set guidance.mode=profile --set 'guidance.profile=0 89.9999 89.9999' --set integrator.max_steps=20000)
solo_off_plan long "$woolley" "${long[@]}"
[ "$(field "$tmp/long.json" ended_by)" = step_cap ] || fail "long: ended_by $(field "$tmp/long.json" ended_by)"
distributed_off_plan long "$woolley" "${long[@]}" --timeout 1
grep -Eq "^MARSIM_TAYLOR +20000 messages" "$tmp/long_check.txt" ||
  { cat "$tmp/long_check.txt" >&2; fail "long: the log does not hold frame 0's 20000 Taylor steps"; }
# No reserve (dry mass 65.33 kg) and 2 % less I_sp: the propellant runs out
# at t = 139.6 s, short of the apoapsis cut-off.
exhausted=(--set guidance.cutoff_apoapsis_km=390.351908696 --set vehicle.isp_s=250.88
           --set vehicle.dry_mass_kg=65.33 --set burn.duration_s=1000)
solo_off_plan exhausted "$guided" "${exhausted[@]}"
[ "$(field "$tmp/exhausted.json" ended_by)" = propellant_exhausted ] || fail "exhausted: ended_by $(field "$tmp/exhausted.json" ended_by)"
grep -q "the flight ended by propellant_exhausted, not as the scenario plans: the guidance did not end the burn" "$tmp/exhausted.err" ||
  { cat "$tmp/exhausted.err" >&2; fail "exhausted: marsim-solo does not say how the flight ended"; }
distributed_off_plan exhausted "$guided" "${exhausted[@]}"
pass
