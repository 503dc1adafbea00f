#pragma once
// Time-series and x–y charts (overtopping volume, noise metrics, validation against data):
// axes with ticks and labels, title, legend, lines, markers, optional log axes and a shaded
// band between two curves. Drawn through the same ImGui draw lists as the overlay, so charts
// and frames share one GL context and one font.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/colormap.h"

struct ImDrawList;

namespace overtop::render {

class ImguiLayer;

enum class SeriesStyle { Line, Markers, LineMarkers };

struct Series {
  std::string label;  ///< legend entry; empty keeps it out of the legend
  std::vector<double> xs, ys;
  SeriesStyle style = SeriesStyle::Line;
  std::optional<Rgba8> colour;  ///< default: the next Okabe–Ito colour
};

/// Shaded region between lo(x) and hi(x), e.g. a measured envelope or ±1 σ.
struct Band {
  std::vector<double> xs, lo, hi;
  std::string label;
  std::optional<Rgba8> colour;  ///< default: grey; drawn at 30 % opacity
};

struct ChartSpec {
  std::string title;
  std::string x_label;  ///< with units in brackets: "t [s]"
  std::string y_label;  ///< "V [m³/m]"
  bool log_x = false;
  bool log_y = false;
  std::vector<Series> series;
  std::optional<Band> band;
  std::optional<std::array<double, 2>> x_range;  ///< default: from the data
  std::optional<std::array<double, 2>> y_range;
  std::optional<double> cursor_x;  ///< a vertical line at this x (the current time of a live chart)
  std::optional<float> font_px;    ///< body text size; default chart_font_sizes(); the title is 1.25×
};

/// Font sizes a chart of width×height px uses (body and title).
std::vector<float> chart_font_sizes(int width, int height);
/// Draw `spec` over a width×height frame (white background included). Needs imgui inside
/// begin_frame() with chart_font_sizes(). Values ≤ 0 on a log axis and NaNs break the line.
void draw_chart(ImguiLayer& imgui, ImDrawList* list, const ChartSpec& spec, int width, int height);
/// The same in the width×height rectangle at (x0, y0) of the frame (the video's chart strip).
void draw_chart(ImguiLayer& imgui, ImDrawList* list, const ChartSpec& spec, float x0, float y0, int width,
                int height);

}  // namespace overtop::render
