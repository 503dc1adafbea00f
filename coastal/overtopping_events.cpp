#include "coastal/overtopping_events.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop::coastal {

std::vector<OvertoppingEvent> overtopping_events(const std::vector<double>& t, const std::vector<double>& volume,
                                                 double window_start, double window_end, double min_volume,
                                                 double min_gap) {
  std::vector<OvertoppingEvent> events;
  if (t.size() != volume.size() || t.empty() || !(window_end > window_start)) return events;
  const double rise = std::max(0.0, 0.25 * min_volume);
  bool open = false, started = false;
  double level = 0.0, level_time = 0.0, anchor = 0.0, peak_time = 0.0;
  OvertoppingEvent current;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < window_start) continue;
    if (t[i] > window_end) break;
    const double v = volume[i];
    if (!started) {
      level = v;
      level_time = t[i];
      started = true;
      continue;
    }
    if (!open) {
      if (v <= level) {  // resting (or water flowing back): the level follows it down
        level = v;
        level_time = t[i];
      } else if (v - level > min_volume) {
        open = true;
        current.start = level_time;
        anchor = v;
        peak_time = t[i];
      }
      continue;
    }
    // Still rising: the gap restarts. Measured from the value when it last restarted, so a slow
    // flow whose samples each add little keeps its event open.
    if (v > anchor + rise) {
      anchor = v;
      peak_time = t[i];
    }
    if (t[i] - peak_time >= min_gap) {
      current.end = t[i];
      current.volume = v - level;
      if (current.volume >= 0.5 * min_volume) events.push_back(current);  // else it went back
      open = false;
      level = v;
      level_time = t[i];
    }
  }
  if (open) {
    // Closed by the window's end: the last sample inside it.
    std::size_t last = 0;
    for (std::size_t i = 0; i < t.size() && t[i] <= window_end; ++i) last = i;
    current.end = t[last];
    current.volume = volume[last] - level;
    if (current.volume >= 0.5 * min_volume) events.push_back(current);
  }
  return events;
}

std::vector<double> zero_down_crossings(const std::vector<double>& t, const std::vector<double>& eta, double from,
                                        double to) {
  std::vector<double> crossings;
  double sum = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < t.size() && i < eta.size(); ++i)
    if (t[i] >= from && t[i] <= to && std::isfinite(eta[i])) {
      sum += eta[i];
      ++n;
    }
  if (n == 0) return crossings;
  const double mean = sum / static_cast<double>(n);
  bool have_previous = false;
  double t0 = 0.0, e0 = 0.0;
  for (std::size_t i = 0; i < t.size() && i < eta.size(); ++i) {
    if (t[i] < from || t[i] > to || !std::isfinite(eta[i])) continue;
    const double e1 = eta[i] - mean;
    if (have_previous && e0 >= 0.0 && e1 < 0.0) crossings.push_back(t0 + (t[i] - t0) * e0 / (e0 - e1));
    t0 = t[i];
    e0 = e1;
    have_previous = true;
  }
  return crossings;
}

namespace {

// V(t) between samples, held at the ends.
double volume_at(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

}  // namespace

std::optional<WaveByWaveOvertopping> wave_by_wave_overtopping(const std::vector<double>& gate_t,
                                                              const std::vector<double>& gate_volume,
                                                              const std::vector<double>& toe_t,
                                                              const std::vector<double>& toe_eta,
                                                              double window_start, double window_end,
                                                              double min_volume, double mean_period) {
  if (gate_t.size() != gate_volume.size() || gate_t.size() < 2 || !(mean_period > 0.0) ||
      !(window_end > window_start))
    return std::nullopt;
  // Crossings from a period before the window, so that every lag still bounds its first wave.
  const std::vector<double> crossings =
      zero_down_crossings(toe_t, toe_eta, window_start - mean_period, window_end);
  const auto bounds_at = [&](double lag) {
    std::vector<double> b;
    for (double c : crossings)
      if (c + lag >= window_start && c + lag <= window_end) b.push_back(c + lag);
    return b;
  };
  // The lag whose bounds lie deepest in the gate's quiet stretches: the flow |ΔV| within ±T_m/4
  // of each bound, weighted 1 at the bound falling to 0 at T_m/4, averaged over the bounds, on 64
  // lags over a period (the first of equal ones, so the choice is reproducible). The wide window
  // prefers the pause between two waves to the shorter pauses between one wave's spurts.
  constexpr int kLags = 64;
  const double reach = 0.25 * mean_period;
  const auto flow_near = [&](double bound) {
    double flow = 0.0;
    auto i = static_cast<std::size_t>(std::lower_bound(gate_t.begin(), gate_t.end(), bound - reach) - gate_t.begin());
    for (i = std::max<std::size_t>(i, 1); i < gate_t.size() && gate_t[i - 1] < bound + reach; ++i) {
      const double mid = 0.5 * (gate_t[i - 1] + gate_t[i]);
      flow += std::abs(gate_volume[i] - gate_volume[i - 1]) * std::max(0.0, 1.0 - std::abs(mid - bound) / reach);
    }
    return flow;
  };
  double best_lag = 0.0, best_flow = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kLags; ++j) {
    const double lag = mean_period * j / kLags;
    const std::vector<double> b = bounds_at(lag);
    if (b.size() < 2) continue;
    double flow = 0.0;
    for (double x : b) flow += flow_near(x);
    flow /= static_cast<double>(b.size());
    if (flow < best_flow) {
      best_flow = flow;
      best_lag = lag;
    }
  }
  if (!std::isfinite(best_flow)) return std::nullopt;
  WaveByWaveOvertopping out;
  out.lag = best_lag;
  const std::vector<double> b = bounds_at(best_lag);
  out.waves = static_cast<int>(b.size()) - 1;
  const double step = 0.25 * min_volume;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) {
    const double v0 = volume_at(gate_t, gate_volume, b[k]), v1 = volume_at(gate_t, gate_volume, b[k + 1]);
    if (v1 - v0 < 0.5 * min_volume) continue;  // nothing stayed over (or it went back)
    OvertoppingEvent e{b[k], b[k + 1], v1 - v0};
    // Inside the wave: when the first water arrived and when the gate reached its final level.
    bool started = false;
    for (auto i = static_cast<std::size_t>(std::upper_bound(gate_t.begin(), gate_t.end(), b[k]) - gate_t.begin());
         i < gate_t.size() && gate_t[i] <= b[k + 1]; ++i) {
      if (!started && gate_volume[i] > v0 + step) {
        e.start = gate_t[i];
        started = true;
      }
      if (gate_volume[i] >= v1 - step) {
        e.end = gate_t[i];
        break;
      }
    }
    out.events.push_back(e);
  }
  return out;
}

OvertoppingStatistics overtopping_statistics(const std::vector<OvertoppingEvent>& events, int waves,
                                             double window_length) {
  OvertoppingStatistics s;
  s.waves = waves;
  s.overtopping_waves = static_cast<int>(events.size());
  s.probability = waves > 0 ? static_cast<double>(s.overtopping_waves) / waves : 0.0;
  double sum = 0.0, sum_sq = 0.0;
  for (const OvertoppingEvent& e : events) {
    s.max_volume = std::max(s.max_volume, e.volume);
    sum += e.volume;
    sum_sq += e.volume * e.volume;
  }
  s.event_volume = sum;
  const int n = std::max(waves, s.overtopping_waves);
  if (n > 0 && window_length > 0.0)
    s.q_standard_error = std::sqrt(std::max(0.0, sum_sq - sum * sum / n)) / window_length;
  return s;
}

}  // namespace overtop::coastal
