#include "render/chart_strip.h"

#include <algorithm>
#include <cmath>

#include "render/chart.h"
#include "render/imgui_layer.h"

namespace overtop::render {

namespace {

int chart_width(const ChartStrip& strip, const Viewport& area) {
  const std::size_t n = std::max<std::size_t>(1, strip.series.size());
  return std::max(1, static_cast<int>(std::floor(area.width / static_cast<float>(n))));
}

}  // namespace

float chart_strip_height(float body_height) {
  // Below 90 px a chart is its labels and no plot; a scene of half the body would be lost too.
  if (0.5f * body_height < kMinChartStripPx) return 0.0f;
  return std::round(std::clamp(0.25f * body_height, kMinChartStripPx, 0.5f * body_height));
}

std::vector<float> chart_strip_font_sizes(int frame_height) {
  const float f = std::max(11.0f, std::round(0.7f * overlay_font_px(frame_height)));
  return {f, std::round(f * 1.25f)};
}

void draw_chart_strip(ImguiLayer& imgui, ImDrawList* list, const ChartStrip& strip, double time,
                      const Viewport& area, int frame_height) {
  const int w = chart_width(strip, area), h = static_cast<int>(area.height);
  for (std::size_t k = 0; k < strip.series.size(); ++k) {
    const StripSeries& s = strip.series[k];
    ChartSpec chart;
    chart.title = s.title;
    chart.series.push_back({"", s.t, s.value, SeriesStyle::Line, std::nullopt});
    chart.x_range = std::array<double, 2>{0.0, std::max(strip.t_end, 1e-9)};
    chart.cursor_x = time;
    chart.font_px = chart_strip_font_sizes(frame_height)[0];
    draw_chart(imgui, list, chart, area.x + static_cast<float>(k) * w, area.y, w, h);
  }
}

}  // namespace overtop::render
