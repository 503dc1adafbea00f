#!/usr/bin/env python3
"""Damping study of issue 26: standing-wave amplitude decay against Lamb's 2 nu k^2 and regular-wave
height loss per wavelength, from run folders of `overtop run` (probes/*.csv).

  scripts/damping_study.py standing RUN_DIR...   one line per run: decay rate, ratio to 2 nu k^2
  scripts/damping_study.py regular RUN_DIR...    one line per run: H at g1, g3, g4; loss per wavelength
  scripts/damping_study.py grilli RUN_DIR...     one line per run: gauge maxima g1..g9 against Grilli's records
  scripts/damping_study.py jonswap RUN_DIR...    one line per run: Hm0 and Tp at g2 (the validation test's window)

grilli and jonswap repeat the measurements of tests/validation/grilli_shoaling_validation_test.cpp and
waves_validation_test.cpp (same windows, same estimators) on a run folder made from the command line.

Reads only the run folders given; prints a Markdown table row per run."""
import cmath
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
    return abs(harmonic_z(t, eta, T, t0, t1))


def harmonic_z(t, eta, T, t0, t1):
    """The complex amplitude Z = a - i b of that fit (tests/support/wave_measures.h's harmonic)."""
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
    return complex(x[1], -x[2])


def wavelength_from_phase_lag(za, zb, dx, expected):
    """k dx = arg(Z_a / Z_b), the branch nearest the expected one (wave_measures.h)."""
    e = 2 * math.pi * dx / expected
    phase = cmath.phase(za / zb)
    while phase < e - math.pi:
        phase += 2 * math.pi
    while phase > e + math.pi:
        phase -= 2 * math.pi
    return 2 * math.pi * dx / phase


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
    hs, zs = {}, {}
    for g, x in (("g1", 0.25), ("g3", 0.55), ("g4", 0.85)):
        t, e = read(run / "probes" / f"{g}.csv")
        zs[g] = harmonic_z(t, e, T, t0, t1)
        hs[g] = 2 * abs(zs[g])
    loss_per_L = (1 - hs["g4"] / hs["g1"]) / ((0.85 - 0.25) / Lw)
    # The validation test's wavelength checks, g1-g3 and g1-g4.
    wl = {f: wavelength_from_phase_lag(zs["g1"], zs[f], dx, Lw) for f, dx in (("g3", 0.3), ("g4", 0.6))}
    return hs, loss_per_L, Lw, wl


def grilli_digitised():
    """tests/data's digitised Grilli et al. (1994) gauges, t sqrt(g/h0) and eta/h0 (leading cells empty)."""
    path = Path(__file__).resolve().parent.parent / "tests" / "data" / "solitary_grilli1994_H0.2_gauges1-9_digitised_ptha.csv"
    names = ["g1", "g3", "g5", "g7", "g9"]
    out = {n: ([], []) for n in names}
    with open(path) as f:
        next(f)
        for line in f:
            cells = line.strip().split(",")
            for n, c in zip(names, cells[1:]):
                if c:
                    out[n][0].append(float(cells[0]))
                    out[n][1].append(float(c))
    return out


def peak(t, eta, t0=-1e9, t1=1e9):
    best = (0.0, -1e9)
    for ti, e in zip(t, eta):
        if t0 <= ti <= t1 and math.isfinite(e) and e > best[1]:
            best = (ti, e)
    return best


def grilli(run):
    """The validation test's reading: times aligned on g1's peak, each model maximum within +-1 of the
    data's peak time (t sqrt(g/h0)); returns {gauge: (eta model, eta data, t model, t data)}."""
    h0 = 0.44
    scale = math.sqrt(G / h0)
    data = grilli_digitised()

    def model(g, shift, t0, t1):
        t, e = read(run / "probes" / f"{g}.csv")
        return peak([x * scale + shift for x in t], [y / h0 for y in e], t0, t1)

    d1 = peak(*data["g1"])
    shift = d1[0] - model("g1", 0.0, -1e9, 1e9)[0]
    out = {}
    for g in ("g1", "g3", "g5", "g7", "g9"):
        d = peak(*data[g])
        m = model(g, shift, d[0] - 1.0, d[0] + 1.0)
        out[g] = (m[1], d[1], m[0], d[0])
    return out


def spectrum(t, eta, t0, length, samples, f_max):
    """solver/wave_spectrum.cpp's estimate_spectrum: linear resampling, one-sided DFT up to f_max."""
    y, k = [], 0
    dt = length / samples
    for s in range(samples):
        ts = t0 + s * dt
        while k + 2 < len(t) and t[k + 1] < ts:
            k += 1
        w = min(max((ts - t[k]) / (t[k + 1] - t[k]), 0.0), 1.0)
        y.append(eta[k] + w * (eta[k + 1] - eta[k]))
    mean = sum(y) / samples
    m_max = min(samples // 2 - 1, int(math.floor(f_max * length)))
    m0, best, tp = 0.0, -1.0, 0.0
    for m in range(1, m_max + 1):
        re = sum((y[s] - mean) * math.cos(2 * math.pi * m * s / samples) for s in range(samples))
        im = -sum((y[s] - mean) * math.sin(2 * math.pi * m * s / samples) for s in range(samples))
        amp2 = 4.0 * (re * re + im * im) / (samples * samples)
        m0 += 0.5 * amp2
        if amp2 > best:
            best, tp = amp2, length / m
    return 4.0 * math.sqrt(m0), tp


def jonswap(run):
    tp = 0.6
    t, e = read(run / "probes" / "g2.csv")
    return spectrum(t, e, 2.0 * tp + 3.0, 10.0 * tp, 1024, 3.0 / tp)


def main():
    kind, runs = sys.argv[1], [Path(a) for a in sys.argv[2:]]
    for run in runs:
        if not (run / "summary.json").is_file():
            continue  # unfinished or not a run folder
        if kind == "standing":
            a0, a1, t1, gamma, ratio, dT = standing(run)
            print(f"| {run.name} | {a0:.5f} | {a1:.5f} at {t1:.2f} s | {gamma:.4f} | {ratio:.0f} | {100 * dT:+.2f} % |")
        elif kind == "grilli":
            r = grilli(run)
            print(f"| {run.name} | " + " | ".join(f"{r[g][0]:.3f} ({100 * (r[g][0] / r[g][1] - 1):+.1f} %, t {r[g][2] - r[g][3]:+.2f})"
                                                  for g in ("g1", "g3", "g5", "g7", "g9")) + " |")
        elif kind == "jonswap":
            hm0, tp = jonswap(run)
            print(f"| {run.name} | {hm0:.5f} ({100 * (hm0 / 0.01 - 1):+.1f} %) | {tp:.3f} s ({100 * (tp / 0.6 - 1):+.1f} %) |")
        else:
            hs, loss, Lw, wl = regular(run)
            print(f"| {run.name} | " + " | ".join(f"{hs[g]:.5f} ({100 * (hs[g] / 0.01 - 1):+.1f} %)" for g in ("g1", "g3", "g4"))
                  + f" | {100 * loss:.2f} % | " + ", ".join(f"{wl[f]:.4f} m ({100 * (wl[f] / Lw - 1):+.1f} %)" for f in ("g3", "g4"))
                  + " |")


if __name__ == "__main__":
    main()
