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

// Random-amplitude synthesis (Tucker, Challenor & Carter 1984): over an ensemble of seeds the
// mean of a²/2 in every bin is the target S Δf, a² is exponential (coefficient of variation 1,
// where the deterministic synthesis has 0).
// Tolerances, fixed before the test was first run: with N = 4000 seeds a bin's mean of an
// exponential variable has a relative standard error 1/sqrt(N) = 1.6 %, so 5/sqrt(N) = 7.9 % per
// bin (5 σ); the mean m0 sums ~100 such bins, so 1 % (about 6 σ for this peaked spectrum); the
// coefficient of variation of a² within [0.9, 1.1] (its own standard error is about 2 % at N = 4000).
TEST(WaveSpectrum, RandomAmplitudeEnsembleMatchesTheTargetSpectrum) {
  const Real hm0 = 0.05, tp = 1.25;
  const int seeds = 4000;
  const auto target = jonswap_components(hm0, tp, 3.3, 100, 0.5, 3.0, 1);
  std::vector<Real> sum(target.size(), 0.0), sum_sq(target.size(), 0.0);
  Real m0_mean = 0.0, hm0_sq = 0.0, hm0_sum = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const auto r = jonswap_components(hm0, tp, 3.3, 100, 0.5, 3.0, static_cast<std::uint64_t>(s) + 1,
                                      WaveSynthesis::RandomAmplitude);
    ASSERT_EQ(r.size(), target.size());
    Real m0 = 0.0;
    for (std::size_t n = 0; n < r.size(); ++n) {
      const Real e = r[n].amplitude * r[n].amplitude / (target[n].amplitude * target[n].amplitude);
      sum[n] += e;
      sum_sq[n] += e * e;
      m0 += 0.5 * r[n].amplitude * r[n].amplitude;
      EXPECT_EQ(r[n].frequency, target[n].frequency);
    }
    m0_mean += m0 / seeds;
    hm0_sum += 4.0 * std::sqrt(m0);
    hm0_sq += 16.0 * m0;
  }
  const Real tol = 5.0 / std::sqrt(static_cast<Real>(seeds));
  for (std::size_t n = 0; n < target.size(); ++n) {
    const Real mean = sum[n] / seeds;
    EXPECT_NEAR(mean, 1.0, tol) << "bin " << n << " at " << target[n].frequency << " Hz";
    const Real cv = std::sqrt(std::max(0.0, sum_sq[n] / seeds - mean * mean)) / mean;
    EXPECT_GT(cv, 0.9) << "bin " << n;
    EXPECT_LT(cv, 1.1) << "bin " << n;
  }
  EXPECT_NEAR(4.0 * std::sqrt(m0_mean), hm0, 0.005 * hm0);  // m0 within 1 %: Hm0 within 0.5 %
  // Each record has its own Hm0 (the point of the option): it varies from seed to seed.
  const Real hm0_mean = hm0_sum / seeds;
  EXPECT_GT(std::sqrt(hm0_sq / seeds - hm0_mean * hm0_mean), 0.02 * hm0);
}

TEST(WaveSpectrum, RandomAmplitudeIsSeeded) {
  const auto det = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 7);
  const auto a = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 7, WaveSynthesis::RandomAmplitude);
  const auto b = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 7, WaveSynthesis::RandomAmplitude);
  const auto c = jonswap_components(0.05, 1.25, 3.3, 100, 0.5, 3.0, 8, WaveSynthesis::RandomAmplitude);
  ASSERT_EQ(a.size(), det.size());
  int differ = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    EXPECT_EQ(a[n].amplitude, b[n].amplitude);  // same seed, same sea, bit for bit
    EXPECT_EQ(a[n].phase, b[n].phase);
    differ += a[n].amplitude != c[n].amplitude;
  }
  EXPECT_EQ(differ, static_cast<int>(a.size()));
  // The phases come from the same draws as the deterministic synthesis's (the amplitude draws
  // interleave, so only the first component's phase is the same draw).
  EXPECT_EQ(a[0].phase, det[0].phase);
  EXPECT_NE(a[0].amplitude, det[0].amplitude);
}
