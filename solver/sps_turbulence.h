#pragma once
// Smagorinsky sub-particle-scale turbulence (Gotoh et al. 2001): ν_T = (C_s dr0)² |S|, with the
// strain rate from the SPH velocity gradient, |S| = sqrt(2 S:S). Also the SPS turbulent kinetic
// energy k_sps = (ν_T / (0.08 dr0))² and the vorticity, both output fields.
#include "sph_context.h"

namespace overtop::solver {

// Sets nu_turbulent, k_sps and vorticity of fluid particles; `cs` = 0 leaves ν_T = 0 but still
// computes the vorticity.
void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, Real cs);

}  // namespace overtop::solver
