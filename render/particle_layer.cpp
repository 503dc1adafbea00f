#include "render/particle_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/raster.h"

namespace overtop::render {

float particle_radius_px(float dr0, const ViewTransform& view) {
  // Below about a pixel per particle, discs of exactly dr0 leave sub-pixel gaps that beat
  // against the pixel grid (moiré). 0.8 px covers every pixel of a lattice up to 1.1 px apart.
  return std::max(0.5f * dr0 * view.scale(), 0.8f);
}

void ParticleLayer::draw(const solver::Snapshot& snapshot, solver::Field field,
                         const ColormapLut& lut, const ValueRange& range, const ViewTransform& view,
                         Frame& canvas) const {
  const std::vector<float>& values = snapshot.field(field);
  const std::size_t n = snapshot.size();
  if (values.size() != n)
    throw std::runtime_error(std::string("snapshot has no '") + solver::field_name(field) +
                             "' values for its " + std::to_string(n) + " particles");
  const float radius = particle_radius_px(snapshot.dr0, view);
  for (std::size_t i = 0; i < n; ++i) {
    if (snapshot.kind[i] != solver::ParticleKind::Fluid) continue;
    const Rgba8 colour = lut.at(range_position(values[i], range));
    splat_disc(canvas, view.area(), view.to_pixel_x(snapshot.x[i]), view.to_pixel_y(snapshot.y[i]),
               radius, colour);
  }
}

void ParticleLayer::draw_invalid(const solver::Snapshot& snapshot, solver::Field field, const ValueRange& range,
                                 const ViewTransform& view, Frame& canvas) const {
  const std::vector<float>& values = snapshot.field(field);
  if (values.size() != snapshot.size()) return;  // draw() and FluidField::splat() say why
  const float radius = particle_radius_px(snapshot.dr0, view);
  for (std::size_t i = 0; i < snapshot.size(); ++i)
    if (snapshot.kind[i] == solver::ParticleKind::Fluid && !std::isfinite(range_position(values[i], range)))
      splat_disc(canvas, view.area(), view.to_pixel_x(snapshot.x[i]), view.to_pixel_y(snapshot.y[i]), radius,
                 kInvalidValueColour);
}

}  // namespace overtop::render
