// JONSWAP synthesis: the components reproduce the target Hm0 exactly, peak at fp, repeat after
// 1/Δf, and the spectral estimate of a synthesised record returns Hm0 and Tp.
#include "solver/wave_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace overtop::solver;

TEST(WaveSpectrum, JonswapShapePeaksAtFp) {
  const Real fp = 0.8;
  Real best = 0.0, f_best = 0.0;
  for (Real f = 0.3; f < 3.0; f += 1e-4) {
    const Real s = jonswap_shape(f, fp, 3.3);
    if (s > best) best = s, f_best = f;
  }
  EXPECT_NEAR(f_best, fp, 2e-3);
  // γ multiplies the peak: S(fp; γ) / S(fp; 1) = γ.
  EXPECT_NEAR(jonswap_shape(fp, fp, 3.3) / jonswap_shape(fp, fp, 1.0), 3.3, 1e-12);
}

TEST(WaveSpectrum, ComponentsGiveHm0AndSeededPhases) {
  const auto a = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 7);
  const auto b = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 7);
  const auto c = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 8);
  ASSERT_GT(a.size(), 50u);
  Real m0 = 0.0;
  for (const auto& w : a) m0 += 0.5 * w.amplitude * w.amplitude;
  EXPECT_NEAR(4.0 * std::sqrt(m0), 0.05, 1e-12);
  EXPECT_EQ(a[3].phase, b[3].phase);
  EXPECT_NE(a[3].phase, c[3].phase);
  // Frequencies are multiples of Δf = fp / 40 (100 components over 2.5 fp).
  EXPECT_NEAR(a[1].frequency - a[0].frequency, 0.8 / 40.0, 1e-12);
}

TEST(WaveSpectrum, EstimateOfASynthesisedRecord) {
  const Real hm0 = 0.03, tp = 1.0;
  const auto comps = jonswap_components(hm0, tp, 3.3, 25, 0.5, 3.0, 1);
  const Real repeat = 1.0 / (comps[1].frequency - comps[0].frequency);
  std::vector<Real> t, eta;
  for (Real s = 0.0; s < 2.0 * repeat; s += 0.01) {
    Real e = 0.0;
    for (const auto& c : comps) e += c.amplitude * std::cos(2 * kPi * c.frequency * s + c.phase);
    t.push_back(s);
    eta.push_back(e);
  }
  const SpectralEstimate est = estimate_spectrum(t, eta, 1.0, repeat, 1000, 5.0);
  EXPECT_NEAR(est.hm0, hm0, 0.01 * hm0);
  EXPECT_NEAR(est.tp, tp, 1e-9);
}
