# plate_analytic.sh: "squeal modes --method analytic" and "squeal fit" from the command line:
# table, JSON, CSV and plot outputs, --set, and every bad-input case of the issue.
. "$(dirname "$0")/lib.bash"
ROTOR="$EX/thesis-rotor.ini"

run --version
expect_rc 0 "--version"
expect_out "squeal " "--version prints the version"

run modes "$ROTOR" --json
expect_rc 0 "modes --json"
# REFERENCES.md, thesis rotor exact: 951.3 (0,0), 960.7 (1,0), 1175.6 (2,0) Hz
[ "$(json_get 'round(d["modes"][0]["frequency_hz"], 1)')" = "951.3" ] || fail "first mode 951.3 Hz"
[ "$(json_get 'd["modes"][1]["nodal_diameters"], d["modes"][1]["multiplicity"]')" = "1 2" ] || fail "(1,0) is double"
[ "$(json_get 'd["method"], len(d["modes"]), len(d["rigid_body_modes"])')" = "analytic 10 0" ] || fail "JSON shape"

run modes "$ROTOR" --json --count 3 --set disc.thickness=0.024
expect_rc 0 "--set"
# f is proportional to h for a Kirchhoff plate: doubling h doubles 951.32 Hz
[ "$(json_get 'round(d["modes"][0]["frequency_hz"] / 951.32, 3)')" = "2.0" ] || fail "--set thickness doubles f"

run modes "$ROTOR" --json --fmax 2000
[ "$(json_get 'len(d["modes"])')" = "4" ] || fail "four modes up to 2000 Hz"

run modes "$ROTOR" --json --set disc.inner_edge=free
# free-free: translation and tilt are reported apart from the elastic modes
[ "$(json_get '[m["nodal_diameters"] for m in d["rigid_body_modes"]]')" = "[0, 1]" ] || fail "rigid-body modes listed"

run modes "$ROTOR" --out "$SQ_TEST_TMP/out"
expect_rc 0 "modes --out"
expect_out "951.32" "table for people"
[ -s "$SQ_TEST_TMP/out/modes.csv" ] || fail "modes.csv written"
[ -s "$SQ_TEST_TMP/out/mode_shapes.png" ] || fail "mode_shapes.png written"
head -c 8 "$SQ_TEST_TMP/out/mode_shapes.png" | od -An -c | grep -q P || fail "PNG signature"
grep -q '^mode,frequency_hz,nodal_diameters,nodal_circles,lambda2,multiplicity$' "$SQ_TEST_TMP/out/modes.csv" || fail "CSV header with units"
[ -s "$SQ_TEST_TMP/out/modes.json" ] || fail "modes.json written with --out"
# radial shapes: unit maximum, zero at the clamped inner edge (W = 0 there), one column per mode
python3 - "$SQ_TEST_TMP/out/radial_shapes.csv" <<'PY' || fail "radial_shapes.csv: unit maximum, W(b) = 0"
import csv, sys
rows = [r for r in csv.reader(open(sys.argv[1])) if not r[0].startswith('#')]
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
assert head[0] == 'radius_m' and len(head) == 11, head
for j in range(1, 11):
    col = [r[j] for r in data]
    assert abs(max(col, key=abs) - 1) < 1e-12, (j, max(col, key=abs))
    assert abs(col[0]) < 1e-12, (j, col[0])
PY

run fit "$ROTOR" --measured "$EX/thesis-measured.csv" --json
expect_rc 0 "fit"
[ "$(json_get '"thickness_m" in d and len(d["pairs"]) == 9')" = "True" ] || fail "fit JSON"
run fit "$ROTOR" --measured "$EX/thesis-measured.csv" --json --parameter youngs_modulus
[ "$(json_get '"youngs_modulus_pa" in d')" = "True" ] || fail "fit youngs_modulus JSON"

# ---- bad input: exit 2, a message naming file, line, key and range; nothing written ----
bad() {  # bad NAME CONFIG-TEXT EXPECTED-MESSAGE
  local cfg
  cfg=$(config "$1.ini" "$2")
  run modes "$cfg" --out "$SQ_TEST_TMP/bad-$1"
  expect_rc 2 "$1"
  expect_err "$3" "$1"
  expect_no_dir "$SQ_TEST_TMP/bad-$1" "$1"
}
MAT='[material]
youngs_modulus = 1.2e11
poisson_ratio = 0.211
density = 7200'
bad radii "[disc]
inner_radius = 0.2
outer_radius = 0.133
thickness = 0.012
$MAT" "radii.ini:2: inner_radius = 0.2 m in [disc] must be less than outer_radius = 0.133 m"
bad thickness "[disc]
inner_radius = 0.045
outer_radius = 0.133
thickness = 0
$MAT" "thickness.ini:4: thickness = 0 in [disc] is out of range; accepted: (0, inf) m"
bad nu "[disc]
inner_radius = 0.045
outer_radius = 0.133
thickness = 0.012
[material]
youngs_modulus = 1.2e11
poisson_ratio = 0.5
density = 7200" "nu.ini:7: poisson_ratio = 0.5 in [material] is out of range; accepted: [0, 0.5)"
bad key "[disc]
inner_radius = 0.045
outer_radius = 0.133
thikness = 0.012
$MAT" "key.ini:4: unknown key 'thikness' in [disc] (did you mean 'thickness'?)"
bad section "[disc]
inner_radius = 0.045
outer_radius = 0.133
thickness = 0.012
[rotor]
speed = 1
$MAT" "section.ini:5: unknown section [rotor]"
bad number "[disc]
inner_radius = 0.045
outer_radius = twelve
thickness = 0.012
$MAT" "number.ini:3: outer_radius = 'twelve' in [disc] is not a number"
bad edge "[disc]
inner_radius = 0.045
outer_radius = 0.133
thickness = 0.012
inner_edge = welded
$MAT" "edge.ini:5: inner_edge = 'welded' in [disc] is not accepted; accepted: clamped | simply_supported | free"
# every problem of a file in one run
cfg=$(config many.ini "[disc]
inner_radius = -1
outer_radius = 0.133
thickness = 0
$MAT")
run modes "$cfg"
expect_rc 2 "several problems"
expect_err "many.ini:2: inner_radius" "first problem"
expect_err "many.ini:4: thickness" "second problem"

run modes "$ROTOR" --set disc.thickness=-1
expect_rc 2 "--set validated"
expect_err "--set disc.thickness: thickness = -1 in [disc] is out of range" "--set message"
run modes "$ROTOR" --count 0
expect_rc 2 "--count 0"
run modes "$ROTOR" --bogus
expect_rc 2 "unknown option"
run modes "$SQ_TEST_TMP/nonexistent.ini"
expect_rc 2 "missing file"
expect_err "cannot open" "missing file message"

FIT_CONFIG=$ROTOR
badfit() {  # badfit NAME CSV-TEXT EXPECTED
  local csv="$SQ_TEST_TMP/$1.csv"
  printf '%s\n' "$2" > "$csv"
  run fit "$FIT_CONFIG" --measured "$csv" --out "$SQ_TEST_TMP/badfit-$1"
  expect_rc 2 "$1"
  expect_err "$3" "$1"
  expect_no_dir "$SQ_TEST_TMP/badfit-$1" "$1"
}
badfit column "freq
963" "column.csv:1: missing column 'frequency_hz'"
badfit negative "frequency_hz
963
-1184" "negative.csv:3: frequency_hz = -1184 is not accepted; accepted: (0, inf) Hz"
badfit label "frequency_hz,nodal_diameters,nodal_circles
963,0,-1" "label.csv:2: nodal_diameters and nodal_circles must be integers >= 0"
# a free-free plate has no elastic (1, 0) mode: that is its rigid tilt
FIT_CONFIG=$(config freefree.ini "$(sed 's/inner_edge = clamped/inner_edge = free/' "$ROTOR")")
badfit rigid "frequency_hz,nodal_diameters,nodal_circles
963,1,0" "rigid.csv:2: the model has no mode with nodal_diameters = 1 and nodal_circles = 0"
# [modes] and [fit] in the config (one file serves modes and fit): fmax_hz alone is every mode up
# to it, --count overrides; [fit] parameter is the fitted one unless --parameter says otherwise
OPTS=$(config options.ini "$(cat "$ROTOR")
[modes]
fmax_hz = 2000
[fit]
parameter = youngs_modulus")
run modes "$OPTS" --json
expect_rc 0 "modes with [modes] and [fit]"
[ "$(json_get 'len(d["modes"])')" = "4" ] || fail "[modes] fmax_hz = 2000: four modes"
run modes "$OPTS" --json --count 2
[ "$(json_get 'len(d["modes"])')" = "2" ] || fail "--count overrides [modes]"
run fit "$OPTS" --measured "$EX/thesis-measured.csv" --json
expect_rc 0 "fit with [modes] and [fit]"
[ "$(json_get 'd["parameter"]')" = "youngs_modulus" ] || fail "[fit] parameter"
run fit "$OPTS" --measured "$EX/thesis-measured.csv" --json --parameter thickness
[ "$(json_get 'd["parameter"]')" = "thickness" ] || fail "--parameter overrides [fit]"

finish
