#!/usr/bin/env bash
# The live view in a real browser: headless Chromium loads the page of
# scripts/run.sh --view, watches the Woolley ascent fly at 150x, and its
# screenshot shows Mars and the trajectory (tests/view_browser.py); then the
# same for the ascent by RKF78 at 75x (its path drawn from Hermite step
# polynomials; slower, so that the growing path is seen on a loaded machine).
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
# A Runge-Kutta run draws its path too, from its steps' Hermite interpolants.
mkdir "$tmp/rkf78"
python3 "$here/tests/view_browser.py" "$chrome" "$(marsim_view)" "$tmp/rkf78" "${shot%.png}_rkf78.png" -- \
  "$runsh" "$woolley" --integrator rkf78 --out "$tmp/rkf78/run" --rate 75 --view ||
  fail "the browser test failed for rkf78 (screenshot: ${shot%.png}_rkf78.png)"
pass
