#pragma once
// Overtopping statistics of a regular-wave train from a gate's cumulative volume series: the
// steady window that excludes the paddle's ramp and the front's travel, and the volume per
// wave and mean discharge over whole periods of it.
#include <vector>

namespace overtop::coastal {

/// The steady window: from ramp_time + the time the wave front takes from the paddle to the
/// toe (distance over the linear group velocity at the paddle depth) + two periods, to the end
/// of the run, in whole periods (overtopping_rate takes whole periods from its start).
struct SteadyWindow {
  double start = 0.0, end = 0.0;  ///< s
  double travel_time = 0.0;       ///< s, paddle to toe
  double group_velocity = 0.0;    ///< m/s, at the paddle depth
};
SteadyWindow steady_window(double ramp_time, double travel_distance, double period, double paddle_depth,
                           double end_time, double g);

/// Overtopping over a steady window of a regular-wave run.
struct OvertoppingRate {
  double window_start, window_end;  // s, the window actually used (a whole number of periods)
  double volume_per_wave;           // m³/m
  double mean_discharge;            // m³/s per m
  int waves;                        // whole periods in the window
};

/// Volume per wave and mean discharge from a cumulative gate series: V(t) is interpolated
/// linearly in the samples at window_start and at window_start + n·period, n the number of whole
/// periods that fit in [window_start, min(window_end, t.back())]; volume_per_wave = ΔV / n,
/// mean_discharge = ΔV / (n·period). With n = 0 (or no samples in the window) both are 0 and
/// waves is 0. `t` ascending, same length as `volume`.
OvertoppingRate overtopping_rate(const std::vector<double>& t, const std::vector<double>& volume, double period,
                                 double window_start, double window_end);

}  // namespace overtop::coastal
