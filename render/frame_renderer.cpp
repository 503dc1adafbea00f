#include "render/gl_api.h"

#include "render/frame_renderer.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/chart_strip.h"
#include "render/colormap.h"
#include "render/fluid_field.h"
#include "render/fluid_layer.h"
#include "render/follow_camera.h"
#include "render/frame_texture.h"
#include "render/gl_context.h"
#include "render/imgui_layer.h"
#include "render/overlay.h"
#include "render/particle_layer.h"
#include "render/probe_readout.h"
#include "render/raster.h"
#include "render/split_layout.h"
#include "render/view_transform.h"
#include "render/wall_layer.h"

namespace overtop::render {

namespace {

constexpr Rgba8 kBackground{255, 255, 255, 255};
// The domain rectangle in a light grey, so that its extent shows and the white-ish middle of
// the diverging map stays distinguishable from empty space.
constexpr Rgba8 kDomainBackground{236, 236, 236, 255};

void check_snapshot(const solver::Snapshot& s) {
  const std::size_t n = s.size();
  if (s.y.size() != n || s.kind.size() != n)
    throw std::runtime_error("snapshot arrays disagree: " + std::to_string(n) + " x, " +
                             std::to_string(s.y.size()) + " y, " + std::to_string(s.kind.size()) + " kinds");
  if (!(s.dr0 > 0.0f)) throw std::runtime_error("snapshot dr0 must be > 0, found " + std::to_string(s.dr0));
}

void check_size(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("frame size must be positive, found " + std::to_string(width) + "x" +
                             std::to_string(height));
}

std::string sv_text(bool on) { return on ? "surface viscosity on" : "surface viscosity off"; }

std::vector<std::string> probe_items(const solver::Snapshot& s) { return probe_readouts(s.probes); }

// A paddle particle inside the region in view (the camera on the structure leaves it out).
bool shows_paddle(const solver::Snapshot& s, const Region& shown) {
  const float r = 0.5f * s.dr0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == solver::ParticleKind::Paddle && s.x[i] + r > shown.min[0] && s.x[i] - r < shown.max[0] &&
        s.y[i] + r > shown.min[1] && s.y[i] - r < shown.max[1])
      return true;
  return false;
}

// What the colours that are not the colour map's mean: only what the frame shows.
std::vector<LegendEntry> legend_for(const solver::Snapshot& s, const RenderSpec& spec, const Region& shown) {
  std::vector<LegendEntry> legend{{"wall", kWallColour, false}};
  if (shows_paddle(s, shown)) legend.push_back({"paddle", kPaddleColour, false});
  if (spec.style == DrawStyle::Fluid) {
    const Rgba8 mid = colormap_lut(spec.colormap).at(0.5f);
    auto shade = [](std::uint8_t c) { return static_cast<std::uint8_t>(c * kSurfaceLineShade); };
    legend.push_back({"free surface", {shade(mid.r), shade(mid.g), shade(mid.b), 255}, true});
  }
  return legend;
}

// What the view fits: the domain, grown to hold every wall particle (the solver puts wall
// layers outside the fluid domain, and a bed hidden under the colour bar looks like no bed).
// Fixed walls only, so that a moving paddle cannot make the view jitter between frames.
struct Bounds {
  std::array<float, 2> min, max;
};

Bounds view_bounds(const solver::Snapshot& s) {
  Bounds b{s.domain_min, s.domain_max};
  const float r = 0.5f * s.dr0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != solver::ParticleKind::Wall) continue;
    b.min[0] = std::min(b.min[0], s.x[i] - r);
    b.min[1] = std::min(b.min[1], s.y[i] - r);
    b.max[0] = std::max(b.max[0], s.x[i] + r);
    b.max[1] = std::max(b.max[1], s.y[i] + r);
  }
  return b;
}

// The front a follow camera is on (m, absolute): the probe's reading, or where it measures from
// while the snapshot has none.
float front_position(const solver::Snapshot& s, const FollowFront& f) {
  for (const solver::ProbeReading& r : s.probes)
    if (r.name == f.probe && r.label == f.column) return f.origin_x + f.direction * static_cast<float>(r.value);
  return f.origin_x;
}

Viewport intersect(const Viewport& a, const Viewport& b) {
  const float x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const float x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
  return {x0, y0, std::max(0.0f, x1 - x0), std::max(0.0f, y1 - y0)};
}

// The free-surface line: 1.5 px at 720p, thicker with the text on larger frames.
float surface_line_px(int height) { return std::max(1.5f, 0.08f * overlay_font_px(height)); }

// Margin around the body when the overlay is off.
float bare_margin(int height) { return std::round(overlay_font_px(height) * 0.5f); }

}  // namespace

struct FrameRenderer::Impl {
  GlContext gl;
  FrameTexture texture;
  ImguiLayer imgui;
  Frame canvas;
  ParticleLayer particles;
  WallLayer walls;
  std::vector<FluidField> fluid_fields;  // one per viewport, reused
  std::vector<FollowCamera> follow;      // one per viewport, for a spec with `follow`
  FluidLayer fluid;
  // The GUI's: its own texture (the window is another size than the scene, and a texture of a
  // new size is reallocated) and ImGui context; last, so they go before the GL context.
  std::unique_ptr<FrameTexture> window_texture;
  Frame window_canvas;
  std::unique_ptr<ImguiLayer> panels;

  Impl(int width, int height) : gl(width, height), texture(), imgui(), fluid() {}

  // The camera of viewport k: the spec's region, a window following the front, or the whole
  // domain and its walls.
  Region scene_region(const solver::Snapshot& s, const RenderSpec& spec, std::size_t k) {
    if (spec.view) return *spec.view;
    const Bounds b = view_bounds(s);
    const Region whole{b.min, b.max};
    if (!spec.follow) return whole;
    while (follow.size() <= k) follow.emplace_back(*spec.follow);
    follow[k].set_spec(*spec.follow);  // the GUI changes it between frames
    return follow[k].update(s.time, front_position(s, *spec.follow), whole);
  }

  // The CPU part of a viewport: background and walls into the canvas, and either the particles
  // too or, in the fluid style, the water splatted into `field` for the GPU pass.
  void draw_snapshot(const solver::Snapshot& s, const RenderSpec& spec, const ViewTransform& view,
                     FluidField& field) {
    fill_rect(canvas, intersect(view.to_pixel_rect(s.domain_min, s.domain_max), view.area()), kDomainBackground);
    const bool fluid_style = spec.style == DrawStyle::Fluid;
    walls.draw_particles(s, view, canvas, fluid_style);
    if (fluid_style) {
      particles.draw_invalid(s, spec.field, spec.range, view, canvas);
      field.splat(s, spec.field, spec.range, view);
    } else {
      particles.draw(s, spec.field, colormap_lut(spec.colormap), spec.range, view, canvas);
    }
    walls.draw_outlines(s, view, canvas);
  }
};

FrameRenderer::FrameRenderer(int width, int height) {
  check_size(width, height);
  impl_ = std::make_unique<Impl>(width, height);
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::draw(const solver::Snapshot& snapshot, const RenderSpec& spec,
                         const OverlayInfo& info, Frame& out, const ChartStrip* strip) {
  draw_side_by_side({&snapshot}, spec, {info}, out, strip);
}

void FrameRenderer::draw_side_by_side(const std::vector<const solver::Snapshot*>& snapshots,
                                      const RenderSpec& spec, const std::vector<OverlayInfo>& infos,
                                      Frame& out, const ChartStrip* strip) {
  check_size(spec.width, spec.height);
  if (snapshots.empty() || snapshots.size() != infos.size())
    throw std::runtime_error("draw_side_by_side: " + std::to_string(snapshots.size()) + " snapshots and " +
                             std::to_string(infos.size()) + " labels; need as many of each, at least one");
  for (const auto* s : snapshots) {
    if (!s) throw std::runtime_error("draw_side_by_side: null snapshot");
    check_snapshot(*s);
  }
  const int w = spec.width, h = spec.height;
  const bool single = snapshots.size() == 1;
  Impl& m = *impl_;
  m.gl.make_current(w, h);
  m.canvas.resize(w, h);
  fill_rect(m.canvas, {0, 0, static_cast<float>(w), static_cast<float>(h)}, kBackground);

  const std::size_t n = snapshots.size();
  std::vector<Region> scenes;
  for (std::size_t k = 0; k < n; ++k) scenes.push_back(m.scene_region(*snapshots[k], spec, k));

  ImDrawList* list = nullptr;
  std::unique_ptr<Overlay> overlay;
  Viewport body;
  const bool charts = strip && !strip->series.empty();
  if (spec.overlay || charts) {
    std::vector<float> fonts = Overlay::font_sizes(h);
    for (float f : chart_strip_font_sizes(h)) fonts.push_back(f);
    list = m.imgui.begin_frame(w, h, fonts);
  }
  if (spec.overlay) {
    OverlayText text;
    const OverlayInfo& first = infos.front();
    if (!first.title.empty()) text.title = {first.title};
    else text.title = {first.case_name, first.scheme};
    if (single && first.title.empty())
      text.title.push_back(first.label.empty() ? sv_text(first.surface_viscosity) : first.label);
    text.time = time_text(snapshots.front()->time);
    if (single) text.probes = probe_items(*snapshots.front());
    text.colour_bar_title = field_label(spec.field);
    text.legend = legend_for(*snapshots.front(), spec, scenes.front());
    text.caption = first.caption;
    overlay = std::make_unique<Overlay>(m.imgui, w, h, text);
    body = overlay->body();
  } else {
    const float margin = bare_margin(h);
    body = {margin, margin, w - 2 * margin, h - 2 * margin};
  }
  // The chart strip takes the bottom of the body, under the scene.
  Viewport strip_area;
  const float strip_h = charts ? chart_strip_height(body.height) : 0.0f;
  if (strip_h > 0.0f) {
    strip_area = {body.x, body.y + body.height - strip_h, body.width, strip_h};
    body.height -= strip_h + bare_margin(h);
  }

  // Viewports: one cell per snapshot, in a row or a column, whichever draws the domains
  // larger, all at one scale and aligned (split_layout.h). In compare frames each cell starts
  // with its label lines.
  std::vector<std::vector<std::string>> labels(n);
  if (!single && overlay)
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<std::string> items{infos[k].label.empty() ? sv_text(infos[k].surface_viscosity)
                                                            : infos[k].label};
      for (auto& p : probe_items(*snapshots[k])) items.push_back(p);
      labels[k] = items;
    }
  auto label_lines = [&](std::size_t k, const Viewport& c) {
    if (!overlay || labels[k].empty()) return std::vector<std::string>{};
    std::vector<std::string> lines = overlay->wrap(labels[k], c.width, "    ");
    for (std::string& line : lines) line = overlay->ellipsize(line, c.width);  // never into the next cell
    return lines;
  };
  const float gap = n > 1 ? bare_margin(h) : 0.0f;
  auto layout = [&](bool in_row) {
    const std::vector<Viewport> cells = split_cells(body, n, in_row, gap);
    std::size_t most = 0;
    for (std::size_t k = 0; k < n; ++k) most = std::max(most, label_lines(k, cells[k]).size());
    const float label_px = overlay ? overlay->line_px() * static_cast<float>(most) : 0.0f;
    return std::pair{cells, split_views(cells, scenes, label_px, in_row)};
  };
  auto [cells, split] = layout(true);
  if (n > 1) {
    auto column = layout(false);
    if (column.second.scale > split.scale) {
      cells = std::move(column.first);
      split = std::move(column.second);
    }
  }
  const std::vector<ViewTransform>& views = split.views;
  m.fluid_fields.resize(std::max(m.fluid_fields.size(), n));
  for (std::size_t k = 0; k < n; ++k) m.draw_snapshot(*snapshots[k], spec, views[k], m.fluid_fields[k]);
  m.texture.draw(m.canvas);
  if (spec.style == DrawStyle::Fluid)
    for (std::size_t k = 0; k < n; ++k)
      m.fluid.draw(m.fluid_fields[k], colormap_lut(spec.colormap), w, h, views[k].area(), surface_line_px(h));

  if (overlay) {
    overlay->draw_header(list);
    // Labels sit right above the drawn domain, left-aligned with it, but moved left as far as
    // the longest line needs to stay in its cell (a camera region narrower than the cell
    // centres the scene in it); stacked cells share the leftmost of those edges.
    const bool stacked = n > 1 && cells[0].x == cells[1].x;
    std::vector<float> label_x(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Viewport& area = split.areas[k];
      const Viewport shown = intersect(views[k].domain_rect(), area);
      float widest = 0.0f;
      for (const std::string& line : label_lines(k, cells[k])) widest = std::max(widest, overlay->text_width(line));
      label_x[k] = std::max(area.x, std::min(shown.x, area.x + area.width - widest));
    }
    if (stacked) std::fill(label_x.begin(), label_x.end(), *std::min_element(label_x.begin(), label_x.end()));
    for (std::size_t k = 0; k < n; ++k) {
      const Viewport& area = split.areas[k];
      const ViewTransform& view = views[k];
      const Viewport shown = intersect(view.domain_rect(), area);  // the labels sit on what is fitted
      const auto lines = label_lines(k, cells[k]);
      const float lines_h = overlay->line_px() * lines.size();
      const float x = label_x[k];
      overlay->draw_lines(list, {x, shown.y - lines_h, area.x + area.width - x, lines_h}, lines);
      overlay->draw_scale_bar(list, view, intersect(view.to_pixel_rect(snapshots[k]->domain_min, snapshots[k]->domain_max), area));
    }
    overlay->draw_footer(list, spec.range, colormap_lut(spec.colormap));
  }
  if (strip_h > 0.0f) draw_chart_strip(m.imgui, list, *strip, snapshots.front()->time, strip_area, h);
  if (list) m.imgui.end_frame();
  m.gl.read(out);
}

void FrameRenderer::draw_chart(const ChartSpec& spec, int width, int height, Frame& out) {
  check_size(width, height);
  Impl& m = *impl_;
  m.gl.make_current(width, height);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImDrawList* list = m.imgui.begin_frame(width, height, chart_font_sizes(width, height));
  render::draw_chart(m.imgui, list, spec, width, height);
  m.imgui.end_frame();
  m.gl.read(out);
}

ImguiLayer& FrameRenderer::panels() {
  Impl& m = *impl_;
  if (!m.panels) {
    m.gl.make_current(std::max(1, m.gl.width()), std::max(1, m.gl.height()));
    m.window_texture = std::make_unique<FrameTexture>();
    m.panels = std::make_unique<ImguiLayer>();
  }
  return *m.panels;
}

void FrameRenderer::draw_with_panels(const Frame& scene, int x, int y, int width, int height, Frame& out) {
  check_size(width, height);
  Impl& m = *impl_;
  if (!m.panels) throw std::logic_error("FrameRenderer::draw_with_panels before panels().begin_frame()");
  m.gl.make_current(width, height);
  Frame& canvas = m.window_canvas;
  canvas.resize(width, height);
  fill_rect(canvas, {0, 0, static_cast<float>(width), static_cast<float>(height)}, kBackground);
  // The scene is already a finished frame: copy its rows, clipped to the window.
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width, x + scene.width), y1 = std::min(height, y + scene.height);
  if (x1 > x0)
    for (int row = y0; row < y1; ++row)
      std::memcpy(canvas.row(row) + static_cast<std::size_t>(x0) * 4,
                  scene.row(row - y) + static_cast<std::size_t>(x0 - x) * 4, static_cast<std::size_t>(x1 - x0) * 4);
  m.window_texture->draw(canvas);
  m.panels->end_frame();
  m.gl.read(out);
}

}  // namespace overtop::render
