// Overtopping statistics over whole periods of a made-up cumulative gate series, and the
// steady window's arithmetic.
#include "coastal/overtopping_rate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coastal/linear_wave_theory.h"

namespace overtop::coastal {
namespace {

TEST(OvertoppingRate, VolumePerWaveOverWholePeriods) {
  // V(t) = 0 up to t = 2 s, then 0.003 m3/m per period T = 1.5 s, sampled every 0.04 s.
  std::vector<double> t, v;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(0.04 * i);
    v.push_back(std::max(0.0, t.back() - 2.0) * 0.003 / 1.5);
  }
  const OvertoppingRate r = overtopping_rate(t, v, 1.5, 3.0, 11.0);
  EXPECT_EQ(r.waves, 5);  // (11 - 3)/1.5 = 5.33: five whole periods
  EXPECT_DOUBLE_EQ(r.window_start, 3.0);
  EXPECT_NEAR(r.window_end, 10.5, 1e-12);
  EXPECT_NEAR(r.volume_per_wave, 0.003, 1e-12);
  EXPECT_NEAR(r.mean_discharge, 0.002, 1e-12);
  // A window past the end of the series is cut at its last sample (12 s): (12 - 3)/1.5 = 6.
  EXPECT_EQ(overtopping_rate(t, v, 1.5, 3.0, 100.0).waves, 6);
  // Shorter than a period: no waves, no rate.
  const OvertoppingRate none = overtopping_rate(t, v, 1.5, 3.0, 4.0);
  EXPECT_EQ(none.waves, 0);
  EXPECT_EQ(none.volume_per_wave, 0.0);
}

TEST(SteadyWindow, IsRampPlusTravelPlusTwoPeriodsInWholePeriods) {
  // d = 0.3 m, T = 1.5 s: kd = 0.627, Cg from linear theory; 6 m to the toe.
  const double g = 9.81, T = 1.5, d = 0.3;
  const double k = wave_number(2.0 * std::numbers::pi / T, d, g);
  const double cg = 0.5 * (1.0 + 2.0 * k * d / std::sinh(2.0 * k * d)) * (2.0 * std::numbers::pi / T) / k;
  const SteadyWindow w = steady_window(3.0, 6.0, T, d, 30.0, g);
  EXPECT_NEAR(w.travel_time, 6.0 / cg, 1e-12);
  EXPECT_NEAR(w.start, 3.0 + 6.0 / cg + 2.0 * T, 1e-12);
  const double periods = (w.end - w.start) / T;
  EXPECT_NEAR(periods, std::round(periods), 1e-9);  // whole periods
  EXPECT_LE(w.end, 30.0);
  EXPECT_GT(w.end + T, 30.0);  // the last whole period before the end
}

}  // namespace
}  // namespace overtop::coastal
