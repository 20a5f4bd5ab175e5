# fe_outputs.sh: "squeal modes --method fe" outputs: the JSON list (sorted, both of each
# double pair, families and labels), modes.csv with units, the PNG contours and a .vtu that
# parses as XML with one point field per mode.  References: a free-free disc's six
# rigid-body modes and its first elastic pair (2, 0) (Leissa, NASA SP-160, sec. 2.1); a
# clamped-free annulus's lowest modes (0,0), (1,0) x 2, (2,0) x 2 (REFERENCES.md ordering).
. "$(dirname "$0")/lib.bash"
SMALL=(--set mesh.radial_elements=3 --set mesh.circumferential_elements=24 --set mesh.thickness_elements=1)
O="$SQ_TEST_TMP/out"

run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --count 8 --json --out "$O" \
    --vtk "$SQ_TEST_TMP/rotor.vtu"
expect_rc 0 "fe --json --out --vtk"
[ "$(json_get "[(m['nodal_diameters'], m['nodal_circles']) for m in d['modes'][:5]]")" = \
  "[(0, 0), (1, 0), (1, 0), (2, 0), (2, 0)]" ] || fail "(n, s) of the lowest five"
[ "$(json_get "set(m['family'] for m in d['modes'][:7])")" = "{'out_of_plane'}" ] || fail "bending first"
[ "$(json_get "[m['frequency_hz'] for m in d['modes']] == sorted(m['frequency_hz'] for m in d['modes']) and len(d['modes']) == 8")" = "True" ] || fail "sorted, 8 modes"
[ "$(json_get "abs(d['modes'][1]['frequency_hz'] / d['modes'][2]['frequency_hz'] - 1) < 1e-9")" = "True" ] || fail "double pair listed twice"
[ "$(json_get "len(d['rigid_body_modes'])")" = "0" ] || fail "clamped: no rigid modes"
head -5 "$O/modes.csv" | grep -q '^mode,frequency_hz,family,nodal_diameters,nodal_circles,residual$' || fail "CSV header"
[ "$(grep -vc '^#' "$O/modes.csv")" = "9" ] || fail "8 CSV rows"
for f in mode_shapes.png mode_01.png mode_02.png; do [ -s "$O/$f" ] || fail "$f written"; done
python3 - "$SQ_TEST_TMP/rotor.vtu" "$(json_get "d['nodes']")" <<'PY' || fail "vtu parses with one field per mode"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
piece = root.find('UnstructuredGrid/Piece')
assert int(piece.get('NumberOfPoints')) == int(sys.argv[2])
fields = [a.get('Name') for a in piece.find('PointData') if a.get('Name').startswith('mode_')]
assert len(fields) == 8, fields
types = set(piece.find('Cells')[2].text.split())
assert types == {'25'}, types
PY

# --count with --fmax: the lowest N of the modes up to fmax, the same numbers as --count
# alone (the analytic method's convention); here (0,0), (1,0) x 2, (2,0) x 2 lie below 1700 Hz
# and (3,0) above it
n8=$(json_get "[m['frequency_hz'] for m in d['modes']]")
run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --count 8 --fmax 1700 --json
expect_rc 0 "fe --count --fmax"
[ "$(json_get "[m['frequency_hz'] for m in d['modes']] == $n8[:5]")" = "True" ] \
    || fail "--count 8 --fmax 1700: the five modes below 1700 Hz of --count 8"
run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --count 3 --fmax 1700 --json
[ "$(json_get "len(d['modes']) == 3 and all(abs(m['frequency_hz'] / f - 1) < 1e-9 for m, f in zip(d['modes'], $n8))")" = "True" ] \
    || fail "--count 3 --fmax 1700: the lowest three (another ARPACK run: equal to 1e-9)"

run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --count 3 --json \
    --set disc.inner_edge=free
expect_rc 0 "free-free"
[ "$(json_get "len(d['rigid_body_modes']), [m['nodal_diameters'] for m in d['modes'][:2]]")" = "6 [2, 2]" ] \
    || fail "six rigid modes apart, then (2, 0) x 2"

run modes "$EX/hat-rotor-fe.ini" --method fe --set mesh.radial_elements=2 \
    --set mesh.circumferential_elements=12 --set mesh.thickness_elements=1 --count 4 --json
expect_rc 0 "hat rotor"
[ "$(json_get "d['geometry'], len(d['modes'])")" = "hat 4" ] || fail "hat JSON"

run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --fmax 2000 --json
expect_rc 0 "--fmax"
[ "$(json_get "len(d['modes']), max(m['frequency_hz'] for m in d['modes']) <= 2000")" = "7 True" ] \
    || fail "all 7 modes below 2 kHz: (0,0), (1,0)x2, (2,0)x2, (3,0)x2"
finish
