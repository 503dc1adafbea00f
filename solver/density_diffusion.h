#pragma once
// δ-SPH density diffusion in the form of Fourtakas et al. (2019): the Molteni & Colagrossi
// term with the hydrostatic density difference subtracted, so that it vanishes in still water
// and long runs do not drift.
#include "types.h"

namespace overtop::solver {

// Contribution of fluid neighbour j to dρ_i/dt; `rho_h_*` are hydrostatic densities at the
// particles' heights, `delta_h_c0` = δ h c0.
inline Real density_diffusion_rate(Real delta_h_c0, Real rhoi, Real rhoj, Real rho_h_i, Real rho_h_j,
                                   Real volj, Real r2, Real eta2, Real grad_factor) {
  const Real dyn = (rhoj - rhoi) - (rho_h_j - rho_h_i);
  // ψ_ij·∇_iW_ij with ψ_ij = 2 Δρ (r_j − r_i)/|r|²: (r_j − r_i)·∇_iW_ij = −r² F.
  return delta_h_c0 * 2.0 * dyn * (-r2 * grad_factor) / (r2 + eta2) * volj;
}

}  // namespace overtop::solver
