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
