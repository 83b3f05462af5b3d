#!/usr/bin/env bash
# python/marsim_log.py reads a real run's log as marsim-log (liblcm's reader
# and the C++ types) and the logger's trajectory.csv do: same messages, the
# same states to the last bit, the same Taylor steps, a dense output that
# chains; a cut log ends at its last whole event, a corrupt one is an error;
# a capture's handshake, resent copies and receive order read as the run's
# log, and two runs in one file need run_id (tests/python_capture.py).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/bin.sh"
py="$(marsim_python)" || fail "python3 with numpy is missing"
marsim_log="$(marsim_bin marsim-log)" || fail "marsim-log is missing"
"$runsh" "$woolley" --out "$tmp/run" > /dev/null 2> "$tmp/run.err" || { cat "$tmp/run.err"; fail "run failed"; }
"$marsim_log" check "$tmp/run/run.lcmlog" > "$tmp/check.txt" || { cat "$tmp/check.txt"; fail "marsim-log check failed"; }
"$marsim_log" taylor "$tmp/run/run.lcmlog" > "$tmp/taylor.csv" || fail "marsim-log taylor failed"
# The import as docs/python.md shows it.
"$py" -c "import marsim_log; r = marsim_log.load('$tmp/run/run.lcmlog'); print(len(r.states), 'states')" \
  || fail "import marsim_log failed"
"$py" "$here/tests/python_log.py" "$tmp/run" "$tmp/check.txt" "$tmp/taylor.csv" || fail "marsim_log disagrees"
# What a capture of the bus holds (handshake, resends, two runs), made from two runs' logs.
"$runsh" "$woolley" --out "$tmp/run2" --run-id 77 > /dev/null 2> "$tmp/run2.err" || { cat "$tmp/run2.err"; fail "run 2 failed"; }
"$py" "$here/tests/python_capture.py" "$tmp/run/run.lcmlog" "$tmp/run2/run.lcmlog" || fail "marsim_log misreads a capture"
pass
