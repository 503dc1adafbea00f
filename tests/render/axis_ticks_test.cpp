#include "render/axis_ticks.h"

#include <gtest/gtest.h>

namespace overtop::render {
namespace {

TEST(AxisTicks, LinearTicksAreNiceAndInside) {
  const auto ticks = linear_ticks(0.0, 3924.0, 5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_DOUBLE_EQ(ticks.front().value, 0.0);
  EXPECT_DOUBLE_EQ(ticks[1].value, 1000.0);
  EXPECT_EQ(ticks[1].label, "1000");
  EXPECT_LE(ticks.back().value, 3924.0);
}

TEST(AxisTicks, SignedAndSmallLabels) {
  const auto ticks = linear_ticks(-0.01, 0.01, 4);
  ASSERT_EQ(ticks.size(), 5u);
  EXPECT_EQ(ticks.front().label, "\u22120.010");
  EXPECT_EQ(ticks[2].label, "0.000");
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
}

// A short chart axis (two ticks asked for) over a gauge's −0.012 to 0.019 m: step 0.02 would
// leave "0.00" alone on the axis (seen in the README's chart strip); the next smaller nice step
// gives two or more.
TEST(AxisTicks, AShortAxisGetsAtLeastTwoTicks) {
  const auto ticks = linear_ticks(-0.012, 0.019, 2);
  ASSERT_GE(ticks.size(), 2u);
  EXPECT_DOUBLE_EQ(ticks[0].value, -0.01);
  EXPECT_DOUBLE_EQ(ticks[1].value, 0.0);
  EXPECT_EQ(ticks[1].label, "0.00");
  EXPECT_DOUBLE_EQ(ticks[2].value, 0.01);
  for (const auto& t : ticks) {
    EXPECT_GE(t.value, -0.012);
    EXPECT_LE(t.value, 0.019);
  }
}

TEST(AxisTicks, LogTicksAtDecades) {
  const auto ticks = log_ticks(1e-6, 1e-2);
  int labelled = 0;
  for (const auto& t : ticks) labelled += !t.label.empty();
  EXPECT_EQ(labelled, 5);
  EXPECT_EQ(ticks.front().label, "10⁻⁶");
  EXPECT_EQ(decade_label(3), "10³");
}

}  // namespace
}  // namespace overtop::render
