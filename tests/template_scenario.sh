#!/usr/bin/env bash
# scenarios/template.ini (docs/scenarios.md): marsim-solo --check accepts it,
# it flies to its own [target] apoapsis_km (to 1 km), and a copy of it in a
# folder outside the tree flies to the same summary (its table found in the
# data folder, not beside it).
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
solo="$build/bin/marsim-solo"
tpl="$here/scenarios/template.ini"
"$solo" "$tpl" --check || fail "marsim-solo --check rejects the template"
"$solo" "$tpl" --no-wall-time --summary-json "$tmp/summary.json" > /dev/null || fail "the template does not fly"
mkdir -p "$tmp/elsewhere"
cp "$tpl" "$tmp/elsewhere/template.ini"
"$solo" "$tmp/elsewhere/template.ini" --no-wall-time --summary-json "$tmp/copy.json" > /dev/null \
  || fail "a copy of the template outside scenarios/ does not fly"
cmp -s "$tmp/summary.json" "$tmp/copy.json" || fail "the copy's summary differs"
target="$(sed -n 's/^apoapsis_km *= *\([0-9.]*\).*/\1/p' "$tpl")"
python3 - "$tmp/summary.json" "$target" <<'PY' || fail "the template misses its target apoapsis"
import json, sys
got = json.load(open(sys.argv[1]))["apoapsis"]["altitude_km"]
print("template apoapsis %.6f km, target %s km" % (got, sys.argv[2]))
sys.exit(0 if abs(got - float(sys.argv[2])) < 1.0 else 1)
PY
echo "1 passed, 0 failed"
