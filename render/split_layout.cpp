#include "render/split_layout.h"

#include <algorithm>
#include <stdexcept>

namespace overtop::render {

std::vector<Viewport> split_cells(const Viewport& body, std::size_t n, bool in_row, float gap) {
  std::vector<Viewport> cells;
  if (n == 0) return cells;
  const float gaps = gap * static_cast<float>(n - 1);
  for (std::size_t k = 0; k < n; ++k) {
    Viewport c = body;
    if (in_row) {
      c.width = (body.width - gaps) / static_cast<float>(n);
      c.x = body.x + static_cast<float>(k) * (c.width + gap);
    } else {
      c.height = (body.height - gaps) / static_cast<float>(n);
      c.y = body.y + static_cast<float>(k) * (c.height + gap);
    }
    cells.push_back(c);
  }
  return cells;
}

SplitViews split_views(const std::vector<Viewport>& cells, const std::vector<Region>& scenes, float label_px,
                       bool in_row) {
  if (cells.size() != scenes.size())
    throw std::invalid_argument("split_views: as many cells as scenes needed");
  SplitViews out;
  const std::size_t n = cells.size();
  if (n == 0) return out;
  float scale = 1e30f, tallest = 0.0f, widest = 0.0f;
  for (std::size_t k = 0; k < n; ++k) {
    const Viewport& c = cells[k];
    const Viewport area{c.x, c.y + label_px, c.width, std::max(0.0f, c.height - label_px)};
    out.areas.push_back(area);
    scale = std::min(scale, ViewTransform(scenes[k].min, scenes[k].max, area).scale());
    tallest = std::max(tallest, scenes[k].max[1] - scenes[k].min[1]);
    widest = std::max(widest, scenes[k].max[0] - scenes[k].min[0]);
  }
  out.scale = scale;
  for (std::size_t k = 0; k < n; ++k) {
    const Viewport& a = out.areas[k];
    const float w = scale * (scenes[k].max[0] - scenes[k].min[0]);
    const float h = scale * (scenes[k].max[1] - scenes[k].min[1]);
    // Centred as the tallest (row) or widest (column) scene would be, so all share that edge.
    const float left = in_row ? a.x + 0.5f * (a.width - w) : a.x + 0.5f * (a.width - scale * widest);
    const float bottom = in_row ? a.y + 0.5f * (a.height + scale * tallest) : a.y + 0.5f * (a.height + h);
    out.views.push_back(ViewTransform::placed(scenes[k].min, scenes[k].max, a, scale, left, bottom));
  }
  return out;
}

}  // namespace overtop::render
