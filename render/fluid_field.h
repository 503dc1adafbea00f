#pragma once
// The "fluid" style's off-screen texture: fluid particles splatted on the CPU into a grid of
// texels over the part of the frame the water covers, which FluidLayer then resolves on the GPU
// path into a continuous body with a free-surface line.
//
// Each texel holds four 8-bit channels:
//   r: body coverage Σφ/S, the kernel sum of the particles around the texel over its value S
//      inside a still lattice, clamped to 1. The free surface is its 0.5 iso-line: about dr0/2
//      beyond the outermost row, where a particle disc would end.
//   g: t·r, t the colour position of the particles' field values (range_position, in [0, 1]),
//      kernel-weighted; the resolve divides by r after filtering, so colours stay right up to
//      the surface.
//   b: drop coverage, the largest of each particle's own disc (radius as in the particles style)
//      at 0.5, so that a detached particle, whose kernel sum is below half a lattice's, is still
//      drawn as a drop.
//   a: wall proximity (within dr0 of a wall or paddle particle), where the water's edge is its
//      contact with the wall and gets no free-surface line.
// φ is the Wendland C2 shape (1 − q)⁴(1 + 4q) with support 2·dr0 (Wendland 1995), smooth
// enough that bilinear filtering of the texels gives a smooth iso-line. Texels are dr0/2 wide
// on screen (never under a pixel), so the cost per particle stays the same at any zoom.
#include <cstdint>
#include <vector>

#include "render/render_spec.h"
#include "render/view_transform.h"
#include "solver/snapshot.h"

namespace overtop::render {

class FluidField {
 public:
  /// Splat the fluid particles of `snapshot` seen through `view` (clipped to view.area()).
  /// Particles whose value is NaN or Inf are left out (FrameRenderer marks them).
  void splat(const solver::Snapshot& snapshot, solver::Field field, const ValueRange& range,
             const ViewTransform& view);

  int width() const { return width_; }    ///< texels; 0 when no water is in view
  int height() const { return height_; }
  float texel_px() const { return texel_px_; }
  /// Frame pixel of the grid's top-left corner.
  float x0() const { return x0_; }
  float y0() const { return y0_; }
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }  ///< rows top-down

 private:
  int width_ = 0, height_ = 0;
  float texel_px_ = 1.0f, x0_ = 0.0f, y0_ = 0.0f;
  std::vector<float> sum_, sum_t_, drop_, wall_;  // accumulators, reused between frames
  std::vector<std::uint8_t> rgba_;
};

}  // namespace overtop::render
