# Where the tests of python/ and view/ find things: one place to repoint
# when the build layout changes. Sourced after lib.sh (which sets $build).
#   marsim_bin NAME    the path of executable NAME: $MARSIM_BIN_DIR, else build/bin
#   marsim_view        marsim-view (as view/run_view.sh finds it)
#   marsim_python      a python3 that has numpy (Debian's python3-numpy)
marsim_bin() {
  local d
  for d in ${MARSIM_BIN_DIR:+"$MARSIM_BIN_DIR"} "$build/bin"; do
    if [ -x "$d/$1" ]; then echo "$d/$1"; return 0; fi
  done
  echo "no executable $1 under $build (set MARSIM_BIN_DIR)" >&2
  return 1
}
marsim_view() { echo "${MARSIM_VIEW:-$here/view/marsim-view}"; }
marsim_python() {
  local p
  for p in python3 /usr/bin/python3; do
    if "$p" -c "import numpy" 2>/dev/null; then echo "$p"; return 0; fi
  done
  echo "no python3 with numpy (apt-get install python3-numpy)" >&2
  return 1
}
export PYTHONPATH="${MARSIM_PYTHON_DIR:-$build/python}${PYTHONPATH:+:$PYTHONPATH}"
