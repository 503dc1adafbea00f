#include "particle_sort.h"

namespace overtop::solver {

GridBounds grid_bounds(const Particles& p, const Vec2& domain_min, const Vec2& domain_max, Real support) {
  GridBounds b{domain_min, domain_max, 1.1 * support};
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.lo = b.lo.cwiseMin(p.position[i]);
    b.hi = b.hi.cwiseMax(p.position[i]);
  }
  b.lo -= Vec2::Constant(b.cell);
  b.hi += Vec2::Constant(b.cell);
  return b;
}

std::vector<Index> sort_particles(Particles& p, NeighborGrid& grid, const GridBounds& bounds,
                                  NeighbourLists lists) {
  std::vector<Index> order = grid.build(p.position, bounds.lo, bounds.hi, bounds.cell);
  p.permute(order);
  if (lists == NeighbourLists::Build)
    grid.build_lists(p.position, bounds.cell);
  else
    grid.keep(p.position, bounds.cell);
  return order;
}

}  // namespace overtop::solver
