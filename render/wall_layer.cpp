#include "render/wall_layer.h"

#include <algorithm>

#include "render/particle_layer.h"
#include "render/raster.h"

namespace overtop::render {

void WallLayer::draw_particles(const solver::Snapshot& snapshot, const ViewTransform& view,
                               Frame& canvas, bool solid) const {
  // 0.75 dr0 covers the whole square lattice (its diagonal half-gap is 0.71 dr0).
  const float radius = solid ? std::max(0.75f * snapshot.dr0 * view.scale(), 0.8f)
                             : particle_radius_px(snapshot.dr0, view);
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    const solver::ParticleKind kind = snapshot.kind[i];
    if (kind == solver::ParticleKind::Fluid) continue;
    splat_disc(canvas, view.area(), view.to_pixel_x(snapshot.x[i]), view.to_pixel_y(snapshot.y[i]),
               radius, kind == solver::ParticleKind::Paddle ? kPaddleColour : kWallColour);
  }
}

void WallLayer::draw_outlines(const solver::Snapshot& snapshot, const ViewTransform& view,
                              Frame& canvas) const {
  // A fifth of a particle, at least 1 px: visible, but thinner than the first fluid row.
  const float width = std::max(1.0f, 0.2f * snapshot.dr0 * view.scale());
  for (const auto& line : snapshot.walls) {
    for (std::size_t k = 1; k < line.size(); ++k) {
      const auto a = view.to_pixel(line[k - 1][0], line[k - 1][1]);
      const auto b = view.to_pixel(line[k][0], line[k][1]);
      draw_segment(canvas, view.area(), a[0], a[1], b[0], b[1], width, kWallLineColour);
    }
  }
}

}  // namespace overtop::render
