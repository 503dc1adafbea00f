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

// Building the lists costs one walk over the 3×3 cells plus the writes; walking the cells costs
// one per neighbour loop. Both schemes build them (WCSPH keeps them over steps while they cover
// every pair); the cell walk is kept for the tests that check the two visit the same neighbours
// in the same order.
enum class NeighbourLists { Build, None };

// With NeighbourLists::Build, also builds the grid's neighbour lists with radius bounds.cell.
// Returns the permutation applied (new[i] = old[order[i]]), for warm starts that must follow.
std::vector<Index> sort_particles(Particles& p, NeighborGrid& grid, const GridBounds& bounds,
                                  NeighbourLists lists);

}  // namespace overtop::solver
