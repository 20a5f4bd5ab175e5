#!/bin/bash
# ema_frf.sh: the whole test loop on examples/ema-hammer.ini: `squeal frf` on the simulated
# hammer test of a known system, then `squeal ema` on its frf.uff, against the closed form.
#
# The system (examples/ema-hammer-gen.py): three 1 kg masses between two walls, four springs
# k = 2.5e6 N/m, dampers c = 4e-5 s * k; hammer on mass 1, accelerometers on masses 1-3.
# Closed form (fixed-fixed chain, Meirovitch; stiffness-proportional damping):
#   f_r    = sqrt(k/m) sin(r pi / 8) / pi = 192.6016, 355.8813, 464.9813 Hz
#   zeta_r = beta omega_r / 2             = 0.024203, 0.044721, 0.058431
#   phi_jr = sin(j r pi / 4)              (shapes [0.71 1 0.71], [1 0 -1], [0.71 -1 0.71])
#   A_j1(w) = -w^2 sum_r phi_jr phi_1r / (w_r^2 - w^2 + 2 i zeta_r w_r w) / 2  (accelerance)
# Tolerances: the data carry noise of 1e-4 of each channel's peak and alias < 1e-3 of the
# force at the highest mode, so H1 within 0.5 % rms; LSCF frequencies within 0.01 %, damping
# within 0.5 %, shapes MAC > 0.999 (measured: 1e-3, 9e-6, 6e-5).  The single-mode methods
# are biased by the neighbouring modes (half-power bandwidths 9-54 Hz, modes 110-160 Hz
# apart): peak and circle-fit frequencies within 0.5 %, circle-fit damping within 5 %.
# The shipped CSV must equal what its generator writes.
source "$SQ_SOURCE_DIR/tests/cli/lib.bash"
T=$SQ_TEST_TMP
GEN="$EX/ema-hammer-gen.py"

# 1. The shipped data are what the documented generator writes (format precision %.6e).
python3 "$GEN" "$T/regen.csv" || fail "generator failed"
python3 "$GEN" --modes > "$T/closed.json" || fail "generator --modes failed"
python3 - "$EX/ema-hammer.csv" "$T/regen.csv" <<'EOF' || fail "shipped CSV differs from the generator's output"
import sys
rows = [[l.split(",") for l in open(p) if l[0].isdigit()] for p in sys.argv[1:3]]
a, b = rows
assert len(a) == len(b) and len(a) > 5000, (len(a), len(b))
for c in range(5):
    big = max(abs(float(r[c])) for r in a)
    d = max(abs(float(x[c]) - float(y[c])) for x, y in zip(a, b))
    assert d <= 1e-6 * big, (c, d, big)
EOF

# 2. squeal frf: five impacts found, the fourth (a double hit) rejected, four averaged.
run frf "$EX/ema-hammer.ini" --out "$T/frf" --json
expect_rc 0 "frf"
expect_err "rejected: double hit" "frf warns of the double hit"
got=$(json_get "' '.join('%d%d' % (i['used'], i['double_hit']) for i in d['impacts'])")
[ "$got" = "10 10 10 01 10" ] || fail "impacts used/double_hit: $got, want 10 10 10 01 10"
got=$(json_get "all(abs(i['time_s'] - t) < 0.002 for i, t in zip(d['impacts'], (0.1, 0.6, 1.1, 1.6, 2.1)))")
[ "$got" = "True" ] || fail "impact times are not 0.1, 0.6, ... 2.1 s"
for f in frf.uff frf.csv impacts.csv frf_magnitude.png frf_phase.png frf_coherence.png; do
  [ -s "$T/frf/$f" ] || fail "frf --out: $f not written"
done
# H1 against the closed-form accelerance, 100..700 Hz; coherence at the resonances.
python3 - "$T/frf/frf.csv" "$T/closed.json" <<'EOF' || fail "H1 is not the closed-form accelerance"
import cmath, csv, json, math, sys
modes = json.load(open(sys.argv[2]))["modes"]
rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
hdr, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
col = {h: i for i, h in enumerate(hdr)}
def acc(j, f):
    w = 2 * math.pi * f
    h = 0
    for m in modes:
        wr, z, phi = 2 * math.pi * m["frequency_hz"], m["damping_ratio"], m["shape"]["real"]
        h += phi[j] * phi[0] / (wr * wr - w * w + 2j * z * wr * w)
    return -w * w * h
for j in range(3):
    name = "a%d_m_s2" % (j + 1)
    e = r = 0
    for row in data:
        f = row[0]
        if 100 <= f <= 700:
            h = complex(row[col[name + "_per_n_re"]], row[col[name + "_per_n_im"]])
            want = acc(j, f)
            e += abs(h - want) ** 2
            r += abs(want) ** 2
    err = math.sqrt(e / r)
    print("H1 %s: rms error %.2e against the closed form" % (name, err))
    assert err < 5e-3, err
    for m in modes:
        k = min(range(len(data)), key=lambda i: abs(data[i][0] - m["frequency_hz"]))
        if abs(m["shape"]["real"][j]) > 0.1:  # not at a node of the mode
            assert data[k][col[name + "_coherence"]] > 0.999, (name, m["frequency_hz"])
EOF

# 3. squeal ema on the FRFs: three modes, closed-form frequencies, damping and shapes, by
# LSCF/LSFD and by the single-mode methods (tolerances per method, see the top).
for m in lscf peak circle; do
  run ema "$T/frf/frf.uff" --method $m --json
  expect_rc 0 "ema --method $m"
  printf '%s' "$out" > "$T/$m.json"
  python3 - "$T/$m.json" "$T/closed.json" $m <<'EOF' || fail "ema --method $m: not the closed-form modes"
import json, sys
got = json.load(open(sys.argv[1]))["modes"]
ref = json.load(open(sys.argv[2]))["modes"]
method = sys.argv[3]
tol_f, tol_z = {"lscf": (1e-4, 5e-3), "peak": (5e-3, None), "circle": (5e-3, 0.05)}[method]
assert len(got) == 3, "%d modes, want 3" % len(got)
for g, r in zip(got, ref):
    ef = abs(g["frequency_hz"] / r["frequency_hz"] - 1)
    ez = abs(g["damping_ratio"] / r["damping_ratio"] - 1)
    line = "%s: %.4f Hz (%.4f) df %.1e  zeta %.6f (%.6f) dz %.1e" % (
        method, g["frequency_hz"], r["frequency_hz"], ef, g["damping_ratio"], r["damping_ratio"], ez)
    assert ef < tol_f and (tol_z is None or ez < tol_z), line
    if method == "lscf":
        a = [complex(x, y) for x, y in zip(g["shape"]["real"], g["shape"]["imag"])]
        b = r["shape"]["real"]
        mac = abs(sum(x.conjugate() * y for x, y in zip(a, b))) ** 2 / (
            sum(abs(x) ** 2 for x in a) * sum(y * y for y in b))
        line += "  MAC %.6f  MPC %.5f" % (mac, g["mpc"])
        assert mac > 0.999 and g["mpc"] > 0.99, line
    print(line)
EOF
done
cp "$T/lscf.json" "$T/ema.json"

# 4. --out: the UFF 55 shapes, read with an independent fixed-column parser, equal the JSON.
run ema "$T/frf/frf.uff" --out "$T/ema" --quiet
expect_rc 0 "ema --out"
for f in modes.csv shapes.csv poles.csv stabilisation.png synthesis.png shapes.uff; do
  [ -s "$T/ema/$f" ] || fail "ema --out: $f not written"
done
python3 - "$T/ema/shapes.uff" "$T/ema.json" <<'EOF' || fail "shapes.uff differs from the JSON shapes"
import cmath, json, math, sys
lines = open(sys.argv[1]).read().split("\n")
modes = json.load(open(sys.argv[2]))["modes"]
def fields(s, w):
    return [float(s[i:i + w]) for i in range(0, len(s.rstrip()), w)]
shapes, i = [], 0
while i < len(lines):
    if lines[i].strip() == "55" and lines[i - 1].strip() == "-1":
        r6 = [int(x) for x in fields(lines[i + 6], 10)]
        assert r6[1] == 3 and r6[4] == 5 and r6[5] == 3, r6  # complex eigen, complex, 3 values
        r8 = fields(lines[i + 8], 13)
        lam = complex(r8[0], r8[1])
        k, vals = i + 9, {}
        while lines[k].strip() != "-1":
            node = int(lines[k])
            v = fields(lines[k + 1], 13)
            vals[node] = [complex(v[2 * c], v[2 * c + 1]) for c in range(3)]
            k += 2
        shapes.append((lam, vals))
        i = k
    i += 1
assert len(shapes) == len(modes) == 3, (len(shapes), len(modes))
for (lam, vals), m in zip(shapes, modes):
    assert abs(abs(lam) / (2 * math.pi) / m["frequency_hz"] - 1) < 1e-5
    assert abs(-lam.real / abs(lam) / m["damping_ratio"] - 1) < 1e-4
    for n, re, im in zip(m["shape"]["nodes"], m["shape"]["real"], m["shape"]["imag"]):
        z = vals[n][2]  # direction 3 = +Z
        assert abs(z - complex(re, im)) < 1e-5, (n, z, re, im)
        assert vals[n][0] == 0 and vals[n][1] == 0
EOF

# 5. correlate: the identified modes against the closed form pair by MAC, one to one.
run correlate "$T/closed.json" "$T/ema.json" --json
expect_rc 0 "correlate"
got=$(json_get "' '.join('%d:%.4f:%s' % (p['analysis_mode'], p['mac'], p['doubt'] or '-') for p in d['analyses'][0]['pairs'])")
python3 -c "
import sys
ps = [p.split(':') for p in '$got'.split()]
assert [int(p[0]) for p in ps] == [1, 2, 3] and all(float(p[1]) > 0.999 and p[2] == '-' for p in ps), ps
" || fail "correlate against the closed form: $got"
finish
