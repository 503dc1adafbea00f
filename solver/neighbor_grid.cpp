#include "neighbor_grid.h"

namespace overtop::solver {

std::vector<Index> NeighborGrid::build(const std::vector<Vec2>& positions, const Vec2& lo,
                                       const Vec2& hi, Real cell_size) {
  cell_ = cell_size;
  lo_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) / cell_)));
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  const std::size_t n = positions.size();

  cell_index_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_index_[i] = cell_of(positions[i]);
    ++cell_start_[static_cast<std::size_t>(cell_index_[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];

  std::vector<Index> order(n);
  std::vector<Index> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_index_[i])]++)] = static_cast<Index>(i);
  return order;
}

}  // namespace overtop::solver
