# fe_bad_input.sh: "squeal modes --method fe" refuses bad meshes and hat geometries with
# exit 2, a message naming file, key and accepted range, and no output written.
. "$(dirname "$0")/lib.bash"
O="$SQ_TEST_TMP/out"
V="$SQ_TEST_TMP/x.vtu"
bad() { # KEY_TEXT WHAT ARGS...
  local want=$1 what=$2
  shift 2
  run modes "$@" --method fe --out "$O" --vtk "$V"
  expect_rc 2 "$what"
  expect_err "$want" "$what"
  expect_no_dir "$O" "$what"
  expect_no_dir "$V" "$what"
}
bad "radial_elements" "zero radial elements" "$EX/thesis-rotor-fe.ini" --set mesh.radial_elements=0
bad "circumferential_elements" "negative count" "$EX/thesis-rotor-fe.ini" --set mesh.circumferential_elements=-8
bad "thickness_elements" "zero thickness elements" "$EX/thesis-rotor-fe.ini" --set mesh.thickness_elements=0
bad "order" "order 3" "$EX/thesis-rotor-fe.ini" --set mesh.order=3
BAD=$(sed 's/^order = 2/order = 3/' "$EX/thesis-rotor-fe.ini" > "$SQ_TEST_TMP/bad.ini"; echo "$SQ_TEST_TMP/bad.ini")
bad "bad.ini:" "message names the file and line" "$BAD"
bad "inner_radius" "solid disc" "$EX/thesis-rotor-fe.ini" --set disc.inner_radius=0
bad "simply_supported" "no solid-element simple support" "$EX/thesis-rotor-fe.ini" --set disc.inner_edge=simply_supported
bad "wall_thickness" "hat wall through the bore" "$EX/hat-rotor-fe.ini" --set hat.wall_thickness=0.07
bad "height" "flange below the ring" "$EX/hat-rotor-fe.ini" --set hat.height=0.004
bad "bolt_circle_radius" "bolts off the flange" "$EX/hat-rotor-fe.ini" --set hat.bolt_circle_radius=0.2
bad "clamp" "unknown clamp" "$EX/hat-rotor-fe.ini" --set hat.clamp=glued
bad "DOFs" "more modes than DOFs" "$EX/thesis-rotor-fe.ini" --set mesh.radial_elements=1 \
    --set mesh.circumferential_elements=3 --set mesh.thickness_elements=1 --set mesh.order=1 --count 500
finish
