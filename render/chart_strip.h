#pragma once
// Live charts under the scene of a video frame: one small time-series chart per series side by
// side, drawn by the chart module over the run so far, the time axis spanning the whole run so
// it does not rescale, and a cursor at the frame's time.
#include <string>
#include <vector>

#include "render/view_transform.h"

struct ImDrawList;

namespace overtop::render {

class ImguiLayer;

/// One series of the strip, as the run has produced it up to the frame being drawn.
struct StripSeries {
  std::string title;  ///< "toe: η [m]"
  std::vector<double> t, value;
};

struct ChartStrip {
  std::vector<StripSeries> series;
  double t_end = 1.0;  ///< s, the end of the time axis (the run's duration)
};

/// The least height of a strip chart: title, plot and tick labels at 11 px text.
inline constexpr float kMinChartStripPx = 90.0f;
/// Height of the strip in a body `body_height` px high: a quarter of it, at least
/// kMinChartStripPx, at most half; 0 (no strip) when half the body is less than that.
float chart_strip_height(float body_height);
/// Font sizes the strip's charts use in a frame `frame_height` px high: 0.7 of the overlay's
/// text, at least 11 px.
std::vector<float> chart_strip_font_sizes(int frame_height);
/// Draw the strip into `area` of a frame `frame_height` px high, the cursor at `time` (s).
/// Needs imgui inside begin_frame() with chart_strip_font_sizes(frame_height).
void draw_chart_strip(ImguiLayer& imgui, ImDrawList* list, const ChartStrip& strip, double time,
                      const Viewport& area, int frame_height);

}  // namespace overtop::render
