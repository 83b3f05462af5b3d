#!/usr/bin/env bash
# Sets up (packages, build) and runs a scenario through all processes:
# atmosphere server, guidance computer, logger and the integrator (which is
# the lockstep clock), talking over LCM.
#
#   scripts/run.sh [SCENARIO] [--out DIR] [--integrator M] [--isa I] [--rate R]
#                  [--lcm-url URL] [--run-id N] [--set k=v]... [--timeout S]
#                  [--period S] [--drop-rate P] [--view] [--view-port P]
#                  [--key FILE|generate] [--insecure] [--sample-s S] [--only P,P...]
#                  [--join-timeout S]
#
# Setup (scripts/setup.sh: packages, configure, build) runs only when a file
# of the source tree is newer than the last setup that succeeded for this
# build (its stamp, BUILD_DIR/.marsim-setup-stamp); --help, --version and a
# refused option never run it; MARSIM_SKIP_SETUP=1 skips it. BUILD_DIR: the
# build folder (default build).
# --only logger,atmosphere,guidance,integrator starts those processes only,
# on --lcm-url (required): the others run elsewhere, e.g. on another machine
# with the same scenario, --set, --run-id and URL (docs/tools.md).
# --join-timeout S: at start-up every process waits up to S seconds
# (default 10, at least --timeout) for the others, e.g. the run.sh of the
# other hosts, started by hand (docs/lockstep.md, "Across hosts").
#
# --isa auto|baseline|x86-64-v3|x86-64-v4: the instruction set the
# integrator's propagators run in ([integrator] isa; docs/tsi.md).
# trajectory.csv holds a row every S seconds of simulation time (default 1;
# 0: every integrator step) from the Taylor telemetry, plus every event, in
# marsim-solo's layout (docs/trajectory.md).
# By default the processes run in a private network and PID namespace with
# its own loopback multicast route: no setup, no traffic leaves the machine,
# and when this script dies (even by SIGKILL) the kernel ends every process.
# --lcm-url runs them on that URL in the current network instead (each then
# dies with this script through its parent-death signal).
# --key FILE authenticates every message with the 32-byte key in FILE (mode
# 0600, raw or 64 hex digits; docs/lockstep.md); --key generate makes a
# fresh key for this run, DIR/run.key (mode 0600), kept to check the log with
# (marsim-log check --key DIR/run.key). A run on --lcm-url is keyed by
# default: without --key it generates one (--only needs --key FILE, the
# same file on every machine); --insecure runs it without a key, and says
# so on stderr: anyone on that network can then change its result. The
# default private run needs no key (no other process can reach its bus), so
# --insecure without --lcm-url changes nothing.
# A workshop problem (decay.ini, shm.ini: no flight) runs with marsim-solo.
# Ctrl-C, or any process failing, stops every process this script started.
# The output folder (--out, default out/NAME) is locked for the run; it holds
# run.lcmlog, trajectory.csv and summary.json of a whole run, or a FAILED
# file saying why not (and the .part files of what was written).
# The numbers: --rate R >= 0 (a multiple of real time; 0: as fast as
# possible), --period S > 0, --timeout S > 0, --join-timeout S > 0, --drop-rate P in [0, 1) (tests
# only), --sample-s S >= 0, --view-port P in 0..65535 (0: any free port),
# --run-id N in 0..2^63-1; a bad one is refused (exit 2) before anything runs.
# A fixed-step method (rk4, euler) is checked as marsim-solo checks it: the
# flight once more at half the step; a warning says when that moves the end.
# Exit codes: docs/exit-codes.md (0 only for a complete, correct run; 3 for a
# complete run whose flight ended otherwise than planned: summary.json says how).
# Installed (cmake --install) as P/bin/marsim-run: it runs the tools beside
# it in P/bin (BUILD_DIR is not read), never sets up, flies
# P/share/marsim/scenarios/mars_woolley.ini by default and writes into
# ./out/NAME of the current folder (docs/install.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
out_root="$here/out"
if [ -f "$here/share/marsim/VERSION" ]; then  # installed: $here is P
  build="$here" here="$here/share/marsim" out_root="$PWD/out" MARSIM_SKIP_SETUP=1
fi
source "$here/scripts/tool_info.sh"  # --help, --version, the checks of numbers

# The inner run: started by this script (below) in fresh network and PID
# namespaces, told the outer ones, as the child of the namespace's PID 1
# (the "marsim-ns" shell). Only then does it set up routes, and only
# in a namespace that has nothing but loopback: an environment variable
# alone (set by a user, or left over) never does it.
inner=""
if [ -n "${MARSIM_OUTER_NS:-}" ]; then
  read -r outer_net outer_pid _ <<< "$MARSIM_OUTER_NS" || true
  if [ "$(readlink /proc/self/ns/net)" != "${outer_net:-}" ] && [ "$(readlink /proc/self/ns/pid)" != "${outer_pid:-}" ] &&
     [ "$PPID" -eq 1 ] && tr '\0' ' ' < /proc/1/cmdline | grep -q " marsim-ns " &&
     [ "$(ip -o link show | grep -vc ': lo:')" -eq 0 ]; then
    inner=1
  fi
fi
unset MARSIM_OUTER_NS

# Setup when the build is not current: a file of the source tree (not the
# builds, outputs, git's own files) newer than the stamp of the last setup.
setup_if_stale() {
  local stamp="$build/.marsim-setup-stamp" newer=""
  local view_ready=1
  [ -z "$view" ] || [ -f "$here/view/node_modules/three/package.json" ] || view_ready=""
  if [ -f "$stamp" ] && [ -x "$build/bin/marsim-solo" ] && [ -n "$view_ready" ]; then
    newer="$(find "$here" \( -path "$build" -o -path "$here/build*" -o -path "$here/out" -o -path "$here/.git" \
      -o -path "$here/view/node_modules" -o -name __pycache__ \) -prune -o -type f -newer "$stamp" -print -quit)"
    [ -n "$newer" ] || return 0
  fi
  mkdir -p "$build"
  touch "$stamp.new"  # before the build: a file changed during it is seen next time
  # Only what flying needs (and the view's three.js with --view), saying
  # what it does on stderr: the result lines stay alone on stdout.
  "$here/scripts/setup.sh" --run ${view:+--view} "$build" >&2
  mv -f "$stamp.new" "$stamp"
}
scenario="$here/scenarios/mars_woolley.ini"
out="" url="" rate=0 run_id="" timeout=5 join_timeout=10 drop=0 period=2 key="" insecure=""
sample_s=1 only="" view="" view_port=8767  # --view: the live view in the browser (view/run_view.sh, docs/view.md)
sets=()
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then scenario="$1"; shift; fi
while [ $# -gt 0 ]; do
  case "$1" in --view|--insecure|-h|--help|--version) ;; *) [ $# -ge 2 ] || { echo "run.sh: $1 needs a value" >&2; exit 2; } ;; esac
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --integrator) sets+=(--set "integrator.method=$2"); shift 2 ;;
    --isa) sets+=(--set "integrator.isa=$2"); shift 2 ;;  # every process reads it: one choice for the run
    --rate) rate="$2"; shift 2 ;;
    --period) period="$2"; shift 2 ;;
    --lcm-url) url="$2"; shift 2 ;;
    --run-id) run_id="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --join-timeout) join_timeout="$2"; shift 2 ;;
    --drop-rate) drop="$2"; shift 2 ;;
    --view) view=1; shift ;;
    --view-port) view=1; view_port="$2"; shift 2 ;;
    --key) key="$2"; shift 2 ;;
    --insecure) insecure=1; shift ;;
    --sample-s) sample_s="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    -h|--help) script_help "$0"; exit 0 ;;
    --version) script_version "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
# Every number, before anything runs (the processes would take some of
# these and fail later, or not at all).
check_number run.sh --rate "$rate" "[0, inf)"
check_number run.sh --period "$period" "(0, inf)"
check_number run.sh --timeout "$timeout" "(0, inf)"
check_number run.sh --join-timeout "$join_timeout" "(0, inf)"
check_number run.sh --drop-rate "$drop" "[0, 1)"
check_number run.sh --sample-s "$sample_s" "[0, inf)"
check_integer run.sh --view-port "$view_port" 0 65535  # 0: a free one
[ -z "$run_id" ] || check_integer run.sh --run-id "$run_id" 0 9223372036854775807
if [ -z "$inner" ] && [ "${MARSIM_SKIP_SETUP:-}" != 1 ]; then
  setup_if_stale
fi
[ -f "$scenario" ] || { echo "run.sh: no such scenario: $scenario" >&2; exit 2; }
# --only: a subset of the processes, the rest elsewhere on the same URL.
if [ -n "$only" ]; then
  [ -n "$url" ] || { echo "run.sh: --only needs --lcm-url URL (the other processes join the run there)" >&2; exit 2; }
  for p in ${only//,/ }; do
    case "$p" in logger|atmosphere|guidance|integrator) ;;
      *) echo "run.sh: --only: unknown process '$p' (logger, atmosphere, guidance, integrator)" >&2; exit 2 ;;
    esac
  done
fi
wants() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }
# The key: a run on a network (--lcm-url) is authenticated unless told not to.
if [ -n "$insecure" ] && [ -n "$key" ]; then
  echo "run.sh: --insecure and --key exclude each other (a run is keyed, or not)" >&2; exit 2
fi
if [ -n "$url" ] && [ -z "$key" ] && [ -z "$insecure" ] && [ -z "$inner" ]; then
  if [ -n "$only" ]; then
    echo "run.sh: --only on --lcm-url: the processes elsewhere need this run's key: --key FILE (the same file on every machine; docs/lockstep.md), or --insecure" >&2
    exit 2
  fi
  key=generate
fi
scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"
name="$(basename "$scenario" .ini)"
[ -n "$out" ] || out="$out_root/$name"
# The run id: given, or derived from what the run computes (so that a
# repeated run is byte-for-byte comparable).
if [ -z "$run_id" ]; then
  run_id=$( (cat "$scenario"; printf '%s\n' "${sets[@]+"${sets[@]}"}") | cksum | cut -d' ' -f1)
fi
results=(summary.json run.lcmlog trajectory.csv run.key)  # marsim's own names in an output folder

if [ -z "$inner" ]; then
  # One clear error for a bad scenario, before any process starts.
  "$build/bin/marsim-solo" "$scenario" "${sets[@]+"${sets[@]}"}" --check || exit 2
  mkdir -p "$out" || { echo "run.sh: cannot make the output folder $out" >&2; exit 5; }
  out="$(cd "$out" && pwd)"
  # One run at a time in a folder: the lock is held (fd 9, inherited by every
  # process of the run) until the last of them is gone.
  exec 9>>"$out/.marsim.lock" || { echo "run.sh: cannot write into $out" >&2; exit 5; }
  if ! flock -n 9; then
    echo "run.sh: $out is in use by another run (its lock $out/.marsim.lock is held); wait for it or choose another --out" >&2
    exit 2
  fi
  # An earlier run's results go (only marsim's own files); until this run
  # succeeds, FAILED says it did not finish.
  for f in "${results[@]}" FAILED; do rm -f "$out/$f" "$out/$f.part"; done
  printf 'run %s (%s) started %s has not finished: still running, or killed\n' \
    "$run_id" "$name" "$(date -u +%FT%TZ)" > "$out/FAILED" 2>/dev/null ||
    echo "run.sh: cannot write $out/FAILED" >&2
  if [ "$key" = generate ]; then  # a fresh key for this run, readable by us only
    key="$out/run.key"
    rm -f "$key"  # umask applies to a new file only: a left-over one keeps its mode
    (umask 077 && head -c 32 /dev/urandom > "$key") || { echo "run.sh: cannot write $key" >&2; exit 5; }
    # Handed to the processes as this file's name (never the key itself on a command line).
    [ -z "$url" ] || echo "run.sh: every message on $url authenticated with a fresh key, $key (mode 0600; marsim-log check --key it)" >&2
  fi
  if [ -n "$insecure" ] && [ -n "$url" ]; then
    echo "run.sh: WARNING: --insecure: run $run_id on $url is NOT authenticated: any process that can reach that multicast group can change its result, abort it, or put forged frames into its log (docs/lockstep.md, threat model)" >&2
  fi
fi

# failed REASON CODE: marks the folder failed (FAILED says why), says so, exits.
failed() {
  # In place: on a full disk the old FAILED's page is what this one needs.
  printf '%s\n' "$1" > "$out/FAILED" 2>/dev/null || echo "run.sh: cannot write $out/FAILED" >&2
  echo "run.sh: $1" >&2
  exit "$2"
}
# finished: (the outer run) a whole run: the folder's results are this run's.
finished() {
  [ -f "$out/summary.json" ] || failed "run $run_id ended without a summary.json in $out" 1
  rm -f "$out/FAILED"
  if [ -n "$workshop" ]; then echo "outputs: $out/trajectory.csv $out/summary.json"; return; fi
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
  step_check
  echo "outputs: $out/run.lcmlog $out/trajectory.csv $out/summary.json"
}
# step_check: a fixed step's warning (or, for a guided flight, notice), in
# marsim-solo's words (sim/flight/console.cc): marsim-solo flies the same
# flight in the run's frames, then at half the step.
step_check() {
  grep -q '"fixed_step_s"' "$out/summary.json" || return 0
  "$build/bin/marsim-solo" "$scenario" "${sets[@]+"${sets[@]}"}" --frames "$period" --no-wall-time 2> /dev/null |
    grep -E '^  (warning|notice): .*fixed' || true
}

# A workshop problem is no flight: marsim-solo runs it (no processes).
workshop=""
if [ -z "$inner" ]; then
  problem=$(awk -F= '/^[ \t]*\[/ { s = $0; gsub(/[][ \t]/, "", s) }
                     s == "scenario" && $1 ~ /^[ \t]*problem[ \t]*$/ { v = $2; sub(/[;#].*/, "", v); gsub(/[ \t\r]/, "", v); p = v }
                     END { print p }' "$scenario")
  for s in "${sets[@]+"${sets[@]}"}"; do case "$s" in scenario.problem=*) problem="${s#scenario.problem=}" ;; esac; done
  case "$problem" in decay|shm) workshop="$problem" ;; esac
fi
if [ -n "$workshop" ]; then
  echo "run.sh: $name is a workshop problem ($workshop: no flight, no processes); running it with marsim-solo" >&2
  [ "$sample_s" = 1 ] || echo "run.sh: --sample-s $sample_s does not apply: a workshop problem's trajectory.csv has a row every step" >&2
  rc=0
  "$build/bin/marsim-solo" "$scenario" "${sets[@]+"${sets[@]}"}" --no-wall-time \
    --summary-json "$out/summary.json" --trajectory-csv "$out/trajectory.csv" || rc=$?
  [ "$rc" -eq 0 ] || failed "run $run_id ($name, marsim-solo) failed with code $rc" "$rc"
  finished
  exit 0
fi

if [ -z "$url" ] && [ -z "$inner" ]; then
  # Re-run inside private network and PID namespaces (as root, or as a user
  # where the kernel allows unprivileged user namespaces). The kernel ends
  # the namespace's processes when its first one (PID 1, the shell running
  # the inner run.sh) dies; unshare kills that one when it dies, and dies
  # with this script (its parent-death signal).
  args=("$scenario" --out "$out" --rate "$rate" --period "$period" --run-id "$run_id" --timeout "$timeout"
        --join-timeout "$join_timeout" --drop-rate "$drop" --sample-s "$sample_s" ${key:+--key "$key"} "${sets[@]+"${sets[@]}"}")
  # (--mount-proc: a /proc of the namespace's own PIDs, which run.sh reads.)
  ns=(unshare -n -p -f --kill-child --mount-proc)
  [ "$(id -u)" -eq 0 ] || ns=(unshare -r -n -p -f --kill-child --mount-proc)
  if ! "${ns[@]}" true 2>/dev/null; then
    failed "cannot make private network and PID namespaces here (${ns[*]} is not permitted); run as root, or pass --lcm-url URL to run on a network with a multicast route" 2
  fi
  marker=(env MARSIM_OUTER_NS="$(readlink /proc/self/ns/net) $(readlink /proc/self/ns/pid)" BUILD_DIR="$build")
  # The namespace's first process (PID 1) is a shell waiting for the inner
  # run.sh: bash itself as PID 1 loses track of a stopped child.
  launch=(setpriv --pdeathsig KILL -- "${ns[@]}" -- sh -c '"$@"; exit $?' marsim-ns "${marker[@]}" "$0" "${args[@]}")
  rc=0
  if [ -n "$view" ]; then  # serve the page out here, relayed from inside the namespace
    source "$here/view/run_view.sh"
    # The page is held (view_finish) only once the results below are final
    # and printed, whichever way this script exits.
    trap 'view_finish || true' EXIT
    view_outer "$view_port" "${launch[@]}" || rc=$?
  else
    "${launch[@]}" &
    ns_pid=$!
    # unshare ignores INT and TERM (and so does the namespace's PID 1): hand
    # them to the inner run.sh, its child.
    trap 'for c in $(pgrep -P "$ns_pid"); do pkill -TERM -P "$c" 2>/dev/null || true; done' INT TERM
    # Wait until the namespace has ended (a signal interrupts a wait, which
    # then says 128 + the signal, not the run's status), then take the run's
    # own status: bash keeps an ended child's status for one more wait.
    until wait "$ns_pid" 2>/dev/null; ! kill -0 "$ns_pid" 2>/dev/null; do :; done
    rc=0
    wait "$ns_pid" || rc=$?
    trap - INT TERM
  fi
  if [ "$rc" -eq 3 ] && [ -f "$out/summary.json" ]; then
    finished  # a whole run; its flight ended otherwise than planned (summary.json: ended_by)
    exit 3
  fi
  if [ "$rc" -ne 0 ]; then
    # The inner run wrote its reason; if it could not (killed), say so here.
    if grep -q "has not finished" "$out/FAILED" 2>/dev/null; then
      failed "run $run_id ended with code $rc before saying why" "$rc"
    fi
    exit "$rc"
  fi
  finished
  exit 0
fi

# The processes (inner run, or --lcm-url).
if [ -n "$inner" ]; then
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
  url="udpm://239.255.76.67:7667?ttl=0"
fi
export LCM_DEFAULT_URL="$url"

common=(--run-id "$run_id" --lcm-url "$url" --timeout "$timeout" --join-timeout "$join_timeout" --drop-rate "$drop" ${key:+--key "$key"})
pids=()          # the run's processes, children of this script
prefixers=()     # their stderr prefixers
extra_pids=()    # the view's, not children of this script
declare -A name_of=()
# Lost participants, as the processes' own messages name them: one line
# each into a pipe (no file: nothing left behind).
exec 7<> <(:)
prefix() {  # prefix NAME: stderr lines as "[NAME] line", noting who was lost
  local line
  while IFS= read -r line; do
    printf '[%s] %s\n' "$1" "$line" >&2
    case "$line" in
      *"no answer from "*) line="${line#*no answer from }"; line="${line%% *}"; printf '%s\n' "${line%,}" >&7 ;;
      *"no tick from the integrator"*) printf 'integrator\n' >&7 ;;
    esac
  done
}
stop_all() {
  local p
  for p in "${pids[@]+"${pids[@]}"}" "${extra_pids[@]+"${extra_pids[@]}"}"; do
    kill -TERM "$p" 2>/dev/null || true
    kill -CONT "$p" 2>/dev/null || true  # a stopped process takes its TERM too
  done
}
finish_all() {  # after stop_all: every process gone, every message printed
  local p
  for p in "${pids[@]+"${pids[@]}"}"; do wait "$p" 2>/dev/null || true; done
  for p in "${prefixers[@]+"${prefixers[@]}"}"; do wait "$p" 2>/dev/null || true; done
}
trap 'stop_all; finish_all; failed "run $run_id interrupted; every process stopped (what was logged is in $out/*.part)" 130' INT TERM

start() {  # start NAME CMD...: CMD as a child of this script, killed when it dies
  local n="$1" fd; shift
  exec {fd}> >(prefix "$n")
  prefixers+=($!)
  setpriv --pdeathsig KILL -- "$@" 2>&$fd &
  pids+=($!)
  name_of[$!]="$n"
  exec {fd}>&-
}
# The live view (--view, or relaying for the run.sh outside this namespace).
if [ -n "$view" ] || [ -n "${MARSIM_VIEW_SOCKET:-}" ]; then
  source "$here/view/run_view.sh"
  view_inner "$url" "$view_port" || failed "the live view did not start" 1
  extra_pids=("${pids[@]+"${pids[@]}"}")
  pids=()
fi
if wants logger; then
  start logger "$build/bin/marsim-logger" --out "$out" --scenario "$scenario" "${sets[@]+"${sets[@]}"}" \
    --sample-s "$sample_s" "${common[@]}" --seed 4
fi
if wants atmosphere; then
  start atmosphere "$build/bin/marsim-atmosphere" serve "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" --seed 3
fi
if wants guidance; then
  start guidance "$build/bin/marsim-guidance" "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" --seed 2
fi
# The integrator's status line on stdout: in place on a terminal, else a
# line every 5 s when paced (--rate R > 0).
progress=none
if [ -t 1 ]; then progress=tty; elif [ "$rate" != 0 ]; then progress=lines; fi
if wants integrator; then
  start integrator "$build/bin/marsim-integrator" "$scenario" "${sets[@]+"${sets[@]}"}" "${common[@]}" \
    --rate "$rate" --period "$period" --seed 1 --no-wall-time --progress "$progress"
fi

# stopped_one: the name of a process of the run that is stopped (SIGSTOP), if any.
stopped_one() {
  local p st
  for p in "${pids[@]}"; do
    st="$(state_of "$p")"
    # T: stopped by a signal. (t, a tracing stop, is LeakSanitizer checking an
    # exiting process under scripts/test.sh --sanitize, not a stopped one.)
    case "$st" in T) echo "${name_of[$p]}"; return ;; esac
  done
}
signal_name() { kill -l "$1" 2>/dev/null || echo "$1"; }

# Wait for all. On the first failure the others have a moment to end on
# their own (an abort ends them all), then are stopped; the cause is judged
# from every code seen: a stopped or killed process, a failed write, bad
# input, a process named by a timeout, else the first failure's own code.
left=("${pids[@]}")
declare -A code_of=()
first=""
state_of() {  # state_of PID: R, S, T (stopped), Z, ...; empty: gone (no fork: read, not sed)
  local line=""
  { read -r line < "/proc/$1/stat"; } 2>/dev/null || true
  line="${line##*) }"
  echo "${line%% *}"
}
off_plan=""  # the integrator's 3: a whole run whose flight ended otherwise than planned
drop() {  # drop PID CODE: PID has ended with CODE
  local p rest=()
  for p in "${left[@]}"; do [ "$p" = "$1" ] || rest+=("$p"); done
  left=("${rest[@]+"${rest[@]}"}")
  code_of[$1]=$2
  if [ "$2" -eq 3 ] && [ "${name_of[$1]}" = integrator ]; then off_plan=1; return; fi
  [ "$2" -eq 0 ] || [ -n "$first" ] || first="$1"
}
reap() {  # reap: waits for the next process to end; its code in code_of
  local rc=0 who="" p st live=()
  # Only the running ones: bash loses track of a stopped child.
  for p in "${left[@]}"; do st="$(state_of "$p")"; [ "$st" = T ] || [ "$st" = t ] || live+=("$p"); done
  if [ ${#live[@]} -eq 0 ]; then sleep 0.05; return 0; fi
  # (A child killed by a signal, e.g. stop_all's TERM, bash forgets as a job
  # at once: wait -n says "no such job" for it. wait PID still has its code.)
  wait -n -p who "${live[@]}" 2> /dev/null || rc=$?
  if [ -n "${who:-}" ]; then drop "$who" "$rc"; return 0; fi
  for p in "${live[@]}"; do
    st="$(state_of "$p")"
    if [ -z "$st" ] || [ "$st" = Z ]; then
      rc=0; wait "$p" 2> /dev/null || rc=$?
      [ "$rc" -ne 127 ] || rc=1  # not even that: its code is lost
      drop "$p" "$rc"
    fi
  done
  sleep 0.05
}
running() {  # running: processes of the run still running (not ended, not stopped), by pid
  local p st
  for p in "${left[@]+"${left[@]}"}"; do
    st="$(state_of "$p")"
    case "$st" in Z|T|t|"") ;; *) echo "$p" ;; esac
  done
}
while [ ${#left[@]} -gt 0 ] && [ -z "$first" ]; do reap; done
status=0 why=""
if [ -n "$first" ]; then
  stopped="$(stopped_one)"
  until_s=$(( ${EPOCHREALTIME/[.,]/} / 1000 + 1500 ))  # [ms]: up to 1.5 s
  while [ -n "$(running)" ] && [ $(( ${EPOCHREALTIME/[.,]/} / 1000 )) -lt "$until_s" ]; do sleep 0.05; done
  for p in "${left[@]+"${left[@]}"}"; do
    case "$(state_of "$p")" in Z|"") reap ;; esac  # the ended ones' codes
  done
  stop_all
  lost=""
  while read -r -t 0.05 -u 7 l; do [ -n "$lost" ] || lost="$l"; done
  n="${name_of[$first]}" rc="${code_of[$first]}"
  killed="" io="" bad=""
  for p in "${!code_of[@]}"; do
    c="${code_of[$p]}"
    if [ "$c" -gt 128 ] && [ "$c" -ne 130 ] && [ "$c" -ne 143 ]; then killed="$p"; fi
    [ "$c" -ne 5 ] || io="$p"
    [ "$c" -ne 2 ] || bad="$p"
  done
  if [ -n "$stopped" ]; then
    status=4 why="marsim-$stopped is stopped (SIGSTOP?) and answers no more; marsim-$n exited with code $rc"
  elif [ -n "$killed" ]; then
    status=4 why="marsim-${name_of[$killed]} died (SIG$(signal_name $((code_of[$killed] - 128))))"
  elif [ -n "$io" ]; then
    status=5 why="marsim-${name_of[$io]} could not write its output (see its message above)"
  elif [ -n "$bad" ]; then
    status=2 why="marsim-${name_of[$bad]} refused its input (see its message above)"
  elif [ "$rc" -eq 130 ] || [ "$rc" -eq 143 ]; then
    status=130 why="marsim-$n was interrupted (SIG$(signal_name $((rc - 128))))"
  elif [ -n "$lost" ]; then
    status=4 why="marsim-$lost stopped answering (marsim-$n exited with code $rc)"
  else
    status=$rc why="marsim-$n exited with code $rc"
  fi
  echo "run.sh: $why; stopping the run" >&2
fi
until_s=$(( ${EPOCHREALTIME/[.,]/} / 1000 + 5000 ))  # [ms]: up to 5 s for the stopped ones to end
while [ ${#left[@]} -gt 0 ] && [ $(( ${EPOCHREALTIME/[.,]/} / 1000 )) -lt "$until_s" ]; do reap; done
for p in "${left[@]+"${left[@]}"}"; do kill -KILL "$p" 2>/dev/null || true; done
finish_all
trap - INT TERM
if [ "$status" -ne 0 ]; then
  failed "run $run_id failed: $why; what was logged is in $out/run.lcmlog.part" "$status"
fi
if [ -z "$inner" ]; then
  if wants logger; then
    finished
  else  # the results are the logger's, on its machine
    rm -f "$out/FAILED"
    echo "run.sh: marsim-{${only}} of run $run_id ended; the logger elsewhere holds the results"
  fi
fi
if [ -n "${view_pid:-}${view_relay_pid:-}" ]; then view_finish; fi
if [ -n "$off_plan" ]; then exit 3; fi
