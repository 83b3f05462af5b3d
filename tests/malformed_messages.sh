#!/usr/bin/env bash
# Malformed messages on every marsim channel (wrong fingerprint, truncated,
# noise) are counted and ignored: the run completes with the clean result.
# (The noisy run is on this namespace's bus, --lcm-url, where the injector is;
# --insecure: unkeyed, as the clean run, so that the messages reach the decoders
# and the logs compare.)
source "$(dirname "$0")/lib.sh"
"$runsh" "$woolley" --out "$tmp/clean" > /dev/null 2> "$tmp/clean.err" || { cat "$tmp/clean.err"; fail "clean run"; }
"$build/bin/marsim-inject" 8 > "$tmp/inject.out" &
inj=$!
sleep 0.3
"$runsh" "$woolley" --lcm-url "$LCM_DEFAULT_URL" --out "$tmp/noisy" --rate 400 --insecure > /dev/null 2> "$tmp/noisy.err" || { cat "$tmp/noisy.err"; fail "run under malformed messages failed"; }
kill $inj 2>/dev/null || true
wait $inj 2>/dev/null || true
grep -E "malformed [1-9]" "$tmp/noisy.err" > /dev/null || { cat "$tmp/noisy.err"; fail "no malformed message was counted"; }
for f in summary.json trajectory.csv run.lcmlog; do
  cmp "$tmp/clean/$f" "$tmp/noisy/$f" || fail "$f differs from the clean run"
done
pass
