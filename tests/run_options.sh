#!/usr/bin/env bash
# scripts/run.sh's options (issues 19 and 20): a bad number is refused up
# front, exit 2 within a second, by a message naming the option and its
# range (it was ignored, taken, or failed seconds later: --rate nan ran,
# --drop-rate 2 exited 4 after 6.9 s, --view-port 99999 exited 1 "before
# saying why"); --sample-s is honoured in the default mode, the private
# namespace (it was dropped there: every value gave the 1 s file); and a
# coarse fixed step gets marsim-solo's warning (RK4 at 0.1 s: apoapsis
# 1921.917 km and no word); a failed run's messages carry no bash noise.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Each bad number: exit 2, fast, the option named with its range; no bash noise.
bad=(--rate nan --rate -1 --rate abc --rate inf --drop-rate nan --drop-rate 2 --drop-rate 1
     --sample-s nan --sample-s -1 --view-port 99999 --view-port 80.5 --period 0 --period nan
     --timeout 0 --timeout -5 --run-id -3 --run-id 1e3)
for ((i = 0; i < ${#bad[@]}; i += 2)); do
  opt="${bad[i]}" val="${bad[i + 1]}"
  t0=${EPOCHREALTIME/[.,]/}
  rc=0
  timeout 30 "$runsh" "$woolley" --out "$tmp/bad" "$opt" "$val" > "$tmp/bad.out" 2> "$tmp/bad.err" || rc=$?
  ms=$(( (${EPOCHREALTIME/[.,]/} - t0) / 1000 ))
  [ "$rc" -eq 2 ] || { cat "$tmp/bad.err" >&2; fail "run.sh $opt $val exits $rc, not 2"; }
  [ "$ms" -lt 1500 ] || fail "run.sh $opt $val took $ms ms to refuse"
  grep -q -- "^run.sh: $opt '$val': must be a .* in [[(]" "$tmp/bad.err" ||
    { cat "$tmp/bad.err" >&2; fail "run.sh $opt $val: no message naming $opt and its range"; }
  [ "$(wc -l < "$tmp/bad.err")" -eq 1 ] || { cat "$tmp/bad.err" >&2; fail "run.sh $opt $val: more than its one line"; }
  [ ! -e "$tmp/bad" ] || fail "run.sh $opt $val made its output folder"
done
echo "run.sh refuses $(( ${#bad[@]} / 2 )) bad numbers (exit 2, the option and its range named)"
# A run that fails (most messages dropped) says why without bash's noise
# ("wait: N: no such job" for each process stop_all had ended).
rc=0; "$runsh" "$woolley" --out "$tmp/lossy" --drop-rate 0.9 --timeout 1 > "$tmp/lossy.log" 2>&1 || rc=$?
[ "$rc" -eq 4 ] || { cat "$tmp/lossy.log"; fail "run.sh --drop-rate 0.9 exits $rc, not 4"; }
! grep -q "no such job" "$tmp/lossy.log" || { cat "$tmp/lossy.log"; fail "bash's wait noise in a failed run's messages"; }

# --sample-s 10, the default (namespace) mode: samples every 10 s.
"$runsh" "$woolley" --out "$tmp/s10" --sample-s 10 > "$tmp/s10.log" 2>&1 || { cat "$tmp/s10.log"; fail "run.sh --sample-s 10 failed"; }
python3 - "$tmp/s10/trajectory.csv" <<'PY' || fail "--sample-s 10 is not honoured"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
samples = [float(r["t_s"]) for r in rows if r["event"] == ""]
end = float(rows[-1]["t_s"])
want = [10.0 * k for k in range(1, int(end // 10) + 1) if 10.0 * k < end]
if samples != want:
    sys.exit("samples at %s... (%d of them), not every 10 s to %g s (%d)" % (samples[:4], len(samples), end, len(want)))
print("trajectory.csv: %d rows, samples every 10 s to %.0f s" % (len(rows), end))
PY

# A coarse RK4 step: marsim-solo's warning, about the flight run.sh flew.
"$runsh" "$woolley" --out "$tmp/rk4" --integrator rk4 > "$tmp/rk4.log" 2>&1 || { cat "$tmp/rk4.log"; fail "run.sh --integrator rk4 failed"; }
grep -q "warning: rk4's fixed step 0.1 s is coarse for this flight" "$tmp/rk4.log" ||
  { cat "$tmp/rk4.log"; fail "run.sh --integrator rk4: no warning of the coarse step"; }
apo="$(sed -n 's/^  apoapsis  t = .* h = \([0-9.]*\) km$/\1/p' "$tmp/rk4.log")"
[ -n "$apo" ] && grep -q "warning: .*, not $apo km" "$tmp/rk4.log" ||
  { cat "$tmp/rk4.log"; fail "the warning is not about the run's flight (apoapsis '$apo' km)"; }
grep -q "warning: .*fixed step" "$tmp/s10.log" && { cat "$tmp/s10.log"; fail "a TSI run warns of its step"; }
echo "run.sh warns of RK4's 0.1 s step (apoapsis $apo km)"
pass
