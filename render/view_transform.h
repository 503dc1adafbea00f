#pragma once
// Maps the simulation domain (metres, y up) into a pixel rectangle of the frame (y down),
// with one scale for both axes so that circles stay circles and slopes keep their angle.
#include <algorithm>
#include <array>

namespace overtop::render {

/// Pixel rectangle in a frame, origin at the top-left corner.
struct Viewport {
  float x = 0, y = 0, width = 0, height = 0;
};

class ViewTransform {
 public:
  /// Fit [domain_min, domain_max] into `area`, centred, aspect kept.
  ViewTransform(std::array<float, 2> domain_min, std::array<float, 2> domain_max, Viewport area)
      : min_(domain_min), area_(area) {
    const float dx = domain_max[0] - domain_min[0];
    const float dy = domain_max[1] - domain_min[1];
    const float sx = dx > 0 ? area.width / dx : 0.0f;
    const float sy = dy > 0 ? area.height / dy : 0.0f;
    scale_ = (sx > 0 && sy > 0) ? std::min(sx, sy) : std::max({sx, sy, 1.0f});
    offset_x_ = area.x + 0.5f * (area.width - scale_ * std::max(dx, 0.0f));
    offset_y_ = area.y + 0.5f * (area.height + scale_ * std::max(dy, 0.0f));
    fitted_ = {offset_x_, offset_y_ - scale_ * std::max(dy, 0.0f), scale_ * std::max(dx, 0.0f),
               scale_ * std::max(dy, 0.0f)};
  }

  /// [domain_min, domain_max] at `scale` px/m with domain_min's corner at pixel (left, bottom):
  /// several scenes drawn at one scale (split views).
  static ViewTransform placed(std::array<float, 2> domain_min, std::array<float, 2> domain_max, Viewport area,
                              float scale, float left, float bottom) {
    ViewTransform v(domain_min, domain_max, area);
    v.scale_ = scale;
    v.offset_x_ = left;
    v.offset_y_ = bottom;
    const float w = scale * std::max(domain_max[0] - domain_min[0], 0.0f);
    const float h = scale * std::max(domain_max[1] - domain_min[1], 0.0f);
    v.fitted_ = {left, bottom - h, w, h};
    return v;
  }

  /// Pixels per metre, the same along x and y.
  float scale() const { return scale_; }
  float to_pixel_x(float x) const { return offset_x_ + (x - min_[0]) * scale_; }
  float to_pixel_y(float y) const { return offset_y_ - (y - min_[1]) * scale_; }
  std::array<float, 2> to_pixel(float x, float y) const { return {to_pixel_x(x), to_pixel_y(y)}; }
  /// Where the fitted rectangle lands (inside area()).
  const Viewport& domain_rect() const { return fitted_; }
  /// Where any rectangle [min, max] (m) lands, e.g. the whole domain when a camera region is fitted.
  Viewport to_pixel_rect(std::array<float, 2> min, std::array<float, 2> max) const {
    return {to_pixel_x(min[0]), to_pixel_y(max[1]), (max[0] - min[0]) * scale_, (max[1] - min[1]) * scale_};
  }
  /// The rectangle given; drawing is clipped to it.
  const Viewport& area() const { return area_; }

 private:
  std::array<float, 2> min_;
  Viewport area_;
  Viewport fitted_;
  float scale_ = 1.0f;
  float offset_x_ = 0.0f;
  float offset_y_ = 0.0f;
};

}  // namespace overtop::render
