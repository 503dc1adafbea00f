#pragma once
// The reorder before a step: bin by cell, permute every particle field into cell order.
#include "neighbor_grid.h"
#include "particles.h"

namespace overtop::solver {

struct GridBounds {
  Vec2 lo, hi;
  Real cell;  // a little more than the support, so bins and lists stay valid while particles move a little
};

// Bounds covering the domain and every wall particle, plus one cell.
GridBounds grid_bounds(const Particles& p, const Vec2& domain_min, const Vec2& domain_max, Real support);

// Building the lists costs one walk over the candidate cells plus the writes; walking the cells
// costs one per scalar neighbour loop. ISPH builds them (about seven neighbour loops a step);
// WCSPH does not: its passes run in SIMD over the candidates, and the lists would hold ≈ 250
// bytes a particle unread. Either way the grid is kept over steps while it covers every pair
// (NeighborGrid::covers).
enum class NeighbourLists { Build, None };

// With NeighbourLists::Build, also builds the grid's neighbour lists with radius bounds.cell.
// Either way the grid keeps the sorted positions for NeighborGrid::covers.
// Returns the permutation applied (new[i] = old[order[i]]), for warm starts that must follow.
std::vector<Index> sort_particles(Particles& p, NeighborGrid& grid, const GridBounds& bounds,
                                  NeighbourLists lists);

}  // namespace overtop::solver
