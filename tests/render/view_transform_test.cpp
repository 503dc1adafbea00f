#include "render/view_transform.h"

#include <gtest/gtest.h>

namespace overtop::render {
namespace {

TEST(ViewTransform, WideDomainFitsWidthAndIsCentredVertically) {
  // 4 m × 1 m into 400 × 300 px: 100 px/m, domain 400 × 100 px, 100 px above and below.
  const ViewTransform v({0, 0}, {4, 1}, {0, 0, 400, 300});
  EXPECT_FLOAT_EQ(v.scale(), 100.0f);
  EXPECT_FLOAT_EQ(v.to_pixel_x(0), 0.0f);
  EXPECT_FLOAT_EQ(v.to_pixel_x(4), 400.0f);
  EXPECT_FLOAT_EQ(v.to_pixel_y(0), 200.0f);  // y up in metres, down in pixels
  EXPECT_FLOAT_EQ(v.to_pixel_y(1), 100.0f);
  EXPECT_FLOAT_EQ(v.domain_rect().y, 100.0f);
  EXPECT_FLOAT_EQ(v.domain_rect().height, 100.0f);
}

TEST(ViewTransform, TallDomainFitsHeightAndKeepsAspect) {
  const ViewTransform v({-1, -1}, {1, 3}, {10, 20, 400, 200});
  EXPECT_FLOAT_EQ(v.scale(), 50.0f);  // 200 px / 4 m
  const Viewport& r = v.domain_rect();
  EXPECT_FLOAT_EQ(r.width / r.height, 2.0f / 4.0f);
  EXPECT_FLOAT_EQ(r.x, 10.0f + 150.0f);
  EXPECT_FLOAT_EQ(v.to_pixel_x(0.0f), 10.0f + 200.0f);
  EXPECT_FLOAT_EQ(v.to_pixel_y(-1.0f), 220.0f);
}

TEST(ViewTransform, SameScaleOnBothAxes) {
  const ViewTransform v({0, 0}, {1.7f, 0.3f}, {0, 0, 640, 360});
  const auto a = v.to_pixel(0.2f, 0.1f), b = v.to_pixel(0.3f, 0.2f);
  EXPECT_NEAR(b[0] - a[0], -(b[1] - a[1]), 1e-3);
}

}  // namespace
}  // namespace overtop::render
