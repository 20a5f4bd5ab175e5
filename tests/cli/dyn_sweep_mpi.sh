# dyn_sweep_mpi.sh: squeal-mpi under mpirun splits a sweep's points across processes and
# gives the one-process answer: sweep.csv byte for byte (stability map, and with --simulate
# the classification and amplitude), written once by rank 0; bad input exits 2 with one
# message; more processes than points is refused.  Skipped when squeal-mpi was not built or
# mpirun cannot start two processes here.
. "$(dirname "$0")/lib.bash"
MPI_SQUEAL=${SQUEAL_MPI:-}
[ -n "$MPI_SQUEAL" ] && [ -x "$MPI_SQUEAL" ] || { echo "squeal-mpi not built: skipped"; exit 77; }
command -v mpirun >/dev/null 2>&1 || { echo "no mpirun: skipped"; exit 77; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun -np 2 true >/dev/null 2>&1 || { echo "mpirun cannot start processes here: skipped"; exit 77; }
export SQUEAL_CACHE_DIR="$SQ_TEST_TMP/cache"
M="$EX/dyn-thesis-4dof-supported.ini"
V=(--vary "friction pad_disc.beta=0:0.5:23" --vary "damper c1.damping=0.01:0.5:17")

run sweep "$M" "${V[@]}" --out "$SQ_TEST_TMP/one" --quiet
expect_rc 0 "one-process sweep"
for np in 2 3; do
  mpirun -np $np "$MPI_SQUEAL" sweep "$M" "${V[@]}" --out "$SQ_TEST_TMP/mpi$np" --quiet \
    > "$SQ_TEST_TMP/mpi$np.out" 2>&1
  rc=$?; checks=$((checks + 1))
  [ $rc -eq 0 ] || fail "mpirun -np $np sweep: exit $rc: $(cat "$SQ_TEST_TMP/mpi$np.out")"
  cmp -s "$SQ_TEST_TMP/one/sweep.csv" "$SQ_TEST_TMP/mpi$np/sweep.csv" \
    || fail "$np processes: sweep.csv differs from one process"
  [ -s "$SQ_TEST_TMP/mpi$np/sweep.png" ] || fail "$np processes: sweep.png"
done

# --simulate: the rk4 runs of every point, split across three processes
S=(--vary "friction pad_disc.beta=0.05:0.3:7" --simulate --set simulate.method=rk4
   --set simulate.duration=60 --set simulate.time_step=0.02)
run sweep "$M" "${S[@]}" --out "$SQ_TEST_TMP/sim1" --quiet
expect_rc 0 "one-process sweep --simulate"
mpirun -np 3 "$MPI_SQUEAL" sweep "$M" "${S[@]}" --out "$SQ_TEST_TMP/sim3" --quiet >/dev/null 2>&1
cmp -s "$SQ_TEST_TMP/sim1/sweep.csv" "$SQ_TEST_TMP/sim3/sweep.csv" \
  || fail "--simulate on 3 processes differs from one process"
checks=$((checks + 1))

# the JSON and table on stdout come once, from rank 0
out=$(mpirun -np 2 "$MPI_SQUEAL" sweep "$M" --vary "friction pad_disc.beta=0:0.5:5" --json 2>/dev/null)
[ "$(json_get 'd["points"], len(d["results"])')" = "5 5" ] || fail "one JSON document with every point"
checks=$((checks + 1))

# bad input: exit 2, the message once; too many processes: exit 2
err=$(mpirun -np 2 "$MPI_SQUEAL" sweep "$M" --vary "friction pad_disc.colour=0:1:3" 2>&1 >/dev/null)
rc=$?; checks=$((checks + 1))
[ $rc -eq 2 ] || fail "bad --vary under mpirun: exit $rc, want 2"
[ "$(printf '%s\n' "$err" | grep -c 'colour')" = "1" ] || fail "the message comes once: $err"
err=$(mpirun -np 3 "$MPI_SQUEAL" sweep "$M" --vary "friction pad_disc.beta=0:0.5:2" 2>&1 >/dev/null)
rc=$?; checks=$((checks + 1))
[ $rc -eq 2 ] || fail "3 processes for 2 points: exit $rc, want 2"
case "$err" in *"at most 2"*) ;; *) fail "3 processes for 2 points: message: $err" ;; esac
finish
