// The split view (GUI, compare): every scene at one scale, aligned, inside its cell, and a label
// that needs more lines in one cell moves no tank (issue 28: the two tanks sat at different
// heights and the right one was clipped).
#include "render/split_layout.h"

#include <gtest/gtest.h>

namespace overtop::render {
namespace {

constexpr float kPx = 1e-3f;

void expect_inside(const Viewport& inner, const Viewport& outer) {
  EXPECT_GE(inner.x, outer.x - kPx);
  EXPECT_GE(inner.y, outer.y - kPx);
  EXPECT_LE(inner.x + inner.width, outer.x + outer.width + kPx);
  EXPECT_LE(inner.y + inner.height, outer.y + outer.height + kPx);
}

TEST(SplitLayout, CellsSplitTheBodyWithGaps) {
  const std::vector<Viewport> row = split_cells({10, 20, 930, 600}, 2, true, 10);
  ASSERT_EQ(row.size(), 2u);
  EXPECT_FLOAT_EQ(row[0].width, 460);
  EXPECT_FLOAT_EQ(row[1].x, 480);
  EXPECT_FLOAT_EQ(row[1].x + row[1].width, 940);
  const std::vector<Viewport> column = split_cells({10, 20, 930, 600}, 2, false, 10);
  EXPECT_FLOAT_EQ(column[1].y + column[1].height, 620);
  EXPECT_FLOAT_EQ(column[0].height, 295);
}

// Two members of one case side by side: the same domain, the same scale, the same bed line.
TEST(SplitLayout, RowScenesShareScaleAndBaselineAndStayInTheirCells) {
  const Region tank{{-0.05f, -0.05f}, {1.65f, 0.65f}};
  const std::vector<Viewport> cells = split_cells({0, 0, 940, 700}, 2, true, 12);
  const SplitViews s = split_views(cells, {tank, tank}, 66.0f, true);
  ASSERT_EQ(s.views.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_FLOAT_EQ(s.views[k].scale(), s.scale);
    EXPECT_FLOAT_EQ(s.areas[k].y, 66.0f);  // below the label room
    expect_inside(s.views[k].domain_rect(), s.areas[k]);
    expect_inside(s.areas[k], cells[k]);
  }
  EXPECT_FLOAT_EQ(s.views[0].to_pixel_y(0.0f), s.views[1].to_pixel_y(0.0f));
  EXPECT_FLOAT_EQ(s.views[0].domain_rect().height, s.views[1].domain_rect().height);
  // Each centred in its own cell across.
  EXPECT_NEAR(s.views[1].to_pixel_x(0.8f) - s.views[0].to_pixel_x(0.8f), cells[1].x - cells[0].x, kPx);
}

// Scenes of different sizes (members with other walls, a camera on one): the smaller fit wins
// for both, and in a row both bottoms sit on one line; in a column both left edges do.
TEST(SplitLayout, DifferentScenesTakeTheSmallerScaleAligned) {
  const Region wide{{0.0f, 0.0f}, {4.0f, 1.0f}}, tall{{0.0f, 0.0f}, {1.0f, 2.0f}};
  const std::vector<Viewport> row = split_cells({0, 0, 1000, 400}, 2, true, 0);
  const SplitViews r = split_views(row, {wide, tall}, 0.0f, true);
  EXPECT_FLOAT_EQ(r.scale, 125.0f);  // wide: 500 px / 4 m (tall alone would get 200 px/m)
  EXPECT_FLOAT_EQ(r.views[0].scale(), r.views[1].scale());
  EXPECT_FLOAT_EQ(r.views[0].to_pixel_y(0.0f), r.views[1].to_pixel_y(0.0f));
  for (std::size_t k = 0; k < 2; ++k) expect_inside(r.views[k].domain_rect(), r.areas[k]);

  const std::vector<Viewport> column = split_cells({0, 0, 400, 1000}, 2, false, 0);
  const SplitViews c = split_views(column, {wide, tall}, 0.0f, false);
  EXPECT_FLOAT_EQ(c.scale, 100.0f);  // wide: 400 px / 4 m
  EXPECT_FLOAT_EQ(c.views[0].to_pixel_x(0.0f), c.views[1].to_pixel_x(0.0f));
  for (std::size_t k = 0; k < 2; ++k) expect_inside(c.views[k].domain_rect(), c.areas[k]);
}

// The label room is the caller's single figure: with the same room, one label's extra line
// does not change either tank (the renderer reserves the most lines any cell needs).
TEST(SplitLayout, LabelRoomMovesBothTanksAlike) {
  const Region tank{{0.0f, 0.0f}, {1.0f, 1.0f}};
  const std::vector<Viewport> cells = split_cells({0, 0, 800, 500}, 2, true, 0);
  const SplitViews two = split_views(cells, {tank, tank}, 44.0f, true);
  EXPECT_FLOAT_EQ(two.views[0].domain_rect().y, two.views[1].domain_rect().y);
  EXPECT_FLOAT_EQ(two.views[0].domain_rect().height, two.views[1].domain_rect().height);
  EXPECT_LE(two.views[0].domain_rect().height, 500.0f - 44.0f + kPx);
}

}  // namespace
}  // namespace overtop::render
