#pragma once
// Adami, Hu & Adams (2012) wall boundary: wall pressure and velocity extrapolated from the
// fluid, with the (g − a_wall) term so that hydrostatic pressure holds at the wall, moving or not.
#include "sph_context.h"

namespace overtop::solver {

// Sets pressure, density and the ghost (no-slip) velocity of every wall particle. The sums run
// in SIMD (wall_extrapolation_simd.h); `simd` = false keeps the scalar
// loop, the reference the tests compare it with.
void extrapolate_wall_state(Particles& p, const NeighborGrid& grid, const SphContext& ctx, bool simd = true);

}  // namespace overtop::solver
