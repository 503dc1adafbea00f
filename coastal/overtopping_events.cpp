#include "coastal/overtopping_events.h"

#include <algorithm>
#include <cmath>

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
