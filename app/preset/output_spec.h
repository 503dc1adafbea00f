#pragma once
// The preset's `output` block: what a run writes.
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

}  // namespace overtop::app
