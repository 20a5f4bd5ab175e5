#!/usr/bin/env bash
# fe_vs_calculix.sh: squeal's FE modal solver against CalculiX (ccx) on the identical mesh:
# the thesis rotor (examples/thesis-rotor-fe.ini) with 20-node hexahedra at about 10k, 50k
# and 200k DOF, 20 modes.  squeal exports the deck, then both are timed in the same run with
# /usr/bin/time -v (wall time, peak memory) and the largest frequency difference is printed.
# Usage: [REPEAT=N] bench/fe_vs_calculix.sh [BUILD_DIR] [SIZES...]
#   (sizes: 10k 50k 200k; default all).  REPEAT=N (default 1) runs each solver N times,
#   alternating, and keeps each one's fastest run (on a shared machine the best of a few
#   is the least disturbed).
# Run by hand, never in CI.  Both use $OMP_NUM_THREADS threads (default: all cores).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
shift || true
SIZES=("$@")
[ ${#SIZES[@]} -gt 0 ] || SIZES=(10k 50k 200k)
SQUEAL=$BUILD/squeal
INI=$ROOT/examples/thesis-rotor-fe.ini
command -v ccx > /dev/null || { echo "ccx not installed" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time (GNU time) not installed" >&2; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mesh() { # size -> radial circumferential thickness
  case $1 in
    10k) echo "6 48 2" ;;
    50k) echo "16 96 2" ;;
    200k) echo "24 192 3" ;;
    *) echo "unknown size $1" >&2; exit 2 ;;
  esac
}
field() { awk -F': ' -v k="$1" '$1 ~ k {print $2}' "$2"; }
secs() { # h:mm:ss or m:ss.ss -> seconds
  awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }' <<< "$1"
}
# CPU seconds (user + system) are printed too: on a shared machine they move less than wall.
printf '%-6s %8s %10s %10s %9s %9s %9s %9s %7s %10s\n' size dofs squeal_s ccx_s squeal_cpu ccx_cpu \
    squeal_MB ccx_MB speedup max_rel_df
for size in "${SIZES[@]}"; do
  read -r nr nt nz <<< "$(mesh "$size")"
  SET=(--set "mesh.radial_elements=$nr" --set "mesh.circumferential_elements=$nt"
       --set "mesh.thickness_elements=$nz" --set mesh.order=2)
  "$SQUEAL" modes "$INI" --method fe "${SET[@]}" --count 1 --quiet --export-inp "$TMP/deck.inp"
  sed -i 's/^1$/20/' "$TMP/deck.inp" # the *FREQUENCY step's mode count
  echo "# $size: load average $(cut -d' ' -f1-3 /proc/loadavg) at $(date '+%F %T')"
  best_sq='' best_ccx=''
  for ((rep = 0; rep < ${REPEAT:-1}; rep++)); do
    /usr/bin/time -v -o "$TMP/sq.try" "$SQUEAL" modes "$INI" --method fe "${SET[@]}" --count 20 \
        --json > "$TMP/sq.json"
    (cd "$TMP" && /usr/bin/time -v -o ccx.try ccx -i deck > ccx.log 2>&1)
    t=$(secs "$(field 'Elapsed' "$TMP/sq.try")")
    if [ -z "$best_sq" ] || awk -v a="$t" -v b="$best_sq" 'BEGIN { exit !(a < b) }'; then
      best_sq=$t; cp "$TMP/sq.try" "$TMP/sq.time"
    fi
    t=$(secs "$(field 'Elapsed' "$TMP/ccx.try")")
    if [ -z "$best_ccx" ] || awk -v a="$t" -v b="$best_ccx" 'BEGIN { exit !(a < b) }'; then
      best_ccx=$t; cp "$TMP/ccx.try" "$TMP/ccx.time"
    fi
  done
  awk '/E I G E N V A L U E   O U T P U T/{on=1} /P A R T I C I P/{on=0} on && NF==5 && $1+0>0 {print $4}' \
      "$TMP/deck.dat" > "$TMP/ccx.f"
  python3 - "$TMP/sq.json" "$TMP/ccx.f" "$size" \
      "$(secs "$(field 'Elapsed' "$TMP/sq.time")")" "$(secs "$(field 'Elapsed' "$TMP/ccx.time")")" \
      "$(field 'Maximum resident' "$TMP/sq.time")" "$(field 'Maximum resident' "$TMP/ccx.time")" \
      "$(field 'User time' "$TMP/sq.time")" "$(field 'System time' "$TMP/sq.time")" \
      "$(field 'User time' "$TMP/ccx.time")" "$(field 'System time' "$TMP/ccx.time")" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
f = [float(x) for x in open(sys.argv[2]).read().split()]
m = [x['frequency_hz'] for x in d['modes']]
df = max(abs(a / b - 1) for a, b in zip(m, f)) if len(f) == len(m) else float('nan')
ts, tc, ms, mc = float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6]) / 1024, int(sys.argv[7]) / 1024
cs, cc = float(sys.argv[8]) + float(sys.argv[9]), float(sys.argv[10]) + float(sys.argv[11])
print(f"{sys.argv[3]:<6} {d['dofs']:8d} {ts:10.2f} {tc:10.2f} {cs:9.2f} {cc:9.2f} {ms:9.0f} {mc:9.0f} {tc / ts:7.2f} {df:10.2e}")
print(f"       first modes (Hz): squeal {' '.join(f'{x:.1f}' for x in m[:4])}; ccx {' '.join(f'{x:.1f}' for x in f[:4])}")
PY
done
