# scripts/run.sh --view: the live view's part of a run (sourced by run.sh).
#
# A run normally has a private network namespace, whose 127.0.0.1 a browser
# outside cannot reach. So marsim-view serves the page outside, in the
# user's network, on 127.0.0.1, and a relay inside the namespace joins the
# run's multicast group and forwards every LCM packet to it through a unix
# datagram socket: a file, which both namespaces see (view_outer, then
# view_inner inside). Where the run has no namespace of its own (--lcm-url,
# or run.sh already inside one, as in the tests) marsim-view joins the run's
# URL directly (view_inner alone).

# The one place that says where marsim-view is.
view_exe="${MARSIM_VIEW:-$here/view/marsim-view}"
view_pid="" view_relay_pid="" view_dir="" view_url=""

view_hint() {
  if [ "${rate:-0}" = 0 ]; then
    echo "run.sh: (at --rate 0 the flight is over in about a second; --rate 20 shows it flying)" >&2
  fi
}

# view_serve PORT ARGS...: starts marsim-view ARGS serving on 127.0.0.1:PORT
# (another port if that one is taken) and prints its URL once it serves.
view_serve() {
  local port="$1"; shift
  [ -n "$view_dir" ] || view_dir="$(mktemp -d /tmp/marsim-view.XXXXXX)"
  # Not a child of run.sh (whose plain `wait` waits for the run's processes).
  # run.sh's --key (its $key): the page shows only messages with the run's tag.
  view_pid=$( ("$view_exe" --port "$port" --url-file "$view_dir/url" --client-file "$view_dir/client" \
                ${key:+--key "$key"} "$@" > /dev/null \
                2> >(sed 's/^/[view] /' >&2) & echo $!) )
  local i
  for i in $(seq 200); do
    [ -f "$view_dir/url" ] && break
    kill -0 "$view_pid" 2>/dev/null || break
    sleep 0.05
  done
  if [ ! -f "$view_dir/url" ]; then
    echo "run.sh: marsim-view did not start" >&2
    return 1
  fi
  view_url="$(cat "$view_dir/url")"
  echo "run.sh: live view at $view_url" >&2
  view_hint
}

# view_outer PORT CMD...: (outside the namespace) serves the page here, fed
# through a unix socket, and runs CMD, the namespaced run, which relays to it.
# The viewer outlives CMD: the caller writes the run's results first (its
# result lines, FAILED removed), then calls view_finish, which holds the page.
view_outer() {
  local port="$1" rc=0; shift
  view_dir="$(mktemp -d /tmp/marsim-view.XXXXXX)"
  view_serve "$port" --from-socket "$view_dir/lcm.sock" || return 1
  MARSIM_VIEW_SOCKET="$view_dir/lcm.sock" "$@" || rc=$?
  return $rc
}

# view_inner URL PORT: (in the run's network, before its processes start)
# relays to the outer viewer's socket if there is one, else serves here.
view_inner() {
  local url="$1" port="$2"
  if [ -n "${MARSIM_VIEW_SOCKET:-}" ]; then
    local ready
    ready="$(dirname "$MARSIM_VIEW_SOCKET")/relay.ready"
    view_relay_pid=$( ("$view_exe" --relay-to "$MARSIM_VIEW_SOCKET" --lcm-url "$url" --ready-file "$ready" \
                        > /dev/null 2> >(sed 's/^/[view relay] /' >&2) & echo $!) )
    local i
    for i in $(seq 200); do
      [ -f "$ready" ] && break
      kill -0 "$view_relay_pid" 2>/dev/null || break
      sleep 0.05
    done
    [ -f "$ready" ] || { echo "run.sh: the view's relay did not start" >&2; return 1; }
    pids+=("$view_relay_pid")
  else
    view_serve "$port" --lcm-url "$url" || return 1
    pids+=("$view_pid")
  fi
  # MARSIM_VIEW_WAIT=S: hold the start until a page watches (at most S s).
  if [ -n "${MARSIM_VIEW_WAIT:-}" ]; then
    local d="${view_dir:-$(dirname "${MARSIM_VIEW_SOCKET:-.}")}" i
    echo "run.sh: waiting up to $MARSIM_VIEW_WAIT s for a browser to open the view" >&2
    for i in $(seq $(( MARSIM_VIEW_WAIT * 10 ))); do
      [ -f "$d/client" ] && break
      sleep 0.1
    done
  fi
}

# view_finish: after the run and its results. On a terminal (or with
# MARSIM_VIEW_HOLD=1) the page stays up until Ctrl-C or TERM; otherwise the
# viewer stops with the run.
view_finish() {
  if [ -n "$view_relay_pid" ]; then
    view_stop "$view_relay_pid"
    view_relay_pid=""
  fi
  [ -n "$view_pid" ] || return 0
  if { { [ -t 0 ] && [ -t 2 ]; } || [ "${MARSIM_VIEW_HOLD:-}" = 1 ]; } && kill -0 "$view_pid" 2>/dev/null; then
    echo "run.sh: the view stays at $view_url; Ctrl-C stops it" >&2
    trap 'kill "$view_pid" 2>/dev/null || true' INT TERM
    while view_alive "$view_pid"; do sleep 0.2 || true; done  # Ctrl-C ends the sleep too
    trap - INT TERM
  fi
  view_stop "$view_pid"
  view_pid=""
  rm -rf "$view_dir"
}

view_alive() {  # view_alive PID: running (not gone, nor a zombie left to init to reap)
  kill -0 "$1" 2>/dev/null && [ "$(ps -o stat= -p "$1" 2>/dev/null | cut -c1)" != Z ]
}
view_stop() {  # view_stop PID: stops a viewer or relay and waits until it is gone
  kill "$1" 2>/dev/null || return 0
  local i
  for i in $(seq 50); do view_alive "$1" || return 0; sleep 0.05; done
  kill -9 "$1" 2>/dev/null || true
}
