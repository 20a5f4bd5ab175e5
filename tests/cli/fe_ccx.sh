# fe_ccx.sh: "squeal modes --method fe --export-inp": the exported deck, solved by CalculiX
# (an independent FE code, C3D20 with 27-point integration as squeal), gives squeal's
# frequencies to 1e-6 (ccx prints 7 digits).  Skipped when ccx is not installed.
. "$(dirname "$0")/lib.bash"
command -v ccx > /dev/null || { echo "SKIP: ccx not installed"; exit 77; }
SMALL=(--set mesh.radial_elements=2 --set mesh.circumferential_elements=16 --set mesh.thickness_elements=1)

run modes "$EX/thesis-rotor-fe.ini" --method fe "${SMALL[@]}" --count 16 --json \
    --export-inp "$SQ_TEST_TMP/rotor.inp"
expect_rc 0 "fe --export-inp --json"
[ -s "$SQ_TEST_TMP/rotor.inp" ] || fail "deck written"
grep -q '^\*ELEMENT, TYPE=C3D20' "$SQ_TEST_TMP/rotor.inp" || fail "C3D20 elements in the deck"
(cd "$SQ_TEST_TMP" && OMP_NUM_THREADS=1 ccx -i rotor > ccx.log 2>&1) || fail "ccx ran"
ccx_f=$(awk '/E I G E N V A L U E   O U T P U T/{on=1} /P A R T I C I P/{on=0} on && NF==5 && $1+0>0 {print $4}' "$SQ_TEST_TMP/rotor.dat" | tr '\n' ' ')
[ "$(json_get "len('$ccx_f'.split()) == len(d['modes']) == 16 and max(abs(m['frequency_hz'] / float(c) - 1) for m, c in zip(d['modes'], '$ccx_f'.split())) < 1e-6")" = "True" ] \
    || fail "squeal = CalculiX to 1e-6: ccx $ccx_f"
[ "$(json_get "d['method'], d['element'], d['dofs'] > 0")" = "fe C3D20 True" ] || fail "JSON header"
[ "$(json_get "all(x['residual'] < 1e-8 for x in d['modes'])")" = "True" ] || fail "residuals"
finish
