#!/usr/bin/env python3
"""ema-hammer-gen.py: writes examples/ema-hammer.csv, a simulated impact-hammer test of a
known 3-DOF system, by exact modal superposition (no time stepping).

    python3 examples/ema-hammer-gen.py examples/ema-hammer.csv
    python3 examples/ema-hammer-gen.py --modes    (the closed-form modes as JSON)

The system: three 1 kg masses in a line between two walls, joined by four springs
k = 2.5e6 N/m, each with a damper c = beta k in parallel (beta = 4e-5 s, stiffness-
proportional damping).  With M = m I and K = k tridiag(-1, 2, -1) (Meirovitch, "Fundamentals
of Vibrations", sec. 7.x, the fixed-fixed chain; Rayleigh damping keeps the modes real):

    omega_r = 2 sqrt(k/m) sin(r pi / 8),   r = 1, 2, 3
    zeta_r  = beta omega_r / 2
    phi_jr  = sin(j r pi / 4) / sqrt(2)    (mass-normalised, j = mass 1..3)

    f_r    = 192.6016, 355.8813, 464.9813 Hz
    zeta_r = 0.0242030, 0.0447214, 0.0584313

The hammer strikes mass 1 with sin^4 pulses of 3 ms (their spectrum falls as 1/f^5, so
sampling at 2048 Hz aliases less than 1e-3 of the force at the highest mode: the role of a
real front end's anti-aliasing filter); accelerometers on masses 1, 2, 3.  Five impacts
0.5 s apart (80, 100, 120, 90, 110 N); the fourth has a second contact 6 ms later at 40 %
of its peak (a double hit, which `squeal frf` must reject).  Gaussian noise of 1e-4 of each
channel's largest value is added (a seeded generator built on random.random(), whose
sequence Python guarantees across versions; Box-Muller for the normal deviates).

Reference accelerance for the estimated FRFs (Ewins, "Modal Testing", 2nd ed., 2.6):
    A_j1(omega) = -omega^2 sum_r phi_jr phi_1r / (omega_r^2 - omega^2 + 2 i zeta_r omega_r omega)

The response: each mode's coordinate q obeys q'' + 2 zeta w q' + w^2 q = phi_1r f(t).  With
poles lambda, conj(lambda) and f = sum_k a_k exp(i k b tau) on [0, TP] (b = 2 pi / TP,
sin^4 x = (3 - 4 cos 2x + cos 4x) / 8), the convolution J = int_0^min(t,TP)
exp(lambda (t - tau)) f(tau) dtau is closed form, q = 2 Re(J / (2 i w_d)),
q' = 2 Re(lambda J / (2 i w_d)) and q'' = phi_1r f - 2 zeta w q' - w^2 q exactly.
"""
import cmath
import math
import random
import sys

K = 2.5e6          # N/m
M = 1.0            # kg
BETA = 4e-5        # s
FS = 2048.0        # Hz
TP = 3e-3          # s, pulse length
DURATION = 2.7     # s
HITS = [(0.1, 80.0), (0.6, 100.0), (1.1, 120.0), (1.6, 90.0), (2.1, 110.0)]
DOUBLE = (3, 0.006, 0.4)  # impact index, delay s, relative amplitude
NOISE = 1e-4       # of each channel's largest |value|
SEED = 20240501

N = 3


def modes():
    """(omega, zeta, phi[j]) of each mode, closed form."""
    out = []
    for r in range(1, N + 1):
        w = 2.0 * math.sqrt(K / M) * math.sin(r * math.pi / (2 * (N + 1)))
        phi = [math.sin(j * r * math.pi / (N + 1)) * math.sqrt(2.0 / (N + 1)) / math.sqrt(M)
               for j in range(1, N + 1)]
        out.append((w, BETA * w / 2.0, phi))
    return out


# sin^4(pi tau / TP) = sum_k A[k] exp(i k b tau), k = -2..2
A = {0: 3.0 / 8.0, 1: -0.25, -1: -0.25, 2: 1.0 / 16.0, -2: 1.0 / 16.0}
B = 2.0 * math.pi / TP


def pulse(t):
    return math.sin(math.pi * t / TP) ** 4 if 0.0 <= t <= TP else 0.0


def mode_response(t, w, z, g):
    """(q, q', q'') of q'' + 2 z w q' + w^2 q = g sin^4 pulse starting at t = 0."""
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    wd = w * math.sqrt(1.0 - z * z)
    lam = complex(-z * w, wd)
    u = min(t, TP)
    j = 0j
    for k, a in A.items():
        s = 1j * k * B - lam
        j += a * (cmath.exp(s * u) - 1.0) / s
    j *= g * cmath.exp(lam * t)
    q = 2.0 * (j / (2j * wd)).real
    qd = 2.0 * (lam * j / (2j * wd)).real
    qdd = g * pulse(t) - 2.0 * z * w * qd - w * w * q
    return q, qd, qdd


def contacts():
    """(start time, amplitude) of every pulse, the double hit included."""
    c = list(HITS)
    i, delay, rel = DOUBLE
    c.append((HITS[i][0] + delay, rel * HITS[i][1]))
    return c


def normal(rng):
    u1 = 1.0 - rng.random()
    u2 = rng.random()
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


def main(path):
    ms = modes()
    n = int(round(DURATION * FS))
    force = [0.0] * n
    acc = [[0.0] * n for _ in range(N)]
    for t0, amp in contacts():
        i0 = max(0, int(math.floor(t0 * FS)))
        for i in range(i0, n):
            t = i / FS - t0
            force[i] += amp * pulse(t)
            for w, z, phi in ms:
                # Only the modal acceleration is needed; the sum is over the modes.
                qdd = mode_response(t, w, z, amp * phi[0])[2]
                for j in range(N):
                    acc[j][i] += phi[j] * qdd
    rng = random.Random(SEED)
    for ch in [force] + acc:
        s = NOISE * max(abs(v) for v in ch)
        for i in range(n):
            ch[i] += s * normal(rng)
    out = open(path, "w") if path != "-" else sys.stdout
    out.write("# ema-hammer.csv: simulated hammer test of a 3-DOF chain (examples/ema-hammer-gen.py)\n")
    out.write("# k = 2.5e6 N/m, m = 1 kg, c = 4e-5 k; hammer on mass 1; "
              "f = 192.6016, 355.8813, 464.9813 Hz; zeta = 0.0242030, 0.0447214, 0.0584313\n")
    out.write("time_s,force_n,a1_m_s2,a2_m_s2,a3_m_s2\n")
    for i in range(n):
        out.write("%.9f,%.6e,%.6e,%.6e,%.6e\n" % (i / FS, force[i], acc[0][i], acc[1][i], acc[2][i]))
    if out is not sys.stdout:
        out.close()


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    if len(sys.argv) == 2 and sys.argv[1] == "--modes":
        # The closed-form modes in the JSON form `squeal correlate` reads.
        import json
        ms = [{"frequency_hz": w / (2 * math.pi), "damping_ratio": z,
               "shape": {"nodes": [1, 2, 3], "directions": [3, 3, 3], "real": phi,
                         "imag": [0.0] * N}} for w, z, phi in modes()]
        print(json.dumps({"method": "closed_form", "modes": ms}, indent=1))
        sys.exit(0)
    main(sys.argv[1] if len(sys.argv) > 1 else "-")
