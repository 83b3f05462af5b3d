#!/usr/bin/env bash
# run.sh --only: a run split in two halves (as on two machines), each
# run.sh starting some of the processes on one --lcm-url, gives the same
# summary.json and trajectory.csv as one run.sh starting all four.
# Both halves are given the same key file (--only on --lcm-url needs one).
# --only without --lcm-url, or with an unknown process, is refused (2).
source "$(dirname "$0")/lib.sh"
url="udpm://239.255.76.67:7667?ttl=0"
key="$tmp/run.key"
(umask 077 && head -c 32 /dev/urandom > "$key")
"$runsh" "$woolley" --out "$tmp/whole" > /dev/null 2> "$tmp/whole.err" || { cat "$tmp/whole.err"; fail "the whole run failed"; }
"$runsh" "$woolley" --lcm-url "$url" --only guidance,logger --key "$key" --out "$tmp/b" > "$tmp/b.out" 2> "$tmp/b.err" & b=$!
"$runsh" "$woolley" --lcm-url "$url" --only integrator,atmosphere --key "$key" --out "$tmp/a" > "$tmp/a.out" 2> "$tmp/a.err" || {
  cat "$tmp/a.err"; fail "the integrator's half failed"; }
wait "$b" || { cat "$tmp/b.err"; fail "the logger's half failed"; }
for f in summary.json trajectory.csv; do
  cmp "$tmp/whole/$f" "$tmp/b/$f" || fail "$f of the split run differs from the whole run's"
done
[ ! -e "$tmp/a/summary.json" ] || fail "the half without the logger wrote a summary"
[ ! -e "$tmp/a/FAILED" ] || fail "the half without the logger left FAILED"
rc=0; "$runsh" "$woolley" --only logger --out "$tmp/c" > /dev/null 2> "$tmp/c.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "needs --lcm-url" "$tmp/c.err" || fail "--only without --lcm-url: code $rc"
rc=0; "$runsh" "$woolley" --lcm-url "$url" --only logger,clock --out "$tmp/c" > /dev/null 2> "$tmp/c.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "unknown process 'clock'" "$tmp/c.err" || fail "--only clock: code $rc"
pass
