#include "render/fluid_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "render/colormap.h"
#include "render/particle_layer.h"

namespace overtop::render {

namespace {

// φ(q) = (1 − q)⁴(1 + 4q) tabulated over q² in [0, 1], so the inner loop needs no square root.
constexpr int kTableSize = 512;
const std::array<float, kTableSize + 1>& shape_table() {
  static const std::array<float, kTableSize + 1> table = [] {
    std::array<float, kTableSize + 1> t{};
    for (int k = 0; k <= kTableSize; ++k) {
      const double q = std::sqrt(static_cast<double>(k) / kTableSize);
      t[k] = static_cast<float>(std::pow(1.0 - q, 4) * (1.0 + 4.0 * q));
    }
    return t;
  }();
  return table;
}

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

void FluidField::splat(const solver::Snapshot& snapshot, solver::Field field, const ValueRange& range,
                       const ViewTransform& view) {
  const std::vector<float>& values = snapshot.field(field);
  const std::size_t n = snapshot.size();
  if (values.size() != n)
    throw std::runtime_error(std::string("snapshot has no '") + solver::field_name(field) + "' values for its " +
                             std::to_string(n) + " particles");
  width_ = height_ = 0;
  const float dr0_px = snapshot.dr0 * view.scale();
  // dr0/2 per texel: a drop (radius dr0/2) is then a texel wide, the least that bilinear
  // filtering draws as a round dot wherever it falls; at 0.75 dr0 (measured 1.3 ms less splat
  // at 20 000 particles) drops came out as slivers.
  texel_px_ = std::max(1.0f, 0.5f * dr0_px);
  const float dr0_t = dr0_px / texel_px_;
  // Support in texels: 2·dr0, at least 1.5 texels so that bilinear filtering has a shape to
  // interpolate when particles are smaller than a pixel.
  const float support = std::max(2.0f * dr0_t, 1.5f);
  const float support2 = support * support;
  // S: Σφ at a point inside a square lattice of spacing dr0, the integral of φ over the plane
  // (π R²/7 for Wendland C2 in 2D) per lattice cell.
  const float bulk = std::numbers::pi_v<float> * support2 / (7.0f * dr0_t * dr0_t);
  const float drop_r = particle_radius_px(snapshot.dr0, view) / texel_px_;
  const float wall_r = std::max(dr0_t, 1.0f);

  float min_x = 1e30f, min_y = 1e30f, max_x = -1e30f, max_y = -1e30f;
  for (std::size_t i = 0; i < n; ++i) {
    if (snapshot.kind[i] != solver::ParticleKind::Fluid) continue;
    const float px = view.to_pixel_x(snapshot.x[i]), py = view.to_pixel_y(snapshot.y[i]);
    min_x = std::min(min_x, px), max_x = std::max(max_x, px);
    min_y = std::min(min_y, py), max_y = std::max(max_y, py);
  }
  const Viewport& area = view.area();
  const float reach = (std::max(support, drop_r) + 1.0f) * texel_px_;
  const float gx0 = std::max(area.x, min_x - reach), gx1 = std::min(area.x + area.width, max_x + reach);
  const float gy0 = std::max(area.y, min_y - reach), gy1 = std::min(area.y + area.height, max_y + reach);
  if (!(gx1 > gx0 && gy1 > gy0)) return;
  x0_ = std::floor(gx0);
  y0_ = std::floor(gy0);
  width_ = static_cast<int>(std::ceil((gx1 - x0_) / texel_px_));
  height_ = static_cast<int>(std::ceil((gy1 - y0_) / texel_px_));
  const std::size_t texels = static_cast<std::size_t>(width_) * height_;
  sum_.assign(texels, 0.0f);
  sum_t_.assign(texels, 0.0f);
  drop_.assign(texels, 0.0f);
  wall_.assign(texels, 0.0f);

  // Texel (j, k) has its centre at grid coordinates (j, k) once a position is shifted by half
  // a texel; a particle touches the texels within `radius` of it.
  auto for_texels = [&](std::size_t i, float radius, auto&& fn) {
    const float u = (view.to_pixel_x(snapshot.x[i]) - x0_) / texel_px_ - 0.5f;
    const float v = (view.to_pixel_y(snapshot.y[i]) - y0_) / texel_px_ - 0.5f;
    const int j0 = std::max(0, static_cast<int>(std::ceil(u - radius)));
    const int j1 = std::min(width_ - 1, static_cast<int>(std::floor(u + radius)));
    const int k0 = std::max(0, static_cast<int>(std::ceil(v - radius)));
    const int k1 = std::min(height_ - 1, static_cast<int>(std::floor(v + radius)));
    for (int k = k0; k <= k1; ++k) {
      const float dy = static_cast<float>(k) - v;
      const std::size_t row = static_cast<std::size_t>(k) * width_;
      for (int j = j0; j <= j1; ++j) {
        const float dx = static_cast<float>(j) - u;
        fn(row + j, dx * dx + dy * dy);
      }
    }
  };
  // Coverage of a disc of radius r at squared distance d2, linear across one texel around the
  // edge: (r² − d²)/(2r) ≈ r − d near d = r, without a square root.
  auto disc = [](float r, float d2) { return std::clamp(0.5f + (r * r - d2) / (2.0f * r), 0.0f, 1.0f); };

  const auto& table = shape_table();
  const float to_index = kTableSize / support2;
  const float drop_reach = drop_r + 1.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const solver::ParticleKind kind = snapshot.kind[i];
    if (kind != solver::ParticleKind::Fluid) {
      for_texels(i, wall_r + 1.0f, [&](std::size_t at, float d2) { wall_[at] = std::max(wall_[at], disc(wall_r, d2)); });
      continue;
    }
    const float t = range_position(values[i], range);
    if (!std::isfinite(t)) continue;
    const float tc = std::clamp(t, 0.0f, 1.0f);
    // The kernel over its square without a branch: φ(1) = 0 is the table's last entry, so an
    // index clamped to it adds nothing outside the support (the loop vectorises); the drop
    // over its own smaller square.
    for_texels(i, support, [&](std::size_t at, float d2) {
      const float phi = table[std::min(static_cast<int>(d2 * to_index), kTableSize)];
      sum_[at] += phi;
      sum_t_[at] += phi * tc;
    });
    for_texels(i, drop_reach, [&](std::size_t at, float d2) {
      if (d2 < drop_reach * drop_reach) drop_[at] = std::max(drop_[at], disc(drop_r, d2));
    });
  }

  rgba_.resize(texels * 4);
  for (std::size_t at = 0; at < texels; ++at) {
    const float r = std::min(sum_[at] / bulk, 1.0f);
    const float t = sum_[at] > 0.0f ? sum_t_[at] / sum_[at] : 0.0f;
    std::uint8_t* p = rgba_.data() + at * 4;
    p[0] = to_byte(r);
    p[1] = to_byte(t * r);
    p[2] = to_byte(drop_[at]);
    p[3] = to_byte(wall_[at]);
  }
}

}  // namespace overtop::render
