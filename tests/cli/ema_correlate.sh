#!/bin/bash
# ema_correlate.sh: the thesis comparison that ends `make run` (examples/run-main.d/
# 90-correlate.sh) and `squeal correlate --max-deviation`: the script writes its JSON/CSV and
# prints the Table 5.2-style table; every deviation equals 100 (f_analysis - f_test) / f_test
# recomputed from the models' JSON and examples/thesis-measured.csv; a pair is flagged
# dev>LIMIT exactly when |deviation| > LIMIT (default 10 %, and 3 % on request); a negative
# or non-numeric limit is refused (exit 2); in-plane FE modes are paired only with --in-plane.
source "$SQ_SOURCE_DIR/tests/cli/lib.bash"
T=$SQ_TEST_TMP
MEAS="$EX/thesis-measured.csv"

out=$(bash "$EX/run-main.d/90-correlate.sh" "$SQUEAL" "$T" 2> "$T/script.err")
rc=$?
checks=$((checks + 1))
[ $rc -eq 0 ] || fail "90-correlate.sh: exit $rc: $(cat "$T/script.err")"
for f in analytic.json fd.json fe.json correlation.json correlation.csv; do
  [ -s "$T/correlate/$f" ] || fail "90-correlate.sh: correlate/$f not written"
done
expect_out "test_hz   analytic" "table header with the analytic column"
rows=$(printf '%s\n' "$out" | grep -cE '^ +[0-9]+ +[0-9]+\.[0-9] ')
[ "$rows" -eq 9 ] || fail "table has $rows rows, want the 9 measured modes"

# check LIMIT CORRELATION.JSON: deviations and dev> flags against an independent recomputation.
check() {
  python3 - "$1" "$2" "$T/correlate" "$MEAS" <<'EOF'
import csv, json, sys
limit, corr, d, meas = float(sys.argv[1]), json.load(open(sys.argv[2])), sys.argv[3], sys.argv[4]
test = [float(r[0]) for r in csv.reader(l for l in open(meas) if not l.startswith("#"))
        if r[0] != "frequency_hz"]
assert corr["max_deviation_percent"] == limit, corr["max_deviation_percent"]
n = 0
for a in corr["analyses"]:
    model = json.load(open("%s/%s.json" % (d, a["method"])))["modes"]
    assert len(a["pairs"]) == len(test) == 9
    for p, ft in zip(a["pairs"], test):
        assert p["test_frequency_hz"] == ft
        fa = model[p["analysis_mode"] - 1]["frequency_hz"]
        dev = 100 * (fa - ft) / ft
        assert abs(p["deviation_percent"] - dev) < 1e-9, (a["method"], p, dev)
        fam = model[p["analysis_mode"] - 1].get("family", "out_of_plane")
        assert corr["in_plane_modes"] or not fam.startswith("in_plane"), (a["method"], ft, fam)
        flagged = "dev>" in p["doubt"]
        assert flagged == (abs(dev) > limit), (a["method"], ft, dev, p["doubt"])
        n += flagged
print("limit %g %%: %d pairs flagged" % (limit, n))
EOF
}
check 10 "$T/correlate/correlation.json" || fail "default --max-deviation 10"
run correlate "$T/correlate/analytic.json" "$T/correlate/fd.json" "$T/correlate/fe.json" "$MEAS" \
  --max-deviation 3 --json
expect_rc 0 "correlate --max-deviation 3"
printf '%s' "$out" > "$T/corr3.json"
check 3 "$T/corr3.json" || fail "--max-deviation 3"
run correlate "$T/correlate/analytic.json" "$MEAS" --max-deviation 3
expect_out "analytic:dev>3%" "the table names the doubtful pairs"
# --in-plane: the FE rotor's in-plane modes take part (the 6094.7 Hz in-plane doublet lies
# nearest the measured 6104 Hz).
if python3 -c "import json,sys; sys.exit(not any(m.get('family','').startswith('in_plane') for m in json.load(open('$T/correlate/fe.json'))['modes']))"; then
  run correlate "$T/correlate/fe.json" "$MEAS" --in-plane --json
  expect_rc 0 "correlate --in-plane"
  got=$(json_get "sum(d['in_plane_modes'] and p['analysis_mode'] and json.load(open('$T/correlate/fe.json'))['modes'][p['analysis_mode'] - 1].get('family', '').startswith('in_plane') for p in d['analyses'][0]['pairs'])")
  [ "$got" -ge 1 ] 2>/dev/null || fail "--in-plane: no in-plane FE mode paired ($got)"
fi

run correlate "$T/correlate/analytic.json" "$MEAS" --max-deviation -1 --out "$T/neg"
expect_rc 2 "negative --max-deviation"
expect_err "--max-deviation" "message names the option"
expect_no_dir "$T/neg" "negative --max-deviation"
run correlate "$T/correlate/analytic.json" "$MEAS" --max-deviation ten
expect_rc 2 "non-numeric --max-deviation"
finish
