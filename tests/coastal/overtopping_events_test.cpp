// Individual overtopping events from a cumulative gate series and their statistics
// (coastal/overtopping_events.h), on hand-made series whose answers are known.
#include "coastal/overtopping_events.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace overtop::coastal {
namespace {

// A series sampled every 0.04 s: each (start, duration, volume) a smooth rise of V.
struct Rise {
  double start, duration, volume;
};
void series(const std::vector<Rise>& rises, double end, std::vector<double>& t, std::vector<double>& v,
            double noise = 0.0) {
  t.clear();
  v.clear();
  for (int i = 0; i * 0.04 <= end + 1e-12; ++i) {
    const double s = i * 0.04;
    double total = 0.0;
    for (const Rise& r : rises) {
      const double x = std::clamp((s - r.start) / r.duration, 0.0, 1.0);
      total += r.volume * 0.5 * (1.0 - std::cos(M_PI * x));
    }
    t.push_back(s);
    v.push_back(total + noise * ((i % 2) ? 1.0 : -1.0));
  }
}

// Tolerances, set before the results were seen: the event volumes are differences of the
// series at samples where it is flat, so they agree to rounding (1e-12 relative) without noise,
// and to twice the noise amplitude with it.
TEST(OvertoppingEvents, SeparateRisesAreSeparateEventsWithTheirVolumes) {
  std::vector<double> t, v;
  series({{1.0, 0.3, 2e-3}, {2.5, 0.4, 5e-4}, {4.0, 0.2, 1e-3}}, 6.0, t, v);
  const auto events = overtopping_events(t, v, 0.5, 6.0, 1e-5, 0.3);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_NEAR(events[0].volume, 2e-3, 1e-12 * 2e-3);
  EXPECT_NEAR(events[1].volume, 5e-4, 1e-12 * 5e-4);
  EXPECT_NEAR(events[2].volume, 1e-3, 1e-12 * 1e-3);
  EXPECT_NEAR(events[0].start, 1.0, 0.041);
  EXPECT_GT(events[0].end, 1.3);
  EXPECT_LT(events[0].end, 1.7);

  // Waves 0.1 s apart with no pause are one event; a window that starts after a rise leaves it out.
  series({{1.0, 0.3, 1e-3}, {1.3, 0.3, 1e-3}}, 3.0, t, v);
  EXPECT_EQ(overtopping_events(t, v, 0.0, 3.0, 1e-5, 0.3).size(), 1u);
  EXPECT_TRUE(overtopping_events(t, v, 2.0, 3.0, 1e-5, 0.3).empty());
}

TEST(OvertoppingEvents, NoiseBelowTheThresholdIsNoEventAndBackflowIsNotCounted) {
  std::vector<double> t, v;
  series({{1.0, 0.3, 2e-3}}, 3.0, t, v, 2e-6);  // a particle or so jittering about the gate
  const auto events = overtopping_events(t, v, 0.0, 3.0, 1e-5, 0.3);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].volume, 2e-3, 4e-6);
  // Water flowing back after the rise lowers the event's net volume.
  series({{1.0, 0.3, 2e-3}, {1.4, 0.1, -5e-4}}, 3.0, t, v);
  const auto back = overtopping_events(t, v, 0.0, 3.0, 1e-5, 0.3);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].volume, 1.5e-3, 1e-12);
  // An event still rising at the window's end is closed there.
  series({{2.8, 0.4, 1e-3}}, 3.0, t, v);
  const auto cut = overtopping_events(t, v, 0.0, 3.0, 1e-5, 0.3);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NEAR(cut[0].end, 3.0, 0.041);
}

TEST(OvertoppingEvents, ASlowFlowWhoseSamplesEachAddLittleIsOneEvent) {
  // 1e-3 m³/m over 2 s: about 2e-5 per 0.04 s sample, below the restart step min_volume/4 = 2.5e-5.
  std::vector<double> t, v;
  series({{1.0, 2.0, 1e-3}}, 5.0, t, v);
  const auto events = overtopping_events(t, v, 0.0, 5.0, 1e-4, 0.2);
  ASSERT_EQ(events.size(), 1u);
  // The tail after the event closes is less than one restart step (min_volume/4).
  EXPECT_NEAR(events[0].volume, 1e-3, 2.5e-5);
}

// A toe record η = a cos(2π t / T) (zero-down-crossings at t = T/4 + kT) and a gate that takes
// each wave's water in three spurts 0.3 T apart, starting `lag` after the wave's crossing: what a
// coarse run shows as a tongue of a few particles at a time. Waves listed in `dry` send nothing.
struct SpurtySea {
  std::vector<double> toe_t, toe_eta, gate_t, gate_v;
};
SpurtySea spurty_sea(double period, double end, double lag, double volume, const std::vector<int>& dry = {}) {
  SpurtySea s;
  std::vector<Rise> rises;
  for (int k = 0; period * (0.25 + k) + lag < end; ++k) {
    if (std::find(dry.begin(), dry.end(), k) != dry.end()) continue;
    for (int spurt = 0; spurt < 3; ++spurt)
      rises.push_back({period * (0.25 + k) + lag + 0.3 * period * spurt, 0.04 * period, volume / 3.0});
  }
  series(rises, end, s.gate_t, s.gate_v);
  s.toe_t = s.gate_t;
  for (double t : s.toe_t) s.toe_eta.push_back(0.05 * std::cos(2.0 * M_PI * t / period));
  return s;
}

TEST(OvertoppingEvents, ZeroDownCrossingsOfACosine) {
  std::vector<double> t, eta;
  for (int i = 0; i < 1000; ++i) {  // five whole periods, so the sample mean is the mean
    t.push_back(i * 0.01);
    eta.push_back(0.3 + 0.05 * std::cos(2.0 * M_PI * t.back() / 2.0));  // the mean is removed
  }
  const std::vector<double> c = zero_down_crossings(t, eta, 0.0, 9.99);
  ASSERT_EQ(c.size(), 5u);
  // Linear interpolation of a cosine sampled 200 times a period: within 1e-4 s of the exact crossing.
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_NEAR(c[k], 0.5 + 2.0 * k, 1e-4);
  EXPECT_TRUE(zero_down_crossings(t, std::vector<double>(t.size(), 0.3), 0.0, 10.0).empty());
}

TEST(OvertoppingEvents, WaveByWaveMakesOneEventOfEachWavesSpurts) {
  const double T = 1.5, volume = 3e-4;
  const SpurtySea sea = spurty_sea(T, 30.0, 0.4, volume);
  // The pause rule splits every wave into its spurts (the defect: P_ov = 3 with 0.2 T_m).
  const auto by_gap = overtopping_events(sea.gate_t, sea.gate_v, 3.0, 27.0, 1e-5, 0.2 * T);
  EXPECT_GT(by_gap.size(), 2u * 15u);
  const auto by_wave = wave_by_wave_overtopping(sea.gate_t, sea.gate_v, sea.toe_t, sea.toe_eta, 3.0, 27.0, 1e-5, T);
  ASSERT_TRUE(by_wave.has_value());
  // 24 s of window hold 16 crossings at the toe, so 15 complete waves between them, each overtopping.
  EXPECT_EQ(by_wave->waves, 15);
  ASSERT_EQ(by_wave->events.size(), 15u);
  // Each wave's three spurts are one event of the wave's volume (to rounding: the bounds fall
  // where the series is flat).
  for (const OvertoppingEvent& e : by_wave->events) {
    EXPECT_NEAR(e.volume, volume, 1e-12);
    EXPECT_LE(e.start, e.end);
  }
  const OvertoppingStatistics s = overtopping_statistics(by_wave->events, by_wave->waves, 24.0);
  EXPECT_LE(s.probability, 1.0);
}

TEST(OvertoppingEvents, WaveByWaveCountsOnlyTheWavesThatOvertop) {
  const double T = 1.5, volume = 3e-4;
  // Any lag: the bounds move to where the gate is quiet. Waves 4, 5 and 9 (of 0, 1, ...) stay dry.
  for (double lag : {0.0, 0.7, 1.3}) {
    const SpurtySea sea = spurty_sea(T, 30.0, lag, volume, {4, 5, 9});
    const auto w = wave_by_wave_overtopping(sea.gate_t, sea.gate_v, sea.toe_t, sea.toe_eta, 3.0, 27.0, 1e-5, T);
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(w->waves, 15) << "lag " << lag;
    EXPECT_EQ(w->events.size(), 12u) << "lag " << lag;
    for (const OvertoppingEvent& e : w->events) EXPECT_NEAR(e.volume, volume, 1e-12) << "lag " << lag;
  }
  // A flat toe record has no crossings: no waves to bind events to.
  const SpurtySea sea = spurty_sea(T, 30.0, 0.4, volume);
  EXPECT_FALSE(wave_by_wave_overtopping(sea.gate_t, sea.gate_v, sea.toe_t, std::vector<double>(sea.toe_t.size(), 0.0),
                                        3.0, 27.0, 1e-5, T)
                   .has_value());
}

TEST(OvertoppingEvents, StatisticsAndTheSamplingErrorOfTheMeanDischarge) {
  const std::vector<OvertoppingEvent> events = {{1, 2, 1e-3}, {5, 6, 3e-3}, {9, 10, 2e-3}};
  const OvertoppingStatistics s = overtopping_statistics(events, 10, 20.0);
  EXPECT_EQ(s.waves, 10);
  EXPECT_EQ(s.overtopping_waves, 3);
  EXPECT_DOUBLE_EQ(s.probability, 0.3);
  EXPECT_DOUBLE_EQ(s.max_volume, 3e-3);
  EXPECT_NEAR(s.event_volume, 6e-3, 1e-15);
  // Ten waves with volumes {1, 3, 2, 0 × 7}·1e-3: per-wave mean 6e-4, population variance
  // (14e-6/10 − 36e-8) = 1.04e-6, standard error of the mean sqrt(1.04e-6/10); q = 10·mean/20 s.
  const double se_mean = std::sqrt((14e-6 / 10.0 - 0.36e-6) / 10.0);
  EXPECT_NEAR(s.q_standard_error, 10.0 * se_mean / 20.0, 1e-12 * s.q_standard_error);
  // No overtopping: zeros, never NaN.
  const OvertoppingStatistics none = overtopping_statistics({}, 40, 60.0);
  EXPECT_EQ(none.overtopping_waves, 0);
  EXPECT_EQ(none.probability, 0.0);
  EXPECT_EQ(none.max_volume, 0.0);
  EXPECT_EQ(none.q_standard_error, 0.0);
  const OvertoppingStatistics empty = overtopping_statistics({}, 0, 0.0);
  EXPECT_EQ(empty.probability, 0.0);
  EXPECT_FALSE(std::isnan(empty.q_standard_error));
}

}  // namespace
}  // namespace overtop::coastal
