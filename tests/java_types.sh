#!/usr/bin/env bash
# The Java types (build/java/marsim_types.jar, what scripts/spy.sh gives
# lcm-spy) decode a real run's log: LCM's Java log reader and every event
# decoded by fingerprint, as lcm-spy does, and encoded back to the same bytes;
# every marsim type a run publishes is in the log; the summary's typed fields
# say what summary.json says; and lcm-spy itself, started as scripts/spy.sh
# starts it (headless, so it stops at its window), finds every marsim type.
source "$(dirname "$0")/lib.sh"
java="${JAVA:-java}"
cp="${MARSIM_LCM_JAR:-/usr/share/java/lcm.jar}:${MARSIM_TYPES_JAR:-$build/java/marsim_types.jar}:${MARSIM_JAVA_TEST_DIR:-$build/java/test}"
"$runsh" "$woolley" --out "$tmp/run" > /dev/null 2> "$tmp/run.err" || { cat "$tmp/run.err"; fail "run failed"; }
"$java" -Djava.awt.headless=true -cp "$cp" DecodeLog "$tmp/run/run.lcmlog" > "$tmp/decoded.txt" \
  || { cat "$tmp/decoded.txt"; fail "the jar did not decode the log"; }
for want in "MARSIM_TICK frame_tick_t" "(made) frame_ack_t" "MARSIM_COMMAND guidance_command_t" \
            "MARSIM_ATMOSPHERE atmosphere_model_t" "MARSIM_TAYLOR taylor_step_t" "MARSIM_EVENT event_t" \
            "MARSIM_SUMMARY run_summary_t" "(made) abort_t" "(made) atmosphere_query_t" \
            "(made) atmosphere_reply_t"; do
  grep -qF "$want " "$tmp/decoded.txt" || { cat "$tmp/decoded.txt"; fail "no $want decoded"; }
done
python3 - "$tmp/decoded.txt" "$tmp/run/summary.json" <<'PY' || fail "typed summary fields disagree with summary.json"
import json, sys
got = {l.split()[1]: l.split(None, 2)[2].strip() for l in open(sys.argv[1]) if l.startswith("summary ")}
s = json.load(open(sys.argv[2]))
want = {"burnout_t_s": s["burnout"]["t_s"], "burnout_mass_kg": s["burnout"]["mass_kg"],
        "apoapsis_altitude_km": s["apoapsis"]["altitude_km"],
        "burnout_osculating_apoapsis_km": s["orbit_at_burnout"]["apoapsis_km"],
        "circularisation_dv_m_s": s["circularisation"]["dv_m_s"]}
bad = [(k, got.get(k), v) for k, v in want.items() if k not in got or float(got[k]) != v]
bad += [("coast_ended_by", got.get("coast_ended_by"), s["ended_by"])] \
    if got.get("coast_ended_by") != s["ended_by"] else []
print("\n".join("%s: java %s, summary.json %r" % b for b in bad), file=sys.stderr)
sys.exit(1 if bad else 0)
PY
n_types="$(ls "$here"/lcmtypes/*.lcm | wc -l)"
chart="${MARSIM_JCHART2D_JAR:-/usr/share/java/jchart2d.jar}"
spy_cp="${MARSIM_LCM_JAR:-/usr/share/java/lcm.jar}:$chart:${MARSIM_TYPES_JAR:-$build/java/marsim_types.jar}"
timeout 30 "$java" -Djava.awt.headless=true -cp "$spy_cp" lcm.spy.Spy > "$tmp/spy.txt" 2>&1 || true
grep -q "^Found $n_types LCM types" "$tmp/spy.txt" || { head -20 "$tmp/spy.txt"; fail "lcm-spy did not find the $n_types marsim types"; }
pass
