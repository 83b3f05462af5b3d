#!/usr/bin/env bash
# The atmosphere server answers point queries over LCM with what the fit
# gives locally.
source "$(dirname "$0")/lib.sh"
"$build/bin/marsim-atmosphere" serve "$woolley" --run-id 77 --timeout 20 2> "$tmp/serve.err" &
srv=$!
for h in 0 37.5 150 250; do
  remote=$("$build/bin/marsim-atmosphere" ask --height-km "$h" --lat 18.44 --lon 77.45) || { cat "$tmp/serve.err"; fail "no answer for $h km"; }
  local_=$("$build/bin/marsim-atmosphere" query --table "$here/data/mars-gram/MarsGRAMNominal.txt" --height-km "$h" --lat 18.44 --lon 77.45)
  [ "$remote" = "$local_" ] || fail "at $h km the server says '$remote', the fit '$local_'"
  echo "$remote"
done
kill $srv 2>/dev/null || true
pass
