#pragma once
// Many members' frames in one picture: a grid of equal tiles, the arrangement that draws the
// members' domains largest. Below a readable tile size there is no grid (the caller writes no combined
// video and says why), rather than a video in which no tank can be seen.
#include <cstddef>
#include <optional>

#include "render/frame.h"

namespace overtop::render {

/// The smallest tile a member is drawn into: its overlay's text still reads at this size.
inline constexpr int kMinTileWidth = 320;
inline constexpr int kMinTileHeight = 180;

struct FrameGrid {
  int columns = 1;
  int rows = 1;
  int tile_width = 0;   // px, even (the video encoder needs even sizes)
  int tile_height = 0;  // px, even
};

/// The grid of `tiles` tiles in a width × height frame in which a domain of aspect ratio
/// `domain_aspect` (width / height) is drawn largest, or none when a tile would be smaller than
/// kMinTileWidth × kMinTileHeight.
std::optional<FrameGrid> frame_grid(std::size_t tiles, int width, int height, double domain_aspect);

/// Copies `tile` (at most the grid's tile size; cropped if larger) into cell `index` of `out`
/// (row by row, left to right), centred in its cell.
void place_tile(const FrameGrid& grid, std::size_t index, const Frame& tile, Frame& out);

}  // namespace overtop::render
