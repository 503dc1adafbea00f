// The member grid of compare.mp4: the arrangement that draws a domain largest, even tile sizes,
// no grid below the readable tile size, and each tile copied into its own cell.
#include "render/frame_grid.h"

#include <gtest/gtest.h>

using overtop::render::Frame;
using overtop::render::frame_grid;
using overtop::render::FrameGrid;
using overtop::render::place_tile;

TEST(FrameGrid, AWideFlumeStacksItsMembersInRows) {
  // A 10 m × 2 m flume: two tiles of 1280×360 draw it 1280 px wide, two of 640×720 only 640.
  const auto g = frame_grid(2, 1280, 720, 5.0);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 1);
  EXPECT_EQ(g->rows, 2);
  EXPECT_EQ(g->tile_width, 1280);
  EXPECT_EQ(g->tile_height, 360);
}

TEST(FrameGrid, ATallTankSitsMembersSideBySide) {
  const auto g = frame_grid(2, 1280, 720, 0.5);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 2);
  EXPECT_EQ(g->rows, 1);
}

TEST(FrameGrid, SixteenMembersFillAFourByFourGridAndFortyGetNone) {
  const auto g = frame_grid(16, 1280, 720, 16.0 / 9.0);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns * g->rows, 16);
  EXPECT_GE(g->tile_width, overtop::render::kMinTileWidth);
  EXPECT_GE(g->tile_height, overtop::render::kMinTileHeight);
  EXPECT_FALSE(frame_grid(40, 1280, 720, 16.0 / 9.0));
  EXPECT_FALSE(frame_grid(0, 1280, 720, 1.0));
}

TEST(FrameGrid, TileSizesAreEvenForTheVideoEncoder) {
  for (std::size_t n = 1; n <= 9; ++n) {
    const auto g = frame_grid(n, 1918, 1078, 3.0);
    ASSERT_TRUE(g) << n;
    EXPECT_EQ(g->tile_width % 2, 0) << n;
    EXPECT_EQ(g->tile_height % 2, 0) << n;
    EXPECT_GE(g->columns * g->rows, static_cast<int>(n));
  }
}

TEST(FrameGrid, ATileLandsInItsCellAndNowhereElse) {
  const FrameGrid g{2, 2, 4, 2};
  Frame out;
  out.resize(8, 4);
  Frame tile;
  tile.resize(4, 2);
  std::fill(tile.rgba.begin(), tile.rgba.end(), std::uint8_t{7});
  place_tile(g, 3, tile, out);  // bottom right: columns 4–7, rows 2–3
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(out.row(y)[x * 4], (x >= 4 && y >= 2) ? 7 : 0) << x << "," << y;
}
