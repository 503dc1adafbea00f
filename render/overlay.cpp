#include "render/overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <fmt/format.h>

#include "render/axis_ticks.h"
#include "render/imgui_layer.h"

namespace overtop::render {

namespace {

constexpr ImU32 kTextColour = IM_COL32(25, 25, 25, 255);
constexpr ImU32 kFrameLineColour = IM_COL32(60, 60, 60, 255);

ImU32 to_imgui(Rgba8 c) { return IM_COL32(c.r, c.g, c.b, c.a); }

// Units as typeset: "m^2/s" → "m²/s", "m^2/s^2" → "m²/s²".
std::string typeset_unit(std::string unit) {
  for (std::size_t at = unit.find("^2"); at != std::string::npos; at = unit.find("^2", at))
    unit.replace(at, 2, "²");
  return unit;
}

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

std::string probe_text(const solver::ProbeReading& probe) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, bug 105329) on a + chain here.
  std::string text = probe.label.empty() ? probe.name : probe.label;
  text.append(" = ").append(fmt::format("{:.4g}", probe.value));
  if (!probe.unit.empty()) text.append(" ").append(typeset_unit(probe.unit));
  return text;
}

std::string time_text(double time) { return fmt::format("t = {:.3f} s", time); }

std::vector<float> Overlay::font_sizes(int height) { return {overlay_font_px(height)}; }

Overlay::Overlay(ImguiLayer& imgui, int width, int height, const OverlayText& text)
    : imgui_(imgui), width_(width), height_(height), time_(text.time), bar_title_(text.colour_bar_title) {
  font_px_ = overlay_font_px(height);
  line_px_ = std::round(font_px_ * 1.25f);
  pad_px_ = std::round(font_px_ * 0.5f);
  const float usable = static_cast<float>(width) - 2 * pad_px_;
  const float title_width = usable - text_width(time_) - 2 * font_px_;
  header_lines_ = wrap(text.title, title_width, " · ");
  if (header_lines_.empty()) header_lines_.push_back("");
  for (auto& line : wrap(text.probes, usable, "    ")) header_lines_.push_back(line);

  const float header_h = pad_px_ + line_px_ * static_cast<float>(header_lines_.size());
  // Footer: bar (half the width, centred), tick marks and tick labels; the title goes left of
  // the bar when it fits there, otherwise on a line above it.
  const float bar_h = std::round(font_px_ * 0.8f);
  bar_title_beside_ = std::round(width * 0.25f) - pad_px_ >= text_width(bar_title_) + font_px_;
  const float footer_h = pad_px_ + bar_h + std::max(2.0f, std::round(0.3f * font_px_)) + line_px_ +
                         (bar_title_beside_ ? 0.0f : line_px_) + pad_px_ * 0.5f;
  header_ = {0, 0, static_cast<float>(width), header_h};
  footer_ = {0, height - footer_h, static_cast<float>(width), footer_h};
  body_ = {pad_px_, header_h, width - 2 * pad_px_, height - header_h - footer_h};
}

float Overlay::text_width(const std::string& s) const {
  return imgui_.font(font_px_)->CalcTextSizeA(font_px_, FLT_MAX, 0.0f, s.c_str()).x;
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
  for (std::size_t k = 0; k < header_lines_.size(); ++k)
    list->AddText(font, font_px_, ImVec2(pad_px_, pad_px_ + line_px_ * k), kTextColour,
                  header_lines_[k].c_str());
  list->AddText(font, font_px_, ImVec2(width_ - pad_px_ - text_width(time_), pad_px_), kTextColour,
                time_.c_str());
}

void Overlay::draw_lines(ImDrawList* list, const Viewport& area,
                         const std::vector<std::string>& lines) const {
  ImFont* font = imgui_.font(font_px_);
  for (std::size_t k = 0; k < lines.size(); ++k)
    list->AddText(font, font_px_, ImVec2(area.x, area.y + line_px_ * k), kTextColour, lines[k].c_str());
}

void Overlay::draw_colour_bar(ImDrawList* list, const ValueRange& range, const ColormapLut& lut) const {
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
}

}  // namespace overtop::render
