// Mansard & Funke separation on synthetic records: a known incident and reflected regular wave,
// and a JONSWAP sea with 30 % reflection.
#include <gtest/gtest.h>

#include <cmath>

#include "coastal/linear_wave_theory.h"
#include "coastal/reflection_analysis.h"
#include "solver/wave_spectrum.h"

using namespace overtop::solver;
using namespace overtop::coastal;

namespace {

constexpr Real kG = 9.81, kDepth = 0.5;

std::vector<GaugeRecord> records(const std::vector<WaveComponent>& comps, Real kr, Real duration) {
  std::vector<GaugeRecord> gauges(3);
  const Real xs[3] = {3.0, 3.2, 3.55};
  for (int p = 0; p < 3; ++p) {
    gauges[p].x = xs[p];
    for (Real t = 0.0; t <= duration; t += 0.02) {
      Real eta = 0.0;
      for (const auto& c : comps) {
        const Real w = 2 * kPi * c.frequency, k = wave_number(w, kDepth, kG);
        eta += c.amplitude * std::cos(w * t - k * xs[p] + c.phase);
        eta += kr * c.amplitude * std::cos(w * t + k * xs[p] + c.phase + 0.7);
      }
      gauges[p].t.push_back(t);
      gauges[p].eta.push_back(eta);
    }
  }
  return gauges;
}

}  // namespace

TEST(WaveReflection, RegularWaveIncidentAndReflectedHeights) {
  const auto gauges = records({{0.5, 0.03, 0.0}}, 0.4, 30.0);
  const ReflectionReport r = separate_incident_reflected(gauges, kDepth, kG, 2.0, 26.0, 0.25, 1.5);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.incident_height, 0.06, 1e-4);
  EXPECT_NEAR(r.reflected_height, 0.024, 1e-4);
  EXPECT_NEAR(r.reflection_coefficient, 0.4, 1e-3);
  EXPECT_NEAR(r.peak_period, 2.0, 1e-9);
}

TEST(WaveReflection, IrregularSea) {
  const auto comps = jonswap_components(0.04, 1.5, 3.3, 25, 0.5, 3.0, 3);
  const Real repeat = 1.0 / (comps[1].frequency - comps[0].frequency);
  const auto gauges = records(comps, 0.3, repeat + 2.0);
  const ReflectionReport r =
      separate_incident_reflected(gauges, kDepth, kG, 1.0, 1.0 + repeat, 0.5 / 1.5, 3.0 / 1.5);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.incident_hm0, 0.04, 0.02 * 0.04);
  EXPECT_NEAR(r.reflection_coefficient, 0.3, 0.02);
}

// The incident spectrum's periods (issue 25's toe conditions) against the same moments of the
// synthesised components: a record one repeat period long puts every component on its own bin,
// so T_m-1,0 and T_m02 agree to the 2 % the separation's Hm0 does above (tolerance set before the
// run: the same bound as that test's), the smoothed peak Tp is the target Tp within one bin
// (deterministic amplitudes, so the record's peak is the spectrum's), and the bins' densities
// add up to the incident m0.
TEST(WaveReflection, IncidentSpectrumPeriods) {
  const Real tp = 1.5;
  const auto comps = jonswap_components(0.04, tp, 3.3, 50, 0.5, 3.0, 3);
  const Real df = comps[1].frequency - comps[0].frequency;
  const Real repeat = 1.0 / df;
  const auto gauges = records(comps, 0.3, repeat + 2.0);
  const ReflectionReport r =
      separate_incident_reflected(gauges, kDepth, kG, 1.0, 1.0 + repeat, 0.5 / tp, 3.0 / tp);
  ASSERT_TRUE(r.ok);
  Real m0 = 0.0, m_1 = 0.0, m2 = 0.0;
  for (const auto& c : comps) {
    const Real s = 0.5 * c.amplitude * c.amplitude;
    m0 += s;
    m_1 += s / c.frequency;
    m2 += s * c.frequency * c.frequency;
  }
  EXPECT_NEAR(r.incident_tm10, m_1 / m0, 0.02 * m_1 / m0);
  EXPECT_NEAR(r.incident_tm02, std::sqrt(m0 / m2), 0.02 * std::sqrt(m0 / m2));
  EXPECT_NEAR(1.0 / r.incident_tp, 1.0 / tp, 1.01 * df);
  ASSERT_FALSE(r.bins.empty());
  Real sum = 0.0;
  for (const SeparatedBin& b : r.bins) sum += b.incident * df;
  EXPECT_NEAR(4.0 * std::sqrt(sum), r.incident_hm0, 1e-9);
}
