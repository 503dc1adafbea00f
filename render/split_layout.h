#pragma once
// Where the scenes of a split frame go (compare videos, the GUI's split view): cells side by
// side or stacked, each with room for its label lines on top, and one view per cell such that
// every scene is drawn at the same scale, on the same baseline (in a row) or the same left
// edge (in a column), and inside its cell. The label room is the most any cell needs, so a
// label that wraps onto one more line moves no tank.
#include <cstddef>
#include <vector>

#include "render/render_spec.h"
#include "render/view_transform.h"

namespace overtop::render {

/// n cells of `body`, in a row (`in_row`) or a column, `gap` px apart.
std::vector<Viewport> split_cells(const Viewport& body, std::size_t n, bool in_row, float gap);

struct SplitViews {
  std::vector<Viewport> areas;  ///< each cell below its label room: where its scene may go
  std::vector<ViewTransform> views;
  float scale = 0.0f;           ///< px/m, shared
};

/// Views of `scenes` (metres) in `cells` after `label_px` px of labels at the top of each.
/// `in_row` says how the cells are laid out (what "aligned" means: bottoms in a row, left
/// edges in a column).
SplitViews split_views(const std::vector<Viewport>& cells, const std::vector<Region>& scenes, float label_px,
                       bool in_row);

}  // namespace overtop::render
