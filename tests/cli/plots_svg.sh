# plots_svg.sh: --svg gives every plot an SVG copy beside its PNG, in every command that
# plots (one mechanism, the plot module's), each a well-formed SVG document; without --svg
# there is no SVG.  The PNGs start with the PNG signature.
. "$(dirname "$0")/lib.bash"
export SQUEAL_CACHE_DIR="$SQ_TEST_TMP/cache"
O="$SQ_TEST_TMP/out"
SMALL_FE=(--set mesh.radial_elements=2 --set mesh.circumferential_elements=16 --set mesh.thickness_elements=1 --count 3)
jobs=(
  "modes|$EX/thesis-rotor.ini"
  "modes|$EX/thesis-rotor-fe.ini|--method|fe|${SMALL_FE[*]}"
  "simulate|$EX/dyn-belt.ini"
  "sweep|$EX/dyn-shin.ini|--vary|friction pad_disc.beta=0:0.2:3|--vary|damper cp.damping=0.05:0.15:3"
  "cea|$EX/cea-2dof.ini"
  "frf|$EX/ema-hammer.ini"
)
k=0
for j in "${jobs[@]}"; do
  IFS='|' read -r -a a <<< "$j"
  k=$((k + 1))
  extra=()
  for ((i = 2; i < ${#a[@]}; i++)); do
    if [ "${a[i]}" = "${SMALL_FE[*]}" ]; then extra+=("${SMALL_FE[@]}"); else extra+=("${a[i]}"); fi
  done
  run "${a[0]}" "${a[1]}" "${extra[@]}" --out "$O/$k" --svg --quiet
  expect_rc 0 "${a[0]} --svg"
  n=0
  for png in "$O/$k"/*.png; do
    [ -e "$png" ] || continue
    n=$((n + 1))
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$png is a PNG"
    svg="${png%.png}.svg"
    python3 -c "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg')" "$svg" 2>/dev/null \
      || fail "${a[0]}: $svg is a well-formed SVG copy of $png"
  done
  [ "$n" -gt 0 ] || fail "${a[0]}: plots written"
  run "${a[0]}" "${a[1]}" "${extra[@]}" --out "$O/plain$k" --quiet
  ls "$O/plain$k"/*.svg >/dev/null 2>&1 && fail "${a[0]} without --svg wrote SVG"
done
finish
