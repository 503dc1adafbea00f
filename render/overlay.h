#pragma once
// What the frame says besides the particles (DESIGN §3): a header with case, scheme, surface
// viscosity on/off, simulated time and probe read-outs; a colour bar with ticks, field name and
// unit in the footer. The overlay takes its own bands of the frame, so it never hides particles.
// Sizes scale with the frame height (overlay_font_px), legible from 640×360 to 1920×1080.
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/render_spec.h"
#include "render/view_transform.h"
#include "solver/snapshot.h"

struct ImDrawList;

namespace overtop::render {

class ImguiLayer;

/// Colour-bar title: field name and unit, e.g. "pressure [Pa]", "effective viscosity [m²/s]".
std::string field_label(solver::Field field);
/// Probe read-out, e.g. "front x = 0.523 m".
std::string probe_text(const solver::ProbeReading& probe);
/// "t = 1.250 s".
std::string time_text(double time);

/// What the header says. Items are joined on a line and wrapped to the frame's width.
struct OverlayText {
  std::vector<std::string> title;   ///< case, scheme, "surface viscosity on"; joined by " · "
  std::string time;                 ///< right-aligned on the first line
  std::vector<std::string> probes;  ///< read-outs on the following lines
  std::string colour_bar_title;     ///< field_label() of the field shown
};

class Overlay {
 public:
  /// Lay out a width×height frame: header lines (wrapped to the width) and footer. Needs
  /// imgui inside begin_frame() with font_sizes(height).
  Overlay(ImguiLayer& imgui, int width, int height, const OverlayText& text);
  /// Font sizes the overlay of a frame of `height` px uses.
  static std::vector<float> font_sizes(int height);

  /// The part of the frame left for the particles.
  Viewport body() const { return body_; }
  float font_px() const { return font_px_; }
  float line_px() const { return line_px_; }

  void draw_header(ImDrawList* list) const;
  void draw_colour_bar(ImDrawList* list, const ValueRange& range, const ColormapLut& lut) const;
  /// Lines of text at the top-left of `area` (viewport labels in side-by-side frames).
  void draw_lines(ImDrawList* list, const Viewport& area, const std::vector<std::string>& lines) const;
  /// Wrap `items` into lines no wider than `width` px, joined by `separator`.
  std::vector<std::string> wrap(const std::vector<std::string>& items, float width,
                                const std::string& separator) const;

 private:
  float text_width(const std::string& s) const;

  ImguiLayer& imgui_;
  int width_, height_;
  float font_px_, line_px_, pad_px_;
  std::vector<std::string> header_lines_;
  std::string time_;
  std::string bar_title_;
  bool bar_title_beside_ = true;  // else above the bar (narrow frames)
  Viewport header_, body_, footer_;
};

}  // namespace overtop::render
