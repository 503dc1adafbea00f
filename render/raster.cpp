#include "render/raster.h"

#include <algorithm>
#include <cmath>

namespace overtop::render {

namespace {

struct PixelBox {
  int x0, y0, x1, y1;  // inclusive; empty when x1 < x0 or y1 < y0
};

// Pixels whose centres can be touched by a shape with bounds [lo, hi], inside clip and frame.
PixelBox pixel_box(const Frame& canvas, const Viewport& clip, float lo_x, float lo_y, float hi_x,
                   float hi_y) {
  const float cx0 = std::max(clip.x, 0.0f), cy0 = std::max(clip.y, 0.0f);
  const float cx1 = std::min(clip.x + clip.width, static_cast<float>(canvas.width));
  const float cy1 = std::min(clip.y + clip.height, static_cast<float>(canvas.height));
  PixelBox b;
  b.x0 = static_cast<int>(std::floor(std::max(lo_x, cx0)));
  b.y0 = static_cast<int>(std::floor(std::max(lo_y, cy0)));
  b.x1 = static_cast<int>(std::ceil(std::min(hi_x, cx1))) - 1;
  b.y1 = static_cast<int>(std::ceil(std::min(hi_y, cy1))) - 1;
  return b;
}

// p += (c − p)·a with a in [0, 256] (integer blend: exact at a = 0 and a = 256).
inline void blend(std::uint8_t* p, Rgba8 c, int a) {
  p[0] = static_cast<std::uint8_t>(p[0] + (((c.r - p[0]) * a) >> 8));
  p[1] = static_cast<std::uint8_t>(p[1] + (((c.g - p[1]) * a) >> 8));
  p[2] = static_cast<std::uint8_t>(p[2] + (((c.b - p[2]) * a) >> 8));
  p[3] = 255;
}

inline int coverage_256(float coverage) {
  return static_cast<int>(std::clamp(coverage, 0.0f, 1.0f) * 256.0f);
}

}  // namespace

void fill_rect(Frame& canvas, const Viewport& rect, Rgba8 colour) {
  const PixelBox b = pixel_box(canvas, rect, rect.x, rect.y, rect.x + rect.width, rect.y + rect.height);
  for (int y = b.y0; y <= b.y1; ++y) {
    std::uint8_t* p = canvas.row(y) + static_cast<std::size_t>(b.x0) * 4;
    for (int x = b.x0; x <= b.x1; ++x, p += 4) {
      p[0] = colour.r;
      p[1] = colour.g;
      p[2] = colour.b;
      p[3] = colour.a;
    }
  }
}

void splat_disc(Frame& canvas, const Viewport& clip, float cx, float cy, float radius, Rgba8 colour) {
  const float reach = radius + 0.5f;
  const PixelBox b = pixel_box(canvas, clip, cx - reach, cy - reach, cx + reach, cy + reach);
  // Coverage = radius + 0.5 − distance, clamped: the exact area for a straight edge crossing a
  // pixel. Squared-distance tests skip the square root for fully inside and outside pixels.
  const float inner = std::max(radius - 0.5f, 0.0f);
  const float inner2 = inner * inner, outer2 = reach * reach;
  for (int y = b.y0; y <= b.y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - cy;
    std::uint8_t* p = canvas.row(y) + static_cast<std::size_t>(b.x0) * 4;
    for (int x = b.x0; x <= b.x1; ++x, p += 4) {
      const float dx = static_cast<float>(x) + 0.5f - cx;
      const float d2 = dx * dx + dy * dy;
      if (d2 >= outer2) continue;
      const int a = d2 <= inner2 ? 256 : coverage_256(reach - std::sqrt(d2));
      blend(p, colour, a);
    }
  }
}

void draw_segment(Frame& canvas, const Viewport& clip, float x0, float y0, float x1, float y1,
                  float width, Rgba8 colour) {
  const float half = 0.5f * width, reach = half + 0.5f;
  const PixelBox b = pixel_box(canvas, clip, std::min(x0, x1) - reach, std::min(y0, y1) - reach,
                               std::max(x0, x1) + reach, std::max(y0, y1) + reach);
  const float ex = x1 - x0, ey = y1 - y0;
  const float len2 = ex * ex + ey * ey;
  for (int y = b.y0; y <= b.y1; ++y) {
    std::uint8_t* p = canvas.row(y) + static_cast<std::size_t>(b.x0) * 4;
    for (int x = b.x0; x <= b.x1; ++x, p += 4) {
      const float px = static_cast<float>(x) + 0.5f - x0, py = static_cast<float>(y) + 0.5f - y0;
      const float t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0f, 1.0f) : 0.0f;
      const float dx = px - t * ex, dy = py - t * ey;
      const float coverage = reach - std::sqrt(dx * dx + dy * dy);
      if (coverage > 0) blend(p, colour, coverage_256(coverage));
    }
  }
}

void fill_square(Frame& canvas, const Viewport& clip, float cx, float cy, float side, float ux, float uy,
                  Rgba8 colour) {
  const float half = 0.5f * side, reach = half + 0.5f;
  const float extent = reach * (std::abs(ux) + std::abs(uy));  // the rotated square's half box
  const PixelBox b = pixel_box(canvas, clip, cx - extent, cy - extent, cx + extent, cy + extent);
  for (int y = b.y0; y <= b.y1; ++y) {
    std::uint8_t* p = canvas.row(y) + static_cast<std::size_t>(b.x0) * 4;
    for (int x = b.x0; x <= b.x1; ++x, p += 4) {
      const float px = static_cast<float>(x) + 0.5f - cx, py = static_cast<float>(y) + 0.5f - cy;
      const float along = std::abs(px * ux + py * uy), across = std::abs(py * ux - px * uy);
      const float coverage = std::min(reach - along, reach - across);
      if (coverage > 0) blend(p, colour, coverage_256(coverage));
    }
  }
}

}  // namespace overtop::render
