# fd_modes.sh: "squeal modes --method fd": the thesis rotor's first modes on a fine grid against
# the exact Kirchhoff plate (REFERENCES.md: 951.3, 960.7, 1175.6, 1865.3 Hz), and refusals.
. "$(dirname "$0")/lib.bash"
CFG="$EX/fd-hammer.ini"

run modes "$CFG" --method fd --json --count 4 --set grid.radial_nodes=41 --set grid.circumferential_nodes=128
expect_rc 0 "modes --method fd --json"
[ "$(json_get 'd["method"]')" = "fd" ] || fail "method fd in JSON"
[ "$(json_get '[(m["nodal_diameters"], m["nodal_circles"]) for m in d["modes"]]')" = "[(0, 0), (1, 0), (2, 0), (3, 0)]" ] || fail "(n, s) labels"
[ "$(json_get 'all(abs(m["frequency_hz"] / r - 1) < 0.01 for m, r in zip(d["modes"], [951.3, 960.7, 1175.6, 1865.3]))')" = "True" ] || fail "within 1% of the exact frequencies"
[ "$(json_get '[m["multiplicity"] for m in d["modes"]]')" = "[1, 2, 2, 2]" ] || fail "multiplicities"

run modes "$CFG" --method fd
expect_rc 0 "modes --method fd table"
expect_out "Finite-difference modes (polar grid 21 x 64" "table title names the grid"

SOLID=$(config solid.ini "$(sed 's/^inner_radius = 0.045 .*/inner_radius = 0/' "$CFG")")
run modes "$SOLID" --method fd
expect_rc 2 "solid disc refused"
expect_err "annulus" "says why"

run modes "$CFG" --method fd --set grid.radial_nodes=3
expect_rc 2 "radial_nodes below 5"
expect_err "radial_nodes" "names the key"
finish
