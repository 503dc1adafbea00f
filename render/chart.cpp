#include "render/chart.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "render/axis_ticks.h"
#include "render/imgui_layer.h"

namespace overtop::render {

namespace {

constexpr ImU32 kTextColour = IM_COL32(25, 25, 25, 255);
constexpr ImU32 kAxisColour = IM_COL32(60, 60, 60, 255);
constexpr ImU32 kGridColour = IM_COL32(226, 226, 226, 255);
constexpr Rgba8 kBandDefault{120, 120, 120, 255};
constexpr Rgba8 kCursorColour{213, 94, 0, 255};  // Okabe–Ito vermilion: "now" in a live chart

// Okabe & Ito (2008) colour-blind-safe palette, yellow left out (too pale on white).
constexpr Rgba8 kPalette[] = {{0, 114, 178, 255},  {213, 94, 0, 255},   {0, 158, 115, 255},
                              {230, 159, 0, 255},  {204, 121, 167, 255}, {86, 180, 233, 255},
                              {0, 0, 0, 255}};

ImU32 to_imgui(Rgba8 c, int alpha = 255) { return IM_COL32(c.r, c.g, c.b, alpha); }

// One axis: data value → pixel, in log10 space when log.
struct Axis {
  bool log = false;
  double lo = 0, hi = 1;     // data units
  float px0 = 0, px1 = 1;    // pixels of lo and hi
  double t(double v) const { return log ? std::log10(v) : v; }
  bool valid(double v) const { return std::isfinite(v) && (!log || v > 0); }
  float map(double v) const {
    return static_cast<float>(px0 + (t(v) - t(lo)) / (t(hi) - t(lo)) * (px1 - px0));
  }
  std::vector<Tick> ticks(float length_px, float spacing_px) const {
    if (log) return log_ticks(lo, hi);
    return linear_ticks(lo, hi, std::max(2, static_cast<int>(std::abs(length_px) / spacing_px)));
  }
};

// Range of the valid values, padded (linear) or widened to whole decades (log).
std::array<double, 2> data_range(const std::vector<const std::vector<double>*>& columns, bool log) {
  double lo = DBL_MAX, hi = -DBL_MAX;
  for (const auto* column : columns)
    for (double v : *column)
      if (std::isfinite(v) && (!log || v > 0)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (lo > hi) return log ? std::array<double, 2>{1.0, 10.0} : std::array<double, 2>{0.0, 1.0};
  if (log) {
    // 5 % of the span in log space on each side (at least a tenth of a decade).
    const double l0 = std::log10(lo), l1 = std::log10(hi);
    const double pad = std::max(0.05 * (l1 - l0), 0.1);
    return {std::pow(10.0, l0 - pad), std::pow(10.0, l1 + pad)};
  }
  if (hi == lo) {
    const double d = std::max(1.0, std::abs(lo) * 0.1);
    return {lo - d, hi + d};
  }
  const double pad = 0.04 * (hi - lo);
  return {lo - pad, hi + pad};
}

float text_width(ImFont* font, float px, const std::string& s) {
  return font->CalcTextSizeA(px, FLT_MAX, 0.0f, s.c_str()).x;
}

// Text centred on (cx, cy) turned 90° counter-clockwise (reads bottom to top): ImGui has no
// rotated text, so the glyph vertices are rotated after AddText.
void add_vertical_text(ImDrawList* list, ImFont* font, float px, float cx, float cy, const std::string& s) {
  // Laid out horizontally at the top-left corner first: ImGui drops glyphs outside the clip
  // rectangle before they could be rotated into it.
  const float w = text_width(font, px, s);
  const int first = list->VtxBuffer.Size;
  list->AddText(font, px, ImVec2(0, 0), kTextColour, s.c_str());
  const float ox = 0.5f * w, oy = 0.5f * px;  // centre of the horizontal text
  const float tx = std::round(cx), ty = std::round(cy);
  for (int i = first; i < list->VtxBuffer.Size; ++i) {
    ImVec2& p = list->VtxBuffer[i].pos;
    const float dx = p.x - ox, dy = p.y - oy;
    p = ImVec2(tx + dy, ty - dx);
  }
}

}  // namespace

std::vector<float> chart_font_sizes(int width, int height) {
  const float body = std::max(11.0f, std::round(std::min(height, width * 9 / 16) / 36.0f));
  return {body, std::round(body * 1.25f)};
}

void draw_chart(ImguiLayer& imgui, ImDrawList* list, const ChartSpec& spec, int width, int height) {
  draw_chart(imgui, list, spec, 0.0f, 0.0f, width, height);
}

void draw_chart(ImguiLayer& imgui, ImDrawList* list, const ChartSpec& spec, float ox, float oy, int width,
                int height) {
  const std::vector<float> sizes =
      spec.font_px ? std::vector<float>{*spec.font_px, std::round(*spec.font_px * 1.25f)} : chart_font_sizes(width, height);
  const float f = sizes[0], title_px = sizes[1];
  ImFont* font = imgui.font(f);
  ImFont* title_font = imgui.font(title_px);
  const float line = std::round(f * 1.25f), pad = std::round(f * 0.7f);
  const float tick_len = std::max(3.0f, std::round(0.35f * f));

  list->AddRectFilled(ImVec2(ox, oy), ImVec2(ox + width, oy + height), IM_COL32(255, 255, 255, 255));

  // Axes from the data (or the spec's fixed ranges).
  std::vector<const std::vector<double>*> xs, ys;
  for (const Series& s : spec.series) {
    xs.push_back(&s.xs);
    ys.push_back(&s.ys);
  }
  if (spec.band) {
    xs.push_back(&spec.band->xs);
    ys.push_back(&spec.band->lo);
    ys.push_back(&spec.band->hi);
  }
  Axis x_axis, y_axis;
  x_axis.log = spec.log_x;
  y_axis.log = spec.log_y;
  const auto xr = spec.x_range.value_or(data_range(xs, spec.log_x));
  const auto yr = spec.y_range.value_or(data_range(ys, spec.log_y));
  x_axis.lo = xr[0], x_axis.hi = xr[1];
  y_axis.lo = yr[0], y_axis.hi = yr[1];
  if (!(x_axis.hi > x_axis.lo)) x_axis.hi = x_axis.lo + 1;
  if (!(y_axis.hi > y_axis.lo)) y_axis.hi = y_axis.lo + 1;

  // Margins from what goes in them: title on top, y label and tick labels left, x tick labels
  // and x label below.
  const float top = oy + pad + (spec.title.empty() ? 0 : std::round(title_px * 1.3f));
  const float bottom = oy + height - pad - (spec.x_label.empty() ? 0 : line) - line - tick_len;
  y_axis.px0 = bottom, y_axis.px1 = top + 0.5f * f;
  const std::vector<Tick> y_ticks = y_axis.ticks(bottom - top, 3.0f * f);
  float y_label_w = 0;
  for (const Tick& t : y_ticks) y_label_w = std::max(y_label_w, text_width(font, f, t.label));
  const float left = ox + pad + (spec.y_label.empty() ? 0 : line) + y_label_w + tick_len + 0.4f * f;
  const float right = ox + width - 1.5f * f;
  x_axis.px0 = left, x_axis.px1 = right;
  const std::vector<Tick> x_ticks = x_axis.ticks(right - left, 6.0f * f);
  const ImVec2 plot_min(left, top), plot_max(right, bottom);

  for (const Tick& t : x_ticks)
    if (!t.label.empty()) {
      const float x = std::round(x_axis.map(t.value)) + 0.5f;
      list->AddLine(ImVec2(x, top), ImVec2(x, bottom), kGridColour, 1.0f);
    }
  for (const Tick& t : y_ticks)
    if (!t.label.empty()) {
      const float y = std::round(y_axis.map(t.value)) + 0.5f;
      list->AddLine(ImVec2(left, y), ImVec2(right, y), kGridColour, 1.0f);
    }

  // Data, clipped to the plot area.
  list->PushClipRect(plot_min, plot_max, true);
  const Rgba8 band_colour = spec.band ? spec.band->colour.value_or(kBandDefault) : kBandDefault;
  if (spec.band) {
    const Band& b = *spec.band;
    const std::size_t n = std::min({b.xs.size(), b.lo.size(), b.hi.size()});
    // One convex quad per interval (ImGui fills convex polygons only), without the
    // anti-aliased fringe, which would double up into stripes where quads meet.
    const ImDrawListFlags flags = list->Flags;
    list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (std::size_t i = 1; i < n; ++i) {
      if (!x_axis.valid(b.xs[i - 1]) || !x_axis.valid(b.xs[i]) || !y_axis.valid(b.lo[i - 1]) ||
          !y_axis.valid(b.lo[i]) || !y_axis.valid(b.hi[i - 1]) || !y_axis.valid(b.hi[i]))
        continue;
      const float xa = x_axis.map(b.xs[i - 1]), xb = x_axis.map(b.xs[i]);
      ImVec2 quad[4] = {{xa, y_axis.map(b.lo[i - 1])}, {xb, y_axis.map(b.lo[i])},
                        {xb, y_axis.map(b.hi[i])}, {xa, y_axis.map(b.hi[i - 1])}};
      list->AddConvexPolyFilled(quad, 4, to_imgui(band_colour, 77));
    }
    list->Flags = flags;
  }
  const float thickness = std::max(1.5f, std::round(f * 0.12f * 2) / 2);
  const float marker_r = std::max(2.5f, f * 0.25f);
  std::vector<Rgba8> colours;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    const Rgba8 colour = s.colour.value_or(kPalette[k % std::size(kPalette)]);
    colours.push_back(colour);
    const std::size_t n = std::min(s.xs.size(), s.ys.size());
    if (s.style != SeriesStyle::Markers) {
      std::vector<ImVec2> run;
      auto flush = [&] {
        if (run.size() >= 2) list->AddPolyline(run.data(), static_cast<int>(run.size()), to_imgui(colour), 0, thickness);
        run.clear();
      };
      for (std::size_t i = 0; i < n; ++i) {
        if (!x_axis.valid(s.xs[i]) || !y_axis.valid(s.ys[i])) {
          flush();
          continue;
        }
        const ImVec2 q(x_axis.map(s.xs[i]), y_axis.map(s.ys[i]));
        // ImGui's thick anti-aliased polyline thins to nothing at an acute turn (a spectrum's
        // spikes; ocornut/imgui#2183): such a turn ends one polyline and starts the next.
        if (run.size() >= 2) {
          const ImVec2 a = run[run.size() - 2], b = run.back();
          if ((b.x - a.x) * (q.x - b.x) + (b.y - a.y) * (q.y - b.y) < 0.0f) {
            flush();
            run.push_back(b);
          }
        }
        run.push_back(q);
      }
      flush();
    }
    if (s.style != SeriesStyle::Line)
      for (std::size_t i = 0; i < n; ++i)
        if (x_axis.valid(s.xs[i]) && y_axis.valid(s.ys[i]))
          list->AddCircleFilled(ImVec2(x_axis.map(s.xs[i]), y_axis.map(s.ys[i])), marker_r, to_imgui(colour), 12);
  }
  if (spec.cursor_x && x_axis.valid(*spec.cursor_x)) {
    const float x = std::round(x_axis.map(*spec.cursor_x)) + 0.5f;
    list->AddLine(ImVec2(x, top), ImVec2(x, bottom), to_imgui(kCursorColour), std::max(1.0f, 0.1f * f));
  }
  list->PopClipRect();

  // Axis box, ticks and tick labels.
  list->AddRect(ImVec2(left - 0.5f, top - 0.5f), ImVec2(right + 0.5f, bottom + 0.5f), kAxisColour, 0, 0, 1.0f);
  for (const Tick& t : x_ticks) {
    const float x = std::round(x_axis.map(t.value)) + 0.5f;
    const float len = t.label.empty() ? 0.6f * tick_len : tick_len;
    list->AddLine(ImVec2(x, bottom + 0.5f), ImVec2(x, bottom + 0.5f + len), kAxisColour, 1.0f);
    if (t.label.empty()) continue;
    const float w = text_width(font, f, t.label);
    list->AddText(font, f, ImVec2(std::round(x - 0.5f * w), bottom + tick_len + 2), kTextColour, t.label.c_str());
  }
  for (const Tick& t : y_ticks) {
    const float y = std::round(y_axis.map(t.value)) + 0.5f;
    const float len = t.label.empty() ? 0.6f * tick_len : tick_len;
    list->AddLine(ImVec2(left - 0.5f - len, y), ImVec2(left - 0.5f, y), kAxisColour, 1.0f);
    if (t.label.empty()) continue;
    const float w = text_width(font, f, t.label);
    list->AddText(font, f, ImVec2(std::round(left - tick_len - 0.3f * f - w), std::round(y - 0.6f * f)),
                  kTextColour, t.label.c_str());
  }

  // Title, axis labels.
  if (!spec.title.empty()) {
    const float w = text_width(title_font, title_px, spec.title);
    list->AddText(title_font, title_px, ImVec2(std::round(0.5f * (left + right - w)), oy + pad), kTextColour,
                  spec.title.c_str());
  }
  if (!spec.x_label.empty()) {
    const float w = text_width(font, f, spec.x_label);
    list->AddText(font, f, ImVec2(std::round(0.5f * (left + right - w)), bottom + tick_len + line + 2),
                  kTextColour, spec.x_label.c_str());
  }
  if (!spec.y_label.empty())
    add_vertical_text(list, font, f, ox + pad + 0.5f * line, 0.5f * (top + bottom), spec.y_label);

  // Legend, top right inside the plot.
  struct Entry {
    std::string label;
    Rgba8 colour;
    int kind;  // 0 line, 1 markers, 2 line+markers, 3 band
  };
  std::vector<Entry> entries;
  for (std::size_t k = 0; k < spec.series.size(); ++k)
    if (!spec.series[k].label.empty())
      entries.push_back({spec.series[k].label, colours[k], static_cast<int>(spec.series[k].style)});
  if (spec.band && !spec.band->label.empty()) entries.push_back({spec.band->label, band_colour, 3});
  if (entries.empty()) return;
  const float sample_w = 2.0f * f;
  float legend_w = 0;
  for (const Entry& e : entries) legend_w = std::max(legend_w, text_width(font, f, e.label));
  legend_w += sample_w + 1.5f * f;
  const float legend_h = line * entries.size() + 0.5f * f;
  const ImVec2 box_min(right - 0.6f * f - legend_w, top + 0.6f * f);
  list->AddRectFilled(box_min, ImVec2(box_min.x + legend_w, box_min.y + legend_h), IM_COL32(255, 255, 255, 235));
  list->AddRect(box_min, ImVec2(box_min.x + legend_w, box_min.y + legend_h), IM_COL32(180, 180, 180, 255), 0, 0, 1.0f);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    const float y = box_min.y + 0.25f * f + line * k;
    const float cy = y + 0.5f * line;
    const float x0 = box_min.x + 0.5f * f, x1 = x0 + sample_w;
    if (e.kind == 3)
      list->AddRectFilled(ImVec2(x0, cy - 0.35f * f), ImVec2(x1, cy + 0.35f * f), to_imgui(e.colour, 77));
    if (e.kind == 0 || e.kind == 2)
      list->AddLine(ImVec2(x0, cy), ImVec2(x1, cy), to_imgui(e.colour), thickness);
    if (e.kind == 1 || e.kind == 2) list->AddCircleFilled(ImVec2(0.5f * (x0 + x1), cy), marker_r, to_imgui(e.colour), 12);
    list->AddText(font, f, ImVec2(x1 + 0.5f * f, std::round(cy - 0.6f * f)), kTextColour, e.label.c_str());
  }
}

}  // namespace overtop::render
