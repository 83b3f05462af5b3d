#!/usr/bin/env bash
# The same small sweep run locally (two threads) and under mpirun with 2
# and 3 ranks (rank 0 coordinates, the others fly) gives the same file,
# timing columns aside; every rank flies the nominal itself, so each row's
# d_propellant_kg is the same, and the nominal's (89 deg, tsi) is 0.
source "$(dirname "$0")/lib.sh"
sweep="$build/bin/marsim-sweep"
cat > "$tmp/small.sweep" <<INI
[sweep]
scenario = $woolley
nominal = scenario
methods = tsi, rkf78
[axes]
launch.flight_path_deg = 86, 88, 89
INI
"$sweep" "$tmp/small.sweep" -o "$tmp/local.csv" --workers 2 --no-progress 2> "$tmp/local.err" ||
  { cat "$tmp/local.err"; fail "local sweep"; }
mpi=(mpirun --allow-run-as-root --oversubscribe)
# Under the sanitizers (scripts/test.sh --sanitize): Open MPI's runtime keeps
# buffers past MPI_Finalize, suppressed by library name (scripts/sanitizer.supp).
# Its libraries have no frame pointers, so the fast unwinder stops one frame
# above malloc, in a plugin already unloaded, and no name matches; the slow
# unwinder reaches libopen-rte and the others.
if sanitized_build; then
  mpi=(env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0" "${mpi[@]}")
fi
for np in 2 3; do
  "${mpi[@]}" -np $np "$sweep" "$tmp/small.sweep" -o "$tmp/mpi$np.csv" --no-progress > "$tmp/mpi$np.out" 2>&1 ||
    { cat "$tmp/mpi$np.out"; fail "mpirun -np $np"; }
  python3 "$here/tests/strip_timing.py" "$tmp/local.csv" > "$tmp/local.cmp"
  python3 "$here/tests/strip_timing.py" "$tmp/mpi$np.csv" > "$tmp/mpi$np.cmp"
  [ "$(wc -l < "$tmp/local.cmp")" -eq 7 ] || fail "expected a header and 6 rows"
  diff "$tmp/local.cmp" "$tmp/mpi$np.cmp" || fail "mpirun -np $np: the file differs from the local run's"
  python3 - "$tmp/mpi$np.csv" <<'PY' || fail "mpirun -np $np: the nominal row's d_propellant_kg is not 0"
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
nominal = [r for r in rows if r["launch.flight_path_deg"] == "89" and r["method"] == "tsi"]
sys.exit(0 if len(nominal) == 1 and nominal[0]["d_propellant_kg"] == "0" and all(r["d_propellant_kg"] for r in rows) else 1)
PY
done
# (4 lanes where the build has lane kernels for the ISA auto picks here,
# x86-64-v3; else marsim-sweep refuses --lanes 4, and the runs below fly 1.)
lanes=4
if ! "$sweep" "$tmp/small.sweep" --check --lanes 4 > /dev/null 2>&1; then
  lanes=1
  echo "sweep_mpi: no lane kernels for this CPU's instruction set in this build: --lanes 1"
fi
# The ensemble mode under MPI: each worker rank flies its cases 4 at a time
# in lanes, asking rank 0 lane by lane (more lanes than the ranks' cases,
# so some lanes get none); the same file.
"${mpi[@]}" -np 3 "$sweep" "$tmp/small.sweep" -o "$tmp/mpi_lanes.csv" --lanes $lanes --no-progress > "$tmp/mpi_lanes.out" 2>&1 ||
  { cat "$tmp/mpi_lanes.out"; fail "mpirun -np 3 --lanes 4"; }
python3 "$here/tests/strip_timing.py" "$tmp/mpi_lanes.csv" > "$tmp/mpi_lanes.cmp"
diff "$tmp/local.cmp" "$tmp/mpi_lanes.cmp" || fail "mpirun -np 3 --lanes 4: the file differs from the local run's"
"$sweep" "$tmp/small.sweep" -o "$tmp/local_lanes.csv" --workers 2 --lanes $lanes --no-progress 2> "$tmp/local_lanes.err" ||
  { cat "$tmp/local_lanes.err"; fail "local sweep --lanes 4"; }
python3 "$here/tests/strip_timing.py" "$tmp/local_lanes.csv" > "$tmp/local_lanes.cmp"
diff "$tmp/local.cmp" "$tmp/local_lanes.cmp" || fail "--lanes 4: the file differs from the run without lanes"
pass
