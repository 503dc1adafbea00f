#pragma once
// What the frame says besides the particles (DESIGN §3): a header with the title (case,
// scheme, surface viscosity on/off), simulated time and the probes' named read-outs; a footer
// with the colour bar (ticks, field name and unit), a legend of the other colours and a caption.
// The overlay takes its own bands of the frame, so it never hides particles, and it gives up
// what does not fit (probe rows, legend, caption) before it takes more than a third of a frame:
// at 320×180 the flume is still most of the picture. Sizes scale with the frame height
// (overlay_font_px), legible from 320×180 to 1920×1080.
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
/// "t = 1.250 s".
std::string time_text(double time);

/// A colour that is not the colour map's: a swatch (walls) or a line sample (free surface).
struct LegendEntry {
  std::string label;
  Rgba8 colour;
  bool line = false;
};

/// What the overlay says.
struct OverlayText {
  std::vector<std::string> title;   ///< case, scheme, "surface viscosity on"; joined by " · "
  std::string time;                 ///< right-aligned on the first line
  std::vector<std::string> probes;  ///< probe_readouts(), in a grid under the title
  std::string colour_bar_title;     ///< field_label() of the field shown
  std::vector<LegendEntry> legend;  ///< right of the colour bar, or on a line of its own
  std::string caption;              ///< under the colour bar, at most two lines
};

class Overlay {
 public:
  /// Lay out a width×height frame. Needs imgui inside begin_frame() with font_sizes(height).
  Overlay(ImguiLayer& imgui, int width, int height, const OverlayText& text);
  /// Font sizes the overlay of a frame of `height` px uses.
  static std::vector<float> font_sizes(int height);

  /// The part of the frame left for the scene.
  Viewport body() const { return body_; }
  float font_px() const { return font_px_; }
  float line_px() const { return line_px_; }

  void draw_header(ImDrawList* list) const;
  /// Colour bar, legend and caption.
  void draw_footer(ImDrawList* list, const ValueRange& range, const ColormapLut& lut) const;
  /// Lines of text at the top-left of `area` (viewport labels in side-by-side frames).
  void draw_lines(ImDrawList* list, const Viewport& area, const std::vector<std::string>& lines) const;
  /// Wrap `items` into lines no wider than `width` px, joined by `separator`.
  std::vector<std::string> wrap(const std::vector<std::string>& items, float width,
                                const std::string& separator) const;
  /// `s`, cut to `width` px with "…" when longer.
  std::string ellipsize(const std::string& s, float width) const;
  /// A scale bar of a round length (1, 2 or 5 × 10^k m) at the top-left of `shown` (the
  /// visible part of the domain, pixels), about a fifth of its width, on a white plate so it
  /// reads over water and walls.
  void draw_scale_bar(ImDrawList* list, const ViewTransform& view, const Viewport& shown) const;
  /// Width of `s` in px at the overlay's font.
  float text_width(const std::string& s) const;

 private:
  float legend_width() const;

  ImguiLayer& imgui_;
  int width_, height_;
  float font_px_, line_px_, pad_px_;
  std::vector<std::string> title_lines_;
  std::string time_;
  std::vector<std::string> probe_cells_;  // shown, in row-major order
  int probe_columns_ = 1;
  std::vector<float> probe_column_x_;  // left edge of each column
  std::string bar_title_;
  bool bar_title_beside_ = true;  // else above the bar (narrow frames)
  std::vector<LegendEntry> legend_;
  bool legend_beside_ = true;  // else on a line of its own under the ticks
  std::vector<std::string> caption_lines_;
  Viewport header_, body_, footer_;
};

}  // namespace overtop::render
