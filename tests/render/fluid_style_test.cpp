// The fluid drawing style and the camera: golden frames, and what the water body must show
// (the field's colour inside, the free-surface line at its edge, spray as drops, walls solid).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "golden_image.h"
#include "render/colormap.h"
#include "render/default_range.h"
#include "render/fluid_layer.h"
#include "render/frame_renderer.h"
#include "render/wall_layer.h"
#include "test_snapshots.h"

namespace overtop::render {
namespace {

using testing::matches_golden;
using testing::tank_snapshot;

RenderSpec fluid_spec(solver::Field field, int width, int height) {
  PhysicalScales scales;
  scales.height = testing::kTestDepth;
  scales.dr0 = 0.02;
  RenderSpec spec;
  spec.width = width;
  spec.height = height;
  spec.field = field;
  spec.colormap = default_colormap(field);
  spec.range = default_range(field, scales);
  spec.style = DrawStyle::Fluid;
  return spec;
}

const OverlayInfo kInfo{"dam break", "WCSPH", true, "", "", "A 0.8 m × 0.4 m block of water at rest beside five drops"};

FrameRenderer& renderer() {
  static FrameRenderer r(320, 180);
  return r;
}

Rgba8 pixel(const Frame& f, float x, float y) {
  const std::uint8_t* p = f.row(static_cast<int>(y)) + 4 * static_cast<int>(x);
  return {p[0], p[1], p[2], p[3]};
}

// Without overlay and camera: the body is the frame less a 6 px margin (bare_margin at 11 px
// text), and the tank's walls-included bounds [-0.06, 1.66] × [-0.06, 0.62] m fit in it.
struct Fit {
  float scale, ox, oy;
  float x(float m) const { return ox + (m + 0.06f) * scale; }
  float y(float m) const { return oy - (m + 0.06f) * scale; }
};
Fit bare_fit(int w, int h) {
  const float bw = w - 12.0f, bh = h - 12.0f;
  const float scale = std::min(bw / 1.72f, bh / 0.68f);
  return {scale, 6.0f + 0.5f * (bw - scale * 1.72f), 6.0f + 0.5f * (bh + scale * 0.68f)};
}

TEST(FluidStyle, FrameMatchesGolden) {
  Frame frame;
  renderer().draw(tank_snapshot(), fluid_spec(solver::Field::Speed, 320, 180), kInfo, frame);
  EXPECT_TRUE(matches_golden(frame, "fluid_speed_320x180"));
}

TEST(FluidStyle, CameraOnTheRightWallMatchesGolden) {
  RenderSpec spec = fluid_spec(solver::Field::Pressure, 640, 360);
  spec.view = Region{{0.7f, -0.06f}, {1.7f, 0.5f}};
  Frame frame;
  renderer().draw(tank_snapshot(), spec, kInfo, frame);
  EXPECT_TRUE(matches_golden(frame, "fluid_view_pressure_640x360"));
}

TEST(FluidStyle, ParticlesStyleWithCameraMatchesGolden) {
  RenderSpec spec = fluid_spec(solver::Field::Pressure, 640, 360);
  spec.style = DrawStyle::Particles;
  spec.view = Region{{0.7f, -0.06f}, {1.7f, 0.5f}};
  Frame frame;
  renderer().draw(tank_snapshot(), spec, kInfo, frame);
  EXPECT_TRUE(matches_golden(frame, "particles_view_pressure_640x360"));
}

// A follow camera draws what a fixed camera on the region it computes draws: the front's
// reading (probe "front", column front_x, measured from origin_x) placed 0.2 of the 0.6 m width
// right of the centre, at the scene's whole height (walls included, [-0.06, 0.62] m), and
// clamped to the scene's right end when the front nears it.
TEST(FluidStyle, FollowCameraFramesTheFrontAsAFixedRegionWould) {
  solver::Snapshot s = tank_snapshot();
  RenderSpec follow = fluid_spec(solver::Field::Pressure, 640, 360);
  follow.follow = FollowFront{"front", "front_x", 0.1f, 1.0f, 0.6f, 0.2f, 0.0f};
  RenderSpec fixed = follow;
  fixed.follow.reset();
  auto expect_same = [&](float reading, float x0, float x1) {
    s.probes = {{"front", "front_x", "m", reading}};
    Frame a, b;
    renderer().draw(s, follow, kInfo, a);
    fixed.view = Region{{x0, -0.06f}, {x1, 0.62f}};
    renderer().draw(s, fixed, kInfo, b);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_TRUE(a.rgba == b.rgba) << "front reading " << reading;
  };
  expect_same(0.9f, 0.58f, 1.18f);  // front at 1.0 m: centre 0.88 m
  s.time += 0.04;
  expect_same(1.45f, 1.06f, 1.66f);  // front at 1.55 m: the window stops at the scene's end
}

class FluidStyleBare : public ::testing::Test {
 protected:
  void SetUp() override {
    spec = fluid_spec(solver::Field::Pressure, 640, 360);
    spec.overlay = false;
    renderer().draw(s, spec, kInfo, frame);
    fit = bare_fit(640, 360);
  }
  solver::Snapshot s = tank_snapshot();
  RenderSpec spec;
  Frame frame;
  Fit fit{};
};

TEST_F(FluidStyleBare, InsideTheWaterIsTheFieldColour) {
  // Halfway between two particles of the block's 10th row: the body's colour there is the
  // kernel-weighted mean of the rows around it, which for a linear field is the field there.
  const float x = 0.41f, y = 0.2f;
  const Rgba8 expected = colormap_lut(spec.colormap).at(range_position(1000.0f * testing::kTestG * (testing::kTestDepth - y), spec.range));
  const Rgba8 p = pixel(frame, fit.x(x), fit.y(y));
  EXPECT_NEAR(p.r, expected.r, 6);
  EXPECT_NEAR(p.g, expected.g, 6);
  EXPECT_NEAR(p.b, expected.b, 6);
  EXPECT_EQ(p.a, 255);
}

TEST_F(FluidStyleBare, TheFreeSurfaceIsADarkLineBetweenWaterAndAir) {
  // Walk up a column through the surface (top row at 0.39 m, so the edge at 0.40 m): water,
  // then pixels darker than both the water below and the air above, then the background.
  const float x = fit.x(0.41f);
  const Rgba8 water = pixel(frame, x, fit.y(0.34f));
  const Rgba8 air = pixel(frame, x, fit.y(0.46f));
  EXPECT_EQ(air, (Rgba8{236, 236, 236, 255}));
  auto luma = [](Rgba8 c) { return 0.3f * c.r + 0.59f * c.g + 0.11f * c.b; };
  float darkest = 255.0f;
  for (float y = fit.y(0.36f); y > fit.y(0.44f); y -= 1.0f) darkest = std::min(darkest, luma(pixel(frame, x, y)));
  EXPECT_LT(darkest, 0.6f * luma(water));
  // The edge lies within a pixel or two of dr0/2 above the top row.
  const float edge_y = fit.y(0.40f);
  EXPECT_NE(pixel(frame, x, edge_y + 2.0f), air);
  EXPECT_EQ(pixel(frame, x, edge_y - 3.0f), air);
}

TEST_F(FluidStyleBare, DetachedParticlesStayVisibleAsDrops) {
  // The five drops of tank_snapshot(), each alone in the air: its centre pixel is not the
  // background.
  for (int k = 0; k < 5; ++k) {
    const Rgba8 p = pixel(frame, fit.x(0.95f + 0.07f * k), fit.y(0.3f + 0.04f * k));
    EXPECT_NE(p, (Rgba8{236, 236, 236, 255})) << "drop " << k;
  }
}

TEST_F(FluidStyleBare, WallsAreSolid) {
  // Between two wall particles of the bed (diagonally between layers): wall colour, no gap.
  const Rgba8 p = pixel(frame, fit.x(1.2f), fit.y(-0.02f));
  EXPECT_EQ(p, kWallColour);
}

TEST(Camera, RegionFillsTheFrameWithAspectKept) {
  // A 1 m × 0.5 m region in a bare 640×360 frame (628×348 px): 348/0.5 = 696 px/m is too
  // wide for 628 px, so 628 px/m, the region centred.
  RenderSpec spec = fluid_spec(solver::Field::Pressure, 640, 360);
  spec.style = DrawStyle::Particles;
  spec.overlay = false;
  spec.view = Region{{0.6f, 0.0f}, {1.6f, 0.5f}};
  const solver::Snapshot s = tank_snapshot();
  Frame frame;
  renderer().draw(s, spec, kInfo, frame);
  const float scale = 628.0f, ox = 6.0f, oy = 6.0f + 0.5f * (348.0f + scale * 0.5f);
  // Particle 20 of the block is at x = 0.41 m, outside the region: off screen. Particle 39
  // (x = 0.79 m, y = 0.01 m) is in it, at its own colour.
  const float x = ox + (s.x[39] - 0.6f) * scale, y = oy - (s.y[39] - 0.0f) * scale;
  const Rgba8 expected = colormap_lut(spec.colormap).at(range_position(s.field(solver::Field::Pressure)[39], spec.range));
  const Rgba8 p = pixel(frame, x, y);
  EXPECT_NEAR(p.r, expected.r, 2);
  EXPECT_NEAR(p.g, expected.g, 2);
  EXPECT_NEAR(p.b, expected.b, 2);
}

}  // namespace
}  // namespace overtop::render
