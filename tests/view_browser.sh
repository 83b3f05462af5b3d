#!/usr/bin/env bash
# The live view in a real browser: headless Chromium loads the page of
# scripts/run.sh --view, watches the Woolley ascent fly at 150x, and its
# screenshot shows Mars and the trajectory (tests/view_browser.py).
# Skips (exit 77) only where Chromium is absent or cannot start at all.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
chrome="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$chrome" ]; then
  echo "SKIP: no chromium here (scripts/setup.sh installs Debian's chromium)"
  exit 77
fi
if ! timeout 60 "$chrome" --headless --no-sandbox --dump-dom about:blank > /dev/null 2> "$tmp/chromium.err"; then
  echo "SKIP: chromium cannot start here:"
  tail -5 "$tmp/chromium.err"
  exit 77
fi
[ -f "$here/view/node_modules/three/package.json" ] || fail "three.js is not installed in view/ (scripts/setup.sh)"
shot="${MARSIM_VIEW_SCREENSHOT:-$build/view_browser.png}"
python3 "$here/tests/view_browser.py" "$chrome" "$(marsim_view)" "$tmp" "$shot" -- \
  "$runsh" "$woolley" --out "$tmp/run" --rate 150 --view || fail "the browser test failed (screenshot: $shot)"
pass
