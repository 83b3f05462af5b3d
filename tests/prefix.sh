# Sourced by tests/preamble.sh and the tests that read an install (after
# they set $build, $tmp and fail()).
# The build installed under a prefix: the install.prefix fixture's
# ($MARSIM_TEST_PREFIX, made once for the tests that read it), else a
# cmake --install of our own into $tmp/prefix.
#   prefix="$(installed_prefix)"
installed_prefix() {
  if [ -n "${MARSIM_TEST_PREFIX:-}" ] && [ -x "$MARSIM_TEST_PREFIX/bin/marsim-solo" ]; then
    echo "$MARSIM_TEST_PREFIX"
    return
  fi
  cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
  echo "$tmp/prefix"
}
