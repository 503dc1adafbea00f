#pragma once
// The "fluid" style's resolve pass: draws a FluidField over the frame already in the GL
// framebuffer (the canvas with background and solid walls) as one textured quad. A fragment
// shader turns the filtered coverage into a water body with an anti-aliased edge, colours it
// through the colour map, and draws the free-surface line along the edge's inner side, except
// where the edge is the water's contact with a wall. On the one OSMesa context (DESIGN §3).
#include <memory>

#include "render/colormap.h"
#include "render/fluid_field.h"
#include "render/view_transform.h"

namespace overtop::render {

class ShaderProgram;

/// The free-surface line: the water's own colour darkened to this fraction.
inline constexpr float kSurfaceLineShade = 0.35f;
/// Coverage added next to walls (FluidField's wall channel): water within about dr0 of a wall
/// that has any kernel coverage (over 0.5 − this) is drawn up to it.
inline constexpr float kWallReach = 0.3f;

class FluidLayer {
 public:
  FluidLayer();  ///< needs a current GlContext
  ~FluidLayer();
  FluidLayer(const FluidLayer&) = delete;
  FluidLayer& operator=(const FluidLayer&) = delete;

  /// Blend `field` over the current frame_width×frame_height framebuffer, clipped to `clip`,
  /// coloured through `lut`; the surface line is `line_px` wide.
  void draw(const FluidField& field, const ColormapLut& lut, int frame_width, int frame_height,
            const Viewport& clip, float line_px);

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned field_texture_ = 0, lut_texture_ = 0, vertex_array_ = 0;
  int capacity_w_ = 0, capacity_h_ = 0;  // the field texture grows, never shrinks
  const ColormapLut* lut_ = nullptr;    // the table now in lut_texture_
};

}  // namespace overtop::render
