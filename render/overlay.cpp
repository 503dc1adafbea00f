#include "render/overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <fmt/format.h>

#include "render/axis_ticks.h"
#include "render/imgui_layer.h"
#include "render/probe_readout.h"

namespace overtop::render {

namespace {

constexpr ImU32 kTextColour = IM_COL32(25, 25, 25, 255);
constexpr ImU32 kCaptionColour = IM_COL32(70, 70, 70, 255);
constexpr ImU32 kFrameLineColour = IM_COL32(60, 60, 60, 255);

ImU32 to_imgui(Rgba8 c) { return IM_COL32(c.r, c.g, c.b, c.a); }

// The share of the frame height the header may take; what needs more is left out.
constexpr float kMaxHeaderShare = 0.25f;

bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string field_label(solver::Field field) {
  std::string name;
  switch (field) {
    case solver::Field::Pressure: name = "pressure"; break;
    case solver::Field::Speed: name = "speed |u|"; break;
    case solver::Field::DensityError: name = "density error (ρ−ρ₀)/ρ₀"; break;
    case solver::Field::EffectiveViscosity: name = "effective viscosity"; break;
    case solver::Field::TurbulentViscosity: name = "turbulent viscosity"; break;
    case solver::Field::SurfaceViscosity: name = "surface viscosity"; break;
    case solver::Field::Ksps: name = "SPS turbulent kinetic energy"; break;
    case solver::Field::SurfaceFlag: name = "surface weight w"; break;
    case solver::Field::Vorticity: name = "vorticity ω"; break;
    case solver::Field::KernelSum: name = "kernel sum λ"; break;
    case solver::Field::Count: name = "?"; break;
  }
  return name + " [" + typeset_unit(solver::field_unit(field)) + "]";
}

std::string time_text(double time) { return fmt::format("t = {:.3f} s", time); }

std::vector<float> Overlay::font_sizes(int height) { return {overlay_font_px(height)}; }

Overlay::Overlay(ImguiLayer& imgui, int width, int height, const OverlayText& text)
    : imgui_(imgui), width_(width), height_(height), time_(text.time), bar_title_(text.colour_bar_title),
      legend_(text.legend) {
  font_px_ = overlay_font_px(height);
  line_px_ = std::round(font_px_ * 1.25f);
  pad_px_ = std::round(font_px_ * 0.5f);
  const float usable = static_cast<float>(width) - 2 * pad_px_;
  const float gap = 1.5f * font_px_;

  // Title: one line on small frames, two from 360 px; the last one ends in "…" if cut.
  const std::size_t max_title_lines = height >= 360 ? 2 : 1;
  title_lines_ = wrap(text.title, usable - text_width(time_) - 2 * font_px_, " · ");
  if (title_lines_.empty()) title_lines_.push_back("");
  if (title_lines_.size() > max_title_lines) {
    title_lines_.resize(max_title_lines);
    title_lines_.back() = ellipsize(title_lines_.back() + " …", usable - text_width(time_) - 2 * font_px_);
  }
  const float title_h = pad_px_ + line_px_ * static_cast<float>(title_lines_.size());

  // Probes in a grid: as many columns as their widths allow, as many rows as the header share
  // leaves; the last cell says how many did not fit.
  const int max_rows = std::max(0, static_cast<int>((kMaxHeaderShare * height - title_h) / line_px_));
  std::vector<std::string> cells;
  for (const std::string& p : text.probes) cells.push_back(ellipsize(p, usable));
  const int n = static_cast<int>(cells.size());
  auto column_widths = [&](int columns) {
    std::vector<float> widths(static_cast<std::size_t>(columns), 0.0f);
    for (int i = 0; i < n; ++i) widths[i % columns] = std::max(widths[i % columns], text_width(cells[i]));
    return widths;
  };
  probe_columns_ = std::max(1, n);
  for (; probe_columns_ > 1; --probe_columns_) {
    const std::vector<float> w = column_widths(probe_columns_);
    float total = gap * (probe_columns_ - 1);
    for (float x : w) total += x;
    if (total <= usable) break;
  }
  if (n > 0 && max_rows > 0) {
    const std::vector<float> w = column_widths(probe_columns_);
    // Columns as wide as their widest cell, the spare width shared out as gaps between them.
    float total = 0;
    for (float x : w) total += x;
    const float spread = probe_columns_ > 1 ? std::clamp((usable - total) / (probe_columns_ - 1), gap, 4.0f * gap) : 0.0f;
    float x = pad_px_;
    for (float cw : w) {
      probe_column_x_.push_back(std::round(x));
      x += cw + spread;
    }
    const int rows = (n + probe_columns_ - 1) / probe_columns_;
    if (rows > max_rows) {
      const int shown = max_rows * probe_columns_ - 1;
      if (shown > 0) {
        cells.resize(static_cast<std::size_t>(shown));
        cells.push_back(fmt::format("+{} more", n - shown));
      } else {  // one cell: the first probe, and how many more there are
        cells = {ellipsize(text.probes.front() + fmt::format("   +{} more", n - 1), usable)};
        probe_columns_ = 1;
      }
    }
    probe_cells_ = cells;
  }
  const int probe_rows = probe_cells_.empty() ? 0 : (static_cast<int>(probe_cells_.size()) + probe_columns_ - 1) / probe_columns_;
  const float header_h = title_h + line_px_ * probe_rows;

  // Footer: bar (half the width, centred), tick marks and tick labels; the title goes left of
  // the bar when it fits there, otherwise on a line above it. The legend goes right of the
  // bar when it fits, else on its own line from 360 px, else it is left out.
  const float bar_h = std::round(font_px_ * 0.8f);
  const float quarter = std::round(width * 0.25f) - pad_px_;
  bar_title_beside_ = quarter >= text_width(bar_title_) + font_px_;
  legend_beside_ = quarter >= legend_width() + font_px_;
  if (!legend_beside_ && height < 360) legend_.clear();
  const std::size_t caption_lines = height >= 540 ? 2 : height >= 360 ? 1 : 0;
  if (caption_lines > 0 && !text.caption.empty()) {
    // wrap() keeps an item whole; split the caption into words so that it flows.
    std::vector<std::string> words;
    std::size_t start = 0;
    for (std::size_t at = text.caption.find(' '); ; at = text.caption.find(' ', start)) {
      words.push_back(text.caption.substr(start, at - start));
      if (at == std::string::npos) break;
      start = at + 1;
    }
    caption_lines_ = wrap(words, usable, " ");
    if (caption_lines_.size() > caption_lines) {
      caption_lines_.resize(caption_lines);
      caption_lines_.back() = ellipsize(caption_lines_.back() + " …", usable);
    }
  }
  const float footer_h = pad_px_ + bar_h + std::max(2.0f, std::round(0.3f * font_px_)) + line_px_ +
                         (bar_title_beside_ ? 0.0f : line_px_) +
                         (!legend_.empty() && !legend_beside_ ? line_px_ : 0.0f) +
                         line_px_ * static_cast<float>(caption_lines_.size()) + pad_px_ * 0.5f;
  header_ = {0, 0, static_cast<float>(width), header_h};
  footer_ = {0, height - footer_h, static_cast<float>(width), footer_h};
  body_ = {pad_px_, header_h, width - 2 * pad_px_, height - header_h - footer_h};
}

float Overlay::text_width(const std::string& s) const {
  return imgui_.font(font_px_)->CalcTextSizeA(font_px_, FLT_MAX, 0.0f, s.c_str()).x;
}

std::string Overlay::ellipsize(const std::string& s, float width) const {
  if (text_width(s) <= width) return s;
  std::string cut = s;
  while (!cut.empty()) {
    // Drop one UTF-8 character (its continuation bytes, then its lead byte) at a time.
    while (!cut.empty() && is_utf8_continuation(cut.back())) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
    while (!cut.empty() && cut.back() == ' ') cut.pop_back();
    if (text_width(cut + "…") <= width) return cut + "…";
  }
  return "…";
}

float Overlay::legend_width() const {
  float w = 0;
  for (const LegendEntry& e : legend_) w += 1.6f * font_px_ + text_width(e.label) + font_px_;
  return w;
}

std::vector<std::string> Overlay::wrap(const std::vector<std::string>& items, float width,
                                       const std::string& separator) const {
  std::vector<std::string> lines;
  for (const std::string& item : items) {
    if (item.empty()) continue;
    if (!lines.empty() && text_width(lines.back() + separator + item) <= width)
      lines.back() += separator + item;
    else
      lines.push_back(item);
  }
  return lines;
}

void Overlay::draw_header(ImDrawList* list) const {
  ImFont* font = imgui_.font(font_px_);
  for (std::size_t k = 0; k < title_lines_.size(); ++k)
    list->AddText(font, font_px_, ImVec2(pad_px_, pad_px_ + line_px_ * k), kTextColour, title_lines_[k].c_str());
  list->AddText(font, font_px_, ImVec2(width_ - pad_px_ - text_width(time_), pad_px_), kTextColour,
                time_.c_str());
  const float top = pad_px_ + line_px_ * title_lines_.size();
  for (std::size_t k = 0; k < probe_cells_.size(); ++k) {
    const int row = static_cast<int>(k) / probe_columns_, column = static_cast<int>(k) % probe_columns_;
    list->AddText(font, font_px_, ImVec2(probe_column_x_[column], top + line_px_ * row), kTextColour,
                  probe_cells_[k].c_str());
  }
}

void Overlay::draw_lines(ImDrawList* list, const Viewport& area, const std::vector<std::string>& lines) const {
  ImFont* font = imgui_.font(font_px_);
  for (std::size_t k = 0; k < lines.size(); ++k)
    list->AddText(font, font_px_, ImVec2(area.x, area.y + line_px_ * k), kTextColour, lines[k].c_str());
}

void Overlay::draw_footer(ImDrawList* list, const ValueRange& range, const ColormapLut& lut) const {
  ImFont* font = imgui_.font(font_px_);
  const std::string& title = bar_title_;
  const float title_w = text_width(title);
  const float bar_h = std::round(font_px_ * 0.8f);
  float bar_w = std::round(width_ * 0.5f);
  float bar_x = std::round(width_ * 0.25f);
  float bar_y = footer_.y + pad_px_;
  if (bar_title_beside_) {
    list->AddText(font, font_px_, ImVec2(bar_x - font_px_ - title_w, bar_y + 0.5f * (bar_h - font_px_) - 1),
                  kTextColour, title.c_str());
  } else {
    bar_w = std::round(width_ * 0.7f);
    bar_x = std::round((width_ - bar_w) * 0.5f);
    list->AddText(font, font_px_, ImVec2(std::round((width_ - title_w) * 0.5f), bar_y), kTextColour,
                  title.c_str());
    bar_y += line_px_;
  }
  // 255 slices, each a horizontal gradient between neighbouring LUT entries.
  const auto& entries = lut.entries();
  const int slices = ColormapLut::kSize - 1;
  for (int k = 0; k < slices; ++k) {
    const float x0 = bar_x + bar_w * k / slices, x1 = bar_x + bar_w * (k + 1) / slices;
    const ImU32 a = to_imgui(entries[k]), b = to_imgui(entries[k + 1]);
    list->AddRectFilledMultiColor(ImVec2(x0, bar_y), ImVec2(x1, bar_y + bar_h), a, b, b, a);
  }
  list->AddRect(ImVec2(bar_x - 0.5f, bar_y - 0.5f), ImVec2(bar_x + bar_w + 0.5f, bar_y + bar_h + 0.5f),
                kFrameLineColour, 0.0f, 0, 1.0f);

  const int target = std::max(2, static_cast<int>(bar_w / (font_px_ * 5.0f)));
  const std::vector<Tick> ticks = range.log ? log_ticks(range.min, range.max)
                                            : linear_ticks(range.min, range.max, target);
  const float tick_len = std::max(2.0f, std::round(0.3f * font_px_));
  for (const Tick& tick : ticks) {
    const float t = range_position(static_cast<float>(tick.value), range);
    const float x = std::round(bar_x + t * bar_w) + 0.5f;
    const float len = tick.label.empty() ? 0.6f * tick_len : tick_len;
    list->AddLine(ImVec2(x, bar_y + bar_h), ImVec2(x, bar_y + bar_h + len), kFrameLineColour, 1.0f);
    if (tick.label.empty()) continue;
    const float w = text_width(tick.label);
    const float lx = std::clamp(x - 0.5f * w, 0.0f, width_ - w);
    list->AddText(font, font_px_, ImVec2(std::round(lx), bar_y + bar_h + tick_len + 1), kTextColour,
                  tick.label.c_str());
  }
  float y = bar_y + bar_h + tick_len + line_px_;

  // Legend: swatches (or line samples) with their labels, in a row.
  if (!legend_.empty()) {
    float x = legend_beside_ ? bar_x + bar_w + font_px_ : std::round(0.5f * (width_ - legend_width()));
    const float cy = legend_beside_ ? bar_y + 0.5f * bar_h : y + 0.5f * line_px_;
    for (const LegendEntry& e : legend_) {
      const ImVec2 a(x, cy - 0.4f * font_px_), b(x + 1.2f * font_px_, cy + 0.4f * font_px_);
      if (e.line) {
        list->AddLine(ImVec2(a.x, cy), ImVec2(b.x, cy), to_imgui(e.colour), std::max(2.0f, 0.15f * font_px_));
      } else {
        list->AddRectFilled(a, b, to_imgui(e.colour));
        list->AddRect(a, b, kFrameLineColour, 0.0f, 0, 1.0f);
      }
      x = b.x + 0.4f * font_px_;
      list->AddText(font, font_px_, ImVec2(x, std::round(cy - 0.6f * font_px_)), kTextColour, e.label.c_str());
      x += text_width(e.label) + font_px_;
    }
    if (!legend_beside_) y += line_px_;
  }
  for (const std::string& line : caption_lines_) {
    list->AddText(font, font_px_, ImVec2(std::round(0.5f * (width_ - text_width(line))), y), kCaptionColour,
                  line.c_str());
    y += line_px_;
  }
}

void Overlay::draw_scale_bar(ImDrawList* list, const ViewTransform& view, const Viewport& shown) const {
  const float x0 = shown.x, y0 = shown.y, x1 = shown.x + shown.width;
  if (x1 - x0 < 14 * font_px_ || view.scale() <= 0) return;  // too small a scene to spare room
  const double target_m = 0.2 * (x1 - x0) / view.scale();
  const double decade = std::pow(10.0, std::floor(std::log10(target_m)));
  double length_m = decade;
  for (double m : {2.0, 5.0})
    if (m * decade <= target_m) length_m = m * decade;
  const float length_px = static_cast<float>(length_m) * view.scale();
  const std::string label = fmt::format("{:g} m", length_m);
  ImFont* font = imgui_.font(font_px_);
  const float label_w = text_width(label);
  const float px = x0 + pad_px_, py = y0 + pad_px_;
  const float plate_w = length_px + label_w + 2.5f * pad_px_, plate_h = line_px_ + pad_px_;
  list->AddRectFilled(ImVec2(px, py), ImVec2(px + plate_w, py + plate_h), IM_COL32(255, 255, 255, 210));
  const float bx = std::round(px + pad_px_) + 0.5f, by = std::round(py + 0.5f * plate_h) + 0.5f;
  const float tick = std::round(0.3f * font_px_);
  const float thick = std::max(2.0f, std::round(0.12f * font_px_));
  list->AddLine(ImVec2(bx, by), ImVec2(bx + length_px, by), kFrameLineColour, thick);
  list->AddLine(ImVec2(bx, by - tick), ImVec2(bx, by + tick), kFrameLineColour, 1.0f);
  list->AddLine(ImVec2(bx + length_px, by - tick), ImVec2(bx + length_px, by + tick), kFrameLineColour, 1.0f);
  list->AddText(font, font_px_, ImVec2(bx + length_px + pad_px_, std::round(by - 0.6f * font_px_)), kTextColour,
                label.c_str());
}

}  // namespace overtop::render
