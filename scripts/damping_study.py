#!/usr/bin/env python3
"""Damping study of issue 26: standing-wave amplitude decay against Lamb's 2 nu k^2 and regular-wave
height loss per wavelength, from run folders of `overtop run` (probes/*.csv).

  scripts/damping_study.py standing RUN_DIR...   one line per run: decay rate, ratio to 2 nu k^2
  scripts/damping_study.py regular RUN_DIR...    one line per run: H at g1, g3, g4; loss per wavelength

Reads only the run folders given; prints a Markdown table row per run."""
import csv
import math
import sys
from pathlib import Path

G = 9.81


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["t [s]"]) for r in rows], [float(r["eta [m]"]) for r in rows]


def dispersion_k(T, d):
    w = 2 * math.pi / T
    k = w * w / G
    for _ in range(100):
        k = w * w / (G * math.tanh(k * d))
    return k


def harmonic(t, eta, T, t0, t1):
    """Least-squares m + a cos wt + b sin wt over [t0, t1]; returns the amplitude sqrt(a^2+b^2)."""
    w = 2 * math.pi / T
    A = [[0.0] * 3 for _ in range(3)]
    r = [0.0] * 3
    for ti, e in zip(t, eta):
        if t0 <= ti <= t1:
            f = (1.0, math.cos(w * ti), math.sin(w * ti))
            for p in range(3):
                r[p] += f[p] * e
                for q in range(3):
                    A[p][q] += f[p] * f[q]
    # Gaussian elimination, 3x3
    M = [A[i][:] + [r[i]] for i in range(3)]
    for c in range(3):
        piv = max(range(c, 3), key=lambda i: abs(M[i][c]))
        M[c], M[piv] = M[piv], M[c]
        for i in range(3):
            if i != c:
                fct = M[i][c] / M[c][c]
                for j in range(4):
                    M[i][j] -= fct * M[c][j]
    x = [M[i][3] / M[i][i] for i in range(3)]
    return math.hypot(x[1], x[2])


def standing(run):
    """First sloshing mode of the 0.5 m tank, depth from the preset: (eta_l - eta_r)/2; the
    amplitude of each half period's extremum, fitted by log a = log a0 - gamma t."""
    tl, el = read(run / "probes" / "left_gauge.csv")
    tr, er = read(run / "probes" / "right_gauge.csv")
    eta = [0.5 * (a - b) for a, b in zip(el, er)]
    L, d, nu = 0.5, 0.25, 1e-6
    k = math.pi / L
    T = 2 * math.pi / math.sqrt(G * k * math.tanh(k * d))
    peaks = []
    n = int(tl[-1] / (0.5 * T))
    # From the first half period on: t = 0 reads the lattice's quantised initial surface, and the
    # first swing carries the start-up transient (the first extremum is 6 % above it at d/dr0 = 10).
    for m in range(1, n + 1):
        tc = m * 0.5 * T
        window = [(abs(e), t) for t, e in zip(tl, eta) if abs(t - tc) <= 0.25 * T]
        if window:
            a, t = max(window)
            peaks.append((t, a))
    xs = [p[0] for p in peaks]
    ys = [math.log(p[1]) for p in peaks]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    gamma = -slope
    lamb = 2 * nu * k * k
    crossings = [tl[i - 1] + (tl[i] - tl[i - 1]) * eta[i - 1] / (eta[i - 1] - eta[i])
                 for i in range(1, len(tl)) if (eta[i - 1] > 0) != (eta[i] > 0)]
    period = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    return peaks[0][1], peaks[-1][1], peaks[-1][0], gamma, gamma / lamb, period / T - 1


def regular(run):
    T, H, d = 0.55, 0.01, 0.1
    k = dispersion_k(T, d)
    Lw = 2 * math.pi / k
    w = 2 * math.pi / T
    cg = 0.5 * w / k * (1 + 2 * k * d / math.sinh(2 * k * d))
    t0 = T + 0.85 / cg + 0.25 * T
    t1 = t0 + 2 * T
    hs = {}
    for g, x in (("g1", 0.25), ("g3", 0.55), ("g4", 0.85)):
        t, e = read(run / "probes" / f"{g}.csv")
        hs[g] = 2 * harmonic(t, e, T, t0, t1)
    loss_per_L = (1 - hs["g4"] / hs["g1"]) / ((0.85 - 0.25) / Lw)
    return hs, loss_per_L, Lw


def main():
    kind, runs = sys.argv[1], [Path(a) for a in sys.argv[2:]]
    for run in runs:
        if not (run / "summary.json").is_file():
            continue  # unfinished or not a run folder
        if kind == "standing":
            a0, a1, t1, gamma, ratio, dT = standing(run)
            print(f"| {run.name} | {a0:.5f} | {a1:.5f} at {t1:.2f} s | {gamma:.4f} | {ratio:.0f} | {100 * dT:+.2f} % |")
        else:
            hs, loss, Lw = regular(run)
            print(f"| {run.name} | " + " | ".join(f"{hs[g]:.5f} ({100 * (hs[g] / 0.01 - 1):+.1f} %)" for g in ("g1", "g3", "g4"))
                  + f" | {100 * loss:.2f} % |")


if __name__ == "__main__":
    main()
