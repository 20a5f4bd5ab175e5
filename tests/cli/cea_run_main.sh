# cea_run_main.sh: the CEA part of `make run` (examples/run-main.d/50-cea.sh): it runs, writes
# both output folders with the merge plots, and prints the two-DOF onset at its closed form
# mu_c = ((k11 - k22)^2 + 4 k12 k21) / (4 k21 k3) = 0.4 and the rotor's merging real modes.
. "$(dirname "$0")/lib.bash"
T=$SQ_TEST_TMP/run
out=$(bash "$EX/run-main.d/50-cea.sh" "$SQUEAL" "$T" 2> "$SQ_TEST_TMP/script.err")
rc=$?
checks=$((checks + 1))
[ $rc -eq 0 ] || fail "50-cea.sh: exit $rc: $(cat "$SQ_TEST_TMP/script.err")"
for d in cea-2dof cea-thesis-rotor; do
  for f in cea_modes.csv cea_critical.csv cea_merge.csv cea_frequency.png cea_merge.png cea_merge_real.png; do
    [ -s "$T/$d/$f" ] || fail "50-cea.sh: $d/$f not written"
  done
done
[ "$(grep -c '^== squeal cea' <<<"$out")" -eq 2 ] || fail "one header line per example"
mu2=$(sed -n 's/^critical_mu = \([0-9.e-]*\).*/\1/p' <<<"$out" | head -1)
python3 -c "import sys; sys.exit(0 if abs($mu2 / 0.4 - 1) < 1e-6 else 1)" || fail "two-DOF critical mu $mu2, want 0.4"
expect_out "real modes 1 (213.11 Hz) and 2 (285.02 Hz) merge" "two-DOF: the two real modes sqrt((5e6 -+ sqrt(2) 1e6) / 2) / (2 pi) merge"
[ "$(grep -c 'real modes .* merge' <<<"$out")" -ge 2 ] || fail "the rotor's merging real modes listed"
finish
