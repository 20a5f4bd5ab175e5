#!/bin/bash
# ema_beam.sh: squeal ema on the real free-free beam FRFs (ladisk/pyuff, UFF 58): six modes
# below 1 kHz in the Euler-Bernoulli free-free ratios 1 : 2.757 : 5.404 : 8.933 : 13.344 :
# 18.638 (Blevins table 8-1; 1 % for a real beam); --json carries shapes; outputs written;
# correlate pairs the modes with themselves by MAC (MAC 1, deviation 0).
set -u
UFF="$SQ_SHARED_DIR/data/pyuff-beam/pyuff_meas_points_frf58.uff"
[ -f "$UFF" ] || { echo "SKIP: $UFF absent"; exit 77; }
T="$SQ_TEST_TMP"; rm -rf "$T"; mkdir -p "$T"
"$SQUEAL" ema "$UFF" --fmin 1 --json > "$T/ema.json" || { echo "FAIL: ema exit $?"; exit 1; }
"$SQUEAL" ema "$UFF" --fmin 1 --out "$T/out" --quiet || { echo "FAIL: ema --out"; exit 1; }
for f in modes.csv shapes.csv poles.csv stabilisation.png synthesis.png shapes.uff; do
  [ -s "$T/out/$f" ] || { echo "FAIL: $f not written"; exit 1; }
done
freqs=$(grep '"frequency_hz"' "$T/ema.json" | sed 's/.*: *//; s/,//')
echo "$freqs" | awk 'BEGIN { split("1 2.757 5.404 8.933 13.344 18.638", r, " "); bad = 0 }
  { f[NR] = $1 }
  END { if (NR != 6) { print "FAIL: " NR " modes, want 6"; exit 1 }
        for (i = 1; i <= 6; i++) { q = f[i] / f[1]; e = (q - r[i]) / r[i]; if (e < 0) e = -e
          printf "mode %d %.3f Hz ratio %.3f (%.3f)\n", i, f[i], q, r[i]; if (e > 0.01) bad = 1 }
        exit bad }' || { echo "FAIL: ratios"; exit 1; }
grep -q '"shape"' "$T/ema.json" || { echo "FAIL: no shapes in JSON"; exit 1; }
"$SQUEAL" correlate "$T/ema.json" "$T/ema.json" --json > "$T/corr.json" || { echo "FAIL: correlate"; exit 1; }
grep -q "\"pairing\":[[:space:]]*\"mac\"" "$T/corr.json" || { echo "FAIL: not paired by MAC"; cat "$T/corr.json"; exit 1; }
n1=$(grep -c "\"mac\":[[:space:]]*1," "$T/corr.json")
[ "$n1" -ge 6 ] || { echo "FAIL: self-MAC not 1 ($n1)"; cat "$T/corr.json"; exit 1; }
exit 0
