#include "coastal/overtopping_rate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coastal/linear_wave_theory.h"

namespace overtop::coastal {

SteadyWindow steady_window(double ramp_time, double travel_distance, double period, double paddle_depth,
                           double end_time, double g) {
  SteadyWindow w;
  // The front of a wave train travels at the group velocity (linear theory, at the paddle
  // depth; over a shoaling beach the waves slow down, which the two periods' margin covers).
  w.group_velocity = group_velocity(2.0 * std::numbers::pi / period, paddle_depth, g);
  w.travel_time = w.group_velocity > 0.0 ? std::max(0.0, travel_distance) / w.group_velocity : 0.0;
  w.start = ramp_time + w.travel_time + 2.0 * period;
  const double periods = std::floor(std::max(0.0, end_time - w.start) / period + 1e-9);
  w.end = w.start + periods * period;
  return w;
}

namespace {

// V at time s by linear interpolation between samples (clamped at the ends).
double volume_at(const std::vector<double>& t, const std::vector<double>& volume, double s) {
  if (s <= t.front()) return volume.front();
  if (s >= t.back()) return volume.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin());
  const std::size_t lo = hi - 1;
  const double span = t[hi] - t[lo];
  const double w = span > 0.0 ? (s - t[lo]) / span : 1.0;
  return volume[lo] + w * (volume[hi] - volume[lo]);
}

}  // namespace

OvertoppingRate overtopping_rate(const std::vector<double>& t, const std::vector<double>& volume, double period,
                                 double window_start, double window_end) {
  OvertoppingRate rate{window_start, window_start, 0.0, 0.0, 0};
  if (t.empty() || t.size() != volume.size() || !(period > 0.0)) return rate;
  const double end = std::min(window_end, t.back());
  if (!(end > window_start)) return rate;
  rate.waves = static_cast<int>(std::floor((end - window_start) / period + 1e-9));
  if (rate.waves == 0) return rate;
  rate.window_end = window_start + rate.waves * period;
  const double dv = volume_at(t, volume, rate.window_end) - volume_at(t, volume, window_start);
  rate.volume_per_wave = dv / rate.waves;
  rate.mean_discharge = dv / (rate.window_end - window_start);
  return rate;
}

}  // namespace overtop::coastal
