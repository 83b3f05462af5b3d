#!/usr/bin/env bash
# Sets up (packages, build) and runs a scenario through all processes:
# atmosphere server, guidance computer, logger and the integrator (which is
# the lockstep clock), talking over LCM.
#
#   scripts/run.sh [SCENARIO] [--out DIR] [--integrator M] [--rate R]
#                  [--lcm-url URL] [--run-id N] [--set k=v]... [--timeout S]
#                  [--period S] [--drop-rate P] [--view] [--view-port P]
#                  [--key FILE|generate]
#
# By default the processes run in a private network namespace with its own
# loopback multicast route: no setup, and no traffic leaves the machine.
# --lcm-url runs them on that URL in the current network instead.
# --key FILE authenticates every message with the 32-byte key in FILE (mode
# 0600, raw or 64 hex digits; docs/lockstep.md); --key generate makes a
# fresh key for this run in a private temporary folder, removed at the end.
# Ctrl-C, or any process failing, stops every process this script started.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"

if [ "${MARSIM_IN_NETNS:-}" != 1 ]; then
  "$here/scripts/setup.sh" "$build" >/dev/null
fi

scenario="$here/scenarios/mars_woolley.ini"
out="" url="" rate=0 run_id="" timeout=5 drop=0 period=2 key="" keydir=""
view="" view_port=8767  # --view: the live view in the browser (view/run_view.sh, docs/view.md)
sets=()
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then scenario="$1"; shift; fi
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --integrator) sets+=(--set "integrator.method=$2"); shift 2 ;;
    --rate) rate="$2"; shift 2 ;;
    --period) period="$2"; shift 2 ;;
    --lcm-url) url="$2"; shift 2 ;;
    --run-id) run_id="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --drop-rate) drop="$2"; shift 2 ;;
    --view) view=1; shift ;;
    --view-port) view=1; view_port="$2"; shift 2 ;;
    --key) key="$2"; shift 2 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -f "$scenario" ] || { echo "run.sh: no such scenario: $scenario" >&2; exit 2; }
scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"
# One clear error for a bad scenario, before any process starts.
if [ "${MARSIM_IN_NETNS:-}" != 1 ]; then
  "$build/bin/marsim-solo" "$scenario" "${sets[@]+"${sets[@]}"}" --check || exit 2
fi
name="$(basename "$scenario" .ini)"
[ -n "$out" ] || out="$here/out/$name"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
# The run id: given, or derived from what the run computes (so that a
# repeated run is byte-for-byte comparable).
if [ -z "$run_id" ]; then
  run_id=$( (cat "$scenario"; printf '%s\n' "${sets[@]+"${sets[@]}"}") | cksum | cut -d' ' -f1)
fi

if [ -z "$url" ] && [ "${MARSIM_IN_NETNS:-}" != 1 ]; then
  # Re-run inside a private network namespace (as root, or as a user where
  # the kernel allows unprivileged user namespaces).
  args=("$scenario" --out "$out" --rate "$rate" --period "$period" --run-id "$run_id" --timeout "$timeout"
        --drop-rate "$drop" ${key:+--key "$key"} "${sets[@]+"${sets[@]}"}")
  ns=(unshare -n)
  [ "$(id -u)" -eq 0 ] || ns=(unshare -rn)
  if ! "${ns[@]}" true 2>/dev/null; then
    echo "run.sh: cannot make a private network namespace here (${ns[*]} is not permitted);" >&2
    echo "        run as root, or pass --lcm-url URL to run on a network with a multicast route" >&2
    exit 2
  fi
  if [ -n "$view" ]; then  # serve the page out here, relayed from inside the namespace
    source "$here/view/run_view.sh"; view_outer "$view_port" env MARSIM_IN_NETNS=1 BUILD_DIR="$build" "${ns[@]}" -- "$0" "${args[@]}"; exit $?
  fi
  exec env MARSIM_IN_NETNS=1 BUILD_DIR="$build" "${ns[@]}" -- "$0" "${args[@]}"
fi
if [ "${MARSIM_IN_NETNS:-}" = 1 ]; then
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
  url="udpm://239.255.76.67:7667?ttl=0"
fi
export LCM_DEFAULT_URL="$url"

if [ "$key" = generate ]; then  # a fresh key, readable by us only
  keydir="$(mktemp -d)"
  key="$keydir/run.key"
  (umask 077 && head -c 32 /dev/urandom > "$key")
fi
common=(--run-id "$run_id" --lcm-url "$url" --timeout "$timeout" --drop-rate "$drop" ${key:+--key "$key"})
pids=()
names=()
status_dir="$(mktemp -d)"
cleanup() {
  for p in "${pids[@]+"${pids[@]}"}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$status_dir" ${keydir:+"$keydir"}
}
trap 'echo "run.sh: interrupted; stopping every process of run $run_id (what was logged is in $out)" >&2; cleanup; exit 130' INT TERM
trap cleanup EXIT

start() {  # start NAME CMD...: runs CMD, its exit code lands in $status_dir/NAME
  local n="$1"; shift
  (
    set +e
    "$@" 2> >(sed "s/^/[$n] /" >&2) &
    child=$!
    trap 'kill $child 2>/dev/null' TERM INT
    wait $child
    rc=$?
    # Interrupted by our own trap: the child is still ending, wait for its code.
    if [ "$rc" -gt 128 ] && kill -0 "$child" 2>/dev/null; then
      wait $child
      rc=$?
    fi
    echo "$rc" > "$status_dir/$n.tmp" && mv "$status_dir/$n.tmp" "$status_dir/$n"
  ) &
  pids+=($!)
  names+=("$n")
}
# The live view (--view, or relaying for the run.sh outside this namespace).
if [ -n "$view" ] || [ -n "${MARSIM_VIEW_SOCKET:-}" ]; then source "$here/view/run_view.sh"; view_inner "$url" "$view_port" || exit 1; fi
start logger "$build/bin/marsim-logger" --out "$out" "${common[@]}" --seed 4
start atmosphere "$build/bin/marsim-atmosphere" serve "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" --seed 3
start guidance "$build/bin/marsim-guidance" "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" --seed 2
start integrator "$build/bin/marsim-integrator" "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" \
  --rate "$rate" --period "$period" --seed 1 --no-wall-time

# Wait for all; the first failure stops the others.
status=0
failed=""
while true; do
  done_count=0
  for n in "${names[@]}"; do
    [ -f "$status_dir/$n" ] || continue
    done_count=$((done_count + 1))
    rc=$(cat "$status_dir/$n")
    if [ "$n" = integrator ] && [ "$rc" -eq 3 ] && [ -z "$failed" ]; then
      status=3  # the run worked; the flight ended otherwise than planned (summary.json: ended_by)
    elif [ "$rc" -ne 0 ] && [ -z "$failed" ]; then
      failed="$n"
      status=$rc
      echo "run.sh: marsim-$n exited with code $rc; stopping the run" >&2
      for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
    fi
  done
  [ "$done_count" -eq ${#names[@]} ] && break
  sleep 0.02
done
wait 2>/dev/null || true
rm -rf "$status_dir" ${keydir:+"$keydir"}
trap - EXIT
if [ "$status" -ne 0 ] && [ -n "$failed" ]; then
  echo "run.sh: run $run_id failed ($failed); what was logged is in $out" >&2
  exit "$status"
fi
if [ -f "$out/summary.json" ]; then
  python3 - "$out/summary.json" <<'PY' 2>/dev/null || cat "$out/summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
ig = s["integrator"]
step = f"tolerance {ig['tolerance']:g}" if "tolerance" in ig else f"fixed step {ig['fixed_step_s']:g} s"
print(f"{s['scenario']}: {ig['method']}, {step}")
if "burnout" in s:
    b = s["burnout"]
    print(f"  burn-out  t = {b['t_s']:.3f} s  h = {b['altitude_km']:.3f} km  FPA = {b['flight_path_deg']:.4f} deg  m = {b['mass_kg']:.3f} kg")
for key, label in (("apoapsis", "apoapsis"), ("coast_end", "coast end"), ("impact", "impact"), ("end", "end")):
    if key in s:
        print(f"  {label}  t = {s[key]['t_s']:.3f} s  h = {s[key]['altitude_km']:.3f} km")
c = s["circularisation"]
if c:
    print(f"  circularisation dV {c['dv_m_s']:.4f} m/s, propellant {c['propellant_kg']:.4f} kg")
if not s["planned"]:
    print(f"  ended by {s['ended_by']}: {s.get('end_detail', '')} (not the scenario's plan)")
PY
fi
echo "outputs: $out/run.lcmlog $out/trajectory.csv $out/summary.json"
if [ -n "${view_pid:-}${view_relay_pid:-}" ]; then view_finish; fi
exit "$status"
