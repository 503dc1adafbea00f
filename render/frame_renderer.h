#pragma once
// Draws snapshots (one, or several side by side for `compare`) and charts into Frames.
//
// Threading: the renderer owns the OSMesa context and the ImGui context, so it is constructed,
// used and destroyed on one thread, the render thread (DESIGN §5). Per frame: walls and fluid
// particles are splatted on the CPU into a canvas (particle_layer.h says why), the canvas is
// drawn as one texture; in the fluid style the water is splatted into a smaller texture instead
// and resolved over the canvas by a shader (fluid_field.h, fluid_layer.h); ImGui draws the
// overlay over it, and the buffer is read back.
#include <memory>
#include <vector>

#include "render/chart.h"
#include "render/chart_strip.h"
#include "render/frame.h"
#include "render/render_spec.h"
#include "solver/snapshot.h"

namespace overtop::render {

class ImguiLayer;

class FrameRenderer {
 public:
  /// Creates the GL context (buffer width×height, grown as later frames need) and ImGui.
  /// Throws std::runtime_error with a clear message on failure.
  FrameRenderer(int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// One snapshot at spec.width×spec.height, coloured by spec.field through spec.colormap and
  /// the fixed spec.range; overlay when spec.overlay; `strip`'s charts under the scene when given.
  void draw(const solver::Snapshot& snapshot, const RenderSpec& spec, const OverlayInfo& info, Frame& out,
            const ChartStrip* strip = nullptr);
  /// Several snapshots in one frame with one shared spec and range; each viewport carries its
  /// info's label (or "surface viscosity on/off"). Viewports go side by side, or stacked when
  /// that gives the domains a larger scale (long flumes).
  void draw_side_by_side(const std::vector<const solver::Snapshot*>& snapshots, const RenderSpec& spec,
                         const std::vector<OverlayInfo>& infos, Frame& out, const ChartStrip* strip = nullptr);
  /// A chart of width×height through the same context.
  void draw_chart(const ChartSpec& spec, int width, int height, Frame& out);

  /// The GUI's panels: a second ImGui context on this renderer's GL context, made on first use
  /// (DESIGN §3: the panels and the recorded overlay are two contexts switched on this thread).
  ImguiLayer& panels();
  /// The GUI's window frame, width×height: `scene` (a frame drawn above) copied to (x, y) on
  /// the background, then the panels' ImGui frame — begun with panels().begin_frame() — drawn
  /// over it and ended; read back into `out`. One drawing path: the window shows `out`.
  void draw_with_panels(const Frame& scene, int x, int y, int width, int height, Frame& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overtop::render
