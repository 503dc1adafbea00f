#pragma once
// CaseSpec → initial State: wall layers, fluid on the lattice, hydrostatic density.
#include "spec.h"
#include "state.h"

namespace overtop::solver {

// Layers a wall needs so that a fluid particle at the wall sees a full support.
int default_wall_layers(const CaseSpec& spec);

// A wall segment with the band its particle layers fill, on its right-hand side.
struct WallBand {
  Vec2 a, t, n;  // start, unit tangent, unit normal towards the particle side
  Real length, thickness;
};
std::vector<WallBand> wall_bands(const std::vector<WallSpec>& walls, const CaseSpec& spec);

// Each fluid block's particles, in block order, as the initial state lays them (lattice points
// clear of the walls, under the initial wave): what check() looks at for empty and overlapping blocks.
std::vector<std::vector<Vec2>> fluid_points_by_block(const CaseSpec& spec);

State build_initial_state(const CaseSpec& spec);

}  // namespace overtop::solver
