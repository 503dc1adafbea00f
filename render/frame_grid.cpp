#include "render/frame_grid.h"

#include <algorithm>
#include <cstring>

namespace overtop::render {

std::optional<FrameGrid> frame_grid(std::size_t tiles, int width, int height, double domain_aspect) {
  if (tiles == 0 || width <= 0 || height <= 0 || !(domain_aspect > 0.0)) return std::nullopt;
  std::optional<FrameGrid> best;
  double best_area = 0.0;
  for (std::size_t columns = 1; columns <= tiles; ++columns) {
    const std::size_t rows = (tiles + columns - 1) / columns;
    FrameGrid g{static_cast<int>(columns), static_cast<int>(rows), (width / static_cast<int>(columns)) & ~1,
                (height / static_cast<int>(rows)) & ~1};
    if (g.tile_width < kMinTileWidth || g.tile_height < kMinTileHeight) continue;
    // The domain fitted into a tile: limited by the tile's width or by its height.
    const double w = std::min<double>(g.tile_width, g.tile_height * domain_aspect);
    const double area = w * (w / domain_aspect);
    if (area > best_area) {
      best_area = area;
      best = g;
    }
  }
  return best;
}

void place_tile(const FrameGrid& grid, std::size_t index, const Frame& tile, Frame& out) {
  const int column = static_cast<int>(index) % grid.columns;
  const int row = static_cast<int>(index) / grid.columns;
  const int w = std::min(tile.width, grid.tile_width);
  const int h = std::min(tile.height, grid.tile_height);
  const int x0 = column * grid.tile_width + (grid.tile_width - w) / 2;
  const int y0 = row * grid.tile_height + (grid.tile_height - h) / 2;
  if (x0 < 0 || y0 < 0 || x0 + w > out.width || y0 + h > out.height) return;
  for (int y = 0; y < h; ++y)
    std::memcpy(out.row(y0 + y) + static_cast<std::size_t>(x0) * 4, tile.row(y), static_cast<std::size_t>(w) * 4);
}

}  // namespace overtop::render
