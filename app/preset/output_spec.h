#pragma once
// The preset's `output` block: what a run writes.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "render/render_spec.h"

namespace overtop::app {

struct OutputSpec {
  double fps = 30.0;       // frames (output instants) per video second
  double playback = 0.25;  // simulated seconds per video second
  int width = 1280;
  int height = 720;
  render::RenderSpec render;          // field, colour map, range (resolved)
  bool range_given = false;           // false: range from physical scales
  bool video = true;
  bool png = false;
  bool vtk = false;
  // Simulated seconds between restart files (restart.bin, for `run --resume`); 0: only when
  // the run is stopped by Ctrl-C or SIGTERM.
  double checkpoint_every = 0.0;
  std::string title;    // overlay's first line; empty: case · scheme · surface viscosity
  std::string caption;  // under the colour bar; default: the description's first clause
  // The video's chart strip: each a probe's column, e.g. {"gate", "volume", "m3/m"}.
  struct ChartSeries {
    std::string probe, column, unit;
  };
  std::vector<ChartSeries> charts;
  // Simulated seconds between output instants.
  double interval() const { return playback / fps; }
};

// The output instants of a run: 0, interval, 2·interval, … up to the duration, and the duration
// itself when it is not one of them, so that a run always reaches the duration it was asked for
// (0.1 s at 1/12.5 s intervals ends at 0.1 s, not 0.08 s).
inline long regular_output_instants(double interval, double duration) {
  constexpr double kTolerance = 1e-12;  // s: k·interval rounding past the duration still counts
  return static_cast<long>(std::floor((duration + kTolerance) / interval)) + 1;
}
inline long output_instant_count(double interval, double duration) {
  const long regular = regular_output_instants(interval, duration);
  return regular + (static_cast<double>(regular - 1) * interval < duration - 1e-12 ? 1 : 0);
}
inline double output_instant(long k, double interval, double duration) {
  return k < regular_output_instants(interval, duration) ? static_cast<double>(k) * interval : duration;
}

}  // namespace overtop::app
