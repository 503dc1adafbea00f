#include "render/wall_layer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/particle_layer.h"
#include "render/raster.h"

namespace overtop::render {

namespace {

// Unit direction of the wall polyline segment nearest to (x, y) (m); along x when there is none.
std::array<float, 2> wall_direction(const solver::Snapshot& s, float x, float y) {
  std::array<float, 2> best{1.0f, 0.0f};
  float best_d2 = 1e30f;
  for (const auto& line : s.walls)
    for (std::size_t k = 1; k < line.size(); ++k) {
      const float ax = line[k - 1][0], ay = line[k - 1][1];
      const float ex = line[k][0] - ax, ey = line[k][1] - ay;
      const float len2 = ex * ex + ey * ey;
      if (len2 <= 0.0f) continue;
      const float t = std::clamp(((x - ax) * ex + (y - ay) * ey) / len2, 0.0f, 1.0f);
      const float dx = x - ax - t * ex, dy = y - ay - t * ey;
      const float d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        const float len = std::sqrt(len2);
        best = {ex / len, ey / len};
      }
    }
  return best;
}

}  // namespace

void WallLayer::draw_particles(const solver::Snapshot& snapshot, const ViewTransform& view,
                               Frame& canvas, bool solid) const {
  const float radius = particle_radius_px(snapshot.dr0, view);
  const float side = snapshot.dr0 * view.scale();
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    const solver::ParticleKind kind = snapshot.kind[i];
    if (kind == solver::ParticleKind::Fluid) continue;
    const Rgba8 colour = kind == solver::ParticleKind::Paddle ? kPaddleColour : kWallColour;
    const float cx = view.to_pixel_x(snapshot.x[i]), cy = view.to_pixel_y(snapshot.y[i]);
    if (!solid || side < 2.0f) {
      splat_disc(canvas, view.area(), cx, cy, solid ? std::max(radius, 0.75f * side) : radius, colour);
      continue;
    }
    // Solid: a dr0 × dr0 square tile turned along the nearest wall line, so the layers close
    // up without gaps, the wall face stays flush with its line instead of scalloped by discs,
    // and a wall's end is square (round-capped tiles scalloped corners and ends). Half a pixel
    // more each way: where four tiles meet, each then covers the corner pixel fully (with a
    // quarter pixel, four 3/4 blends left a seam a grey level light).
    const std::array<float, 2> t = wall_direction(snapshot, snapshot.x[i], snapshot.y[i]);
    fill_square(canvas, view.area(), cx, cy, side + 1.0f, t[0], -t[1], colour);  // pixel y points down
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
