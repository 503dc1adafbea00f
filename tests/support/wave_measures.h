#pragma once
// Wave-gauge record measurements shared by the physics (CI-sized) and validation wave tests, on a
// gauge's series ("t [s]", "eta [m]") however it was obtained (in memory, or a run folder's CSV).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "tests/support/table.h"

namespace overtop::test {

// Complex amplitude Z of the frequency 1/period in η(t) over [t0, t1], from the least-squares fit
// η ≈ m + Re{Z e^{iωt}} to the record's own samples: exact for a sinusoid whatever the window and
// the sampling (a Fourier sum over a window that is not a whole number of samples long is off by
// about one sample interval over the window, 1 % here), and SPH gauge noise averages out where a
// crest-to-trough reading would pick its extremes. |Z| is the amplitude, H = 2|Z|.
inline std::complex<double> harmonic(const Table& g, double period, double t0, double t1) {
  const auto& t = g["t [s]"];
  const auto& eta = g["eta [m]"];
  const double w = 2.0 * M_PI / period;
  // Normal equations of the 3-parameter fit (m, a, b) in η ≈ m + a cos ωt + b sin ωt.
  double A[3][3] = {}, r[3] = {};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const double f[3] = {1.0, std::cos(w * t[i]), std::sin(w * t[i])};
    for (int p = 0; p < 3; ++p) {
      r[p] += f[p] * eta[i];
      for (int q = 0; q < 3; ++q) A[p][q] += f[p] * f[q];
    }
  }
  auto det3 = [](double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double D = det3(A);
  if (!(std::abs(D) > 0.0)) return {NAN, NAN};
  double x[3];
  for (int k = 0; k < 3; ++k) {  // Cramer's rule
    double M[3][3];
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) M[p][q] = q == k ? r[p] : A[p][q];
    x[k] = det3(M) / D;
  }
  return {x[1], -x[2]};  // a cos ωt + b sin ωt = Re{(a − i b) e^{iωt}}
}

// Wavelength from the phase lag of the harmonic between gauges dx apart (upstream a, downstream
// b): k dx = arg(Z_a / Z_b) modulo 2π, the branch taken nearest the expected k dx.
inline double wavelength_from_phase_lag(std::complex<double> a, std::complex<double> b, double dx,
                                        double expected_wavelength) {
  const double expected = 2.0 * M_PI * dx / expected_wavelength;
  double phase = std::arg(a / b);
  while (phase < expected - M_PI) phase += 2.0 * M_PI;
  while (phase > expected + M_PI) phase -= 2.0 * M_PI;
  return 2.0 * M_PI * dx / phase;
}

// A solitary wave's passage at a gauge. Height: the highest sample. Arrival: the centroid in time
// of the part of the record above half that height, which for a symmetric pulse is the crest's
// time and, using a few dozen samples, does not jump with the gauge noise the way the single
// highest sample does. `whole` says the record starts and ends below half the height, so the
// centroid is not cut short by the end of the run.
struct Crest {
  double t = 0.0, eta = -1.0;
  bool whole = false;
};

inline Crest crest(const Table& g) {
  const auto& t = g["t [s]"];
  const auto& eta = g["eta [m]"];
  Crest c;
  for (double e : eta) c.eta = std::max(c.eta, e);
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (eta[i] > 0.5 * c.eta) {
      sum += t[i] * eta[i];
      weight += eta[i];
    }
  c.t = sum / weight;
  c.whole = !eta.empty() && eta.front() < 0.5 * c.eta && eta.back() < 0.5 * c.eta;
  return c;
}

// The wavemaker issue's solitary-wave checks on solitary_flat.json (depth 0.1 m, gauges 0.5 and
// 1.5 m from the paddle; tolerances fixed before any result): crest amplitude loss between 5 and
// 15 depths at most 5 %, and the crest's celerity over that stretch within 3 % of sqrt(g (d + H)),
// H the mean measured crest height there.
inline void expect_solitary_kept(const Crest& a5, const Crest& a15, const char* label) {
  constexpr double kDepth = 0.1, kG = 9.81;
  ASSERT_TRUE(a5.whole && a15.whole) << "the crest's top half must pass both gauges within the run";
  EXPECT_GT(a5.eta, 0.5 * 0.02);  // a wave did arrive
  const double loss = 1.0 - a15.eta / a5.eta;
  std::printf("%s: amplitude loss 5 d -> 15 d %.2f %%\n", label, 100.0 * loss);
  EXPECT_LE(loss, 0.05);
  const double c = (1.5 - 0.5) / (a15.t - a5.t);
  const double H = 0.5 * (a5.eta + a15.eta);
  const double c_theory = std::sqrt(kG * (kDepth + H));
  std::printf("%s: celerity %.4f m/s, sqrt(g (d + H)) %.4f m/s (%+.1f %%)\n", label, c, c_theory,
              100.0 * (c / c_theory - 1.0));
  EXPECT_NEAR(c, c_theory, 0.03 * c_theory);
}

}  // namespace overtop::test
