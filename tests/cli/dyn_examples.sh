# dyn_examples.sh: the lumped-model examples through simulate, stability and sweep against
# closed forms (belt stick-slip period, Shin boundary N beta = c/2, mode-coupling threshold)
# and the outputs (CSV headers with units, plots, identical sweeps on 1 and 2 threads).
. "$(dirname "$0")/lib.bash"
O="$SQ_TEST_TMP/out"

# belt: T = 2D/v + (pi + 2 atan(v/(omega D)))/omega with D = 0.15 m, v = 0.1 m/s, omega = 1
run simulate "$EX/dyn-belt.ini" --json
expect_rc 0 "belt simulate"
[ "$(json_get 'd["classification"]')" = "limit_cycle" ] || fail "belt: limit cycle"
[ "$(json_get 'abs(d["period_s"] / (3 + 3.141592653589793 + 2 * 0.5880026035475675) - 1) < 1e-6')" = "True" ] || fail "belt: period closed form"
[ "$(json_get 'abs(d["stick_fraction"] - 3 / 7.317597860684928) < 2e-3')" = "True" ] || fail "belt: stick fraction 2D/v/T"
[ "$(json_get 'abs(d["dominant_frequency_hz"] * 7.317597860684928 - 1) < 0.05')" = "True" ] || fail "belt: spectral peak at 1/T within the resolution"
[ "$(json_get 'sorted(d.keys())[:5]')" = "['amplitude', 'classification', 'dominant_frequency_hz', 'duration_s', 'events']" ] || fail "simulate JSON keys"

run simulate "$EX/dyn-belt.ini" --out "$O/sim"
expect_rc 0 "belt simulate --out"
expect_out "limit_cycle" "table for people"
for f in time_history.csv events.csv spectrum.csv time_history.png phase_x.png spectrum.png; do
  [ -s "$O/sim/$f" ] || fail "$f written"
done
grep -q '^time_s,x_m,x_velocity_m_s,belt_normal_n,belt_mode$' "$O/sim/time_history.csv" || fail "time history header with units"
grep -q '^frequency_hz,x_amplitude_m$' "$O/sim/spectrum.csv" || fail "spectrum header"

# Shin: beta = 0.08, N = 1, c = 0.1, m = 1: real parts -c/2 = -0.05 and (2 N beta - c)/2 = 0.03
run stability "$EX/dyn-shin.ini" --json
expect_rc 0 "shin stability"
[ "$(json_get 'd["stable"]')" = "False" ] || fail "shin unstable at N beta > c/2"
[ "$(json_get 'sorted(round(e["real"], 9) for e in d["eigenvalues"])')" = "[-0.05, 0.03]" ] || fail "shin real parts"
[ "$(json_get 'sorted(d["eigenvalues"][0].keys())')" = "['damping_ratio', 'frequency_hz', 'imag', 'real']" ] || fail "eigenvalue keys"
run stability "$EX/dyn-shin.ini" --json --set "friction pad_disc.beta=0.04"
[ "$(json_get 'd["stable"]')" = "True" ] || fail "shin stable at N beta < c/2"

# sweep over beta: boundary at 0.05 s/m; the same CSV on 1 and 2 threads
run sweep "$EX/dyn-shin.ini" --vary "friction pad_disc.beta=0:0.1:21" --vary "damper cp.damping=0.1:0.1:1" --out "$O/s1" --threads 1
expect_rc 0 "sweep 1 thread"
run sweep "$EX/dyn-shin.ini" --vary "friction pad_disc.beta=0:0.1:21" --vary "damper cp.damping=0.1:0.1:1" --out "$O/s2" --threads 2 --json
expect_rc 0 "sweep 2 threads"
cmp -s "$O/s1/sweep.csv" "$O/s2/sweep.csv" || fail "identical sweep on 1 and 2 threads"
[ -s "$O/s2/sweep.png" ] || fail "sweep map written"
[ "$(json_get 'd["unstable"]')" = "10" ] || fail "10 of 21 points beyond N beta = c/2"
grep -q '^friction pad_disc.beta,damper cp.damping,max_real_1_s,frequency_hz,stable$' "$O/s1/sweep.csv" || fail "sweep header"

# mode coupling: flutter above mu = 0.4167 (ky = 1.5, kx = 1, kc = 0.5)
run sweep "$EX/dyn-mode-coupling.ini" --vary "friction belt.mu_k=0.40:0.43:4" --json
expect_rc 0 "mode-coupling sweep"
[ "$(json_get '[p["stable"] for p in d["results"]]')" = "[True, True, False, False]" ] || fail "flutter threshold between 0.41 and 0.42"

# simulate sweep: from rest the undamped belt sticks and slips; without static excess
# (mu_s = mu_k, D = 0) the period formula gives 2 pi / omega
run sweep "$EX/dyn-belt.ini" --vary "friction belt.mu_s=0.25:0.4:2" --simulate --json --set simulate.duration=60
expect_rc 0 "sweep --simulate"
[ "$(json_get '[p["classification"] for p in d["results"]]')" = "['limit_cycle', 'limit_cycle']" ] || fail "stick-slip classified"
[ "$(json_get '[round(p["period_s"], 5) for p in d["results"]]')" = "[6.28319, 7.3176]" ] || fail "sweep periods 2 pi and T"
run sweep "$EX/dyn-shin.ini" --vary "friction pad_disc.beta=0:0.1:3" --vary "damper cp.damping=0.1:0.2:2" --out "$O/map"
expect_rc 0 "two-parameter map"
[ -s "$O/map/sweep.png" ] || fail "map written"

# the thesis figures: linear verdict of the supported model agrees with its simulation
for set in "beta=0.1" "beta=0.01"; do
  run stability "$EX/dyn-thesis-4dof-supported.ini" --json --set "friction pad_disc.$set"
  stable=$(json_get 'd["stable"]')
  run simulate "$EX/dyn-thesis-4dof-supported.ini" --json --set "friction pad_disc.$set" \
      --set "friction pad_disc.mu_s=0.1" --set "simulate.initial=x1=0.01"
  cls=$(json_get 'd["classification"]')
  case "$stable/$cls" in True/steady_sliding|True/unsettled|False/limit_cycle|False/divergent) ;;
    *) fail "thesis $set: stability $stable but simulation $cls" ;; esac
done
run simulate "$EX/dyn-thesis-4dof.ini" --json
expect_rc 0 "literal thesis model (Figure 4.2)"
[ "$(json_get 'd["classification"]')" = "limit_cycle" ] || fail "Figure 4.2: limit cycle of x1, x2"
finish
