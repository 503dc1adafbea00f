#include "render/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace overtop::render {
namespace {

// Published endpoint colours (matplotlib's tables; Moreland 2009 for the cool-warm map),
// rounded to 8 bits.
TEST(Colormap, EndpointsMatchPublishedTables) {
  EXPECT_EQ(colormap_lut(Colormap::Viridis).at(0.0f), (Rgba8{68, 1, 84, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Viridis).at(1.0f), (Rgba8{253, 231, 37, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Cividis).at(0.0f), (Rgba8{0, 34, 78, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Cividis).at(1.0f), (Rgba8{254, 232, 56, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Turbo).at(0.0f), (Rgba8{48, 18, 59, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Turbo).at(1.0f), (Rgba8{122, 4, 3, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Diverging).at(0.0f), (Rgba8{59, 76, 192, 255}));
  EXPECT_EQ(colormap_lut(Colormap::Diverging).at(1.0f), (Rgba8{180, 4, 38, 255}));
}

TEST(Colormap, DivergingMiddleIsNeutral) {
  const Rgba8 mid = colormap_lut(Colormap::Diverging).at(0.5f);
  EXPECT_NEAR(mid.r, mid.g, 6);
  EXPECT_NEAR(mid.g, mid.b, 6);
  EXPECT_GT(mid.g, 200);
}

TEST(Colormap, ClampsOutOfRangeAndFlagsNaN) {
  const ColormapLut& lut = colormap_lut(Colormap::Viridis);
  EXPECT_EQ(lut.at(-3.0f), lut.at(0.0f));
  EXPECT_EQ(lut.at(7.0f), lut.at(1.0f));
  EXPECT_EQ(lut.at(std::numeric_limits<float>::infinity()), lut.at(1.0f));
  EXPECT_EQ(lut.at(std::numeric_limits<float>::quiet_NaN()), kInvalidValueColour);
}

TEST(Colormap, ViridisLightnessIncreases) {
  // Perceptually ordered: luma rises monotonically along viridis (a cheap proxy for CIELAB L*).
  const auto& e = colormap_lut(Colormap::Viridis).entries();
  auto luma = [](Rgba8 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  for (int i = 8; i < ColormapLut::kSize; i += 8) EXPECT_GT(luma(e[i]), luma(e[i - 8])) << i;
}

TEST(Colormap, RangePositionLinearAndLog) {
  EXPECT_FLOAT_EQ(range_position(5.0f, {0.0f, 10.0f, false}), 0.5f);
  EXPECT_FLOAT_EQ(range_position(-1.0f, {-2.0f, 2.0f, false}), 0.25f);
  EXPECT_NEAR(range_position(1e-4f, {1e-6f, 1e-2f, true}), 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(range_position(0.0f, {1e-6f, 1e-2f, true}), 0.0f);  // ν = 0 sits at the bottom
  EXPECT_TRUE(std::isnan(range_position(std::numeric_limits<float>::quiet_NaN(), {0.0f, 1.0f, false})));
}

TEST(Colormap, ParseRejectsMalformedTables) {
  EXPECT_THROW(ColormapLut::parse_csv("short", "0,0,0\n1,1,1\n"), std::runtime_error);
  try {
    ColormapLut::parse_csv("bad", "# header\n0.1;0.2;0.3\n");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(Colormap, SignedFieldsDefaultToDiverging) {
  EXPECT_EQ(default_colormap(solver::Field::Vorticity), Colormap::Diverging);
  EXPECT_EQ(default_colormap(solver::Field::DensityError), Colormap::Diverging);
  EXPECT_EQ(default_colormap(solver::Field::Pressure), Colormap::Viridis);
  EXPECT_EQ(default_colormap(solver::Field::EffectiveViscosity), Colormap::Viridis);
}

}  // namespace
}  // namespace overtop::render
