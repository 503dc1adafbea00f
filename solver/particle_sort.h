#pragma once
// The per-step reorder: bin by cell, permute every particle field into cell order.
#include "neighbor_grid.h"
#include "particles.h"

namespace overtop::solver {

struct GridBounds {
  Vec2 lo, hi;
  Real cell;  // a little more than the support, so bins stay valid over a whole step
};

// Bounds covering the domain and every wall particle, plus one cell.
GridBounds grid_bounds(const Particles& p, const Vec2& domain_min, const Vec2& domain_max, Real support);

// Also builds the grid's neighbour lists with radius bounds.cell.
// Returns the permutation applied (new[i] = old[order[i]]), for warm starts that must follow.
std::vector<Index> sort_particles(Particles& p, NeighborGrid& grid, const GridBounds& bounds);

}  // namespace overtop::solver
