#pragma once
// Free-surface detection. λ_i = Σ_j V_j W_ij over fluid and wall neighbours (walls included, or
// every particle on the bed would look like a surface particle), and the divergence of
// position ∇·r_i = −Σ_j V_j r_ij·∇_iW_ij (≈ 2 in the bulk of a 2D lattice, ≈ 1.25 on its top row).
#include "sph_context.h"

namespace overtop::solver {

// Sets kernel_sum, position_divergence and neighbour_count of fluid particles.
void compute_kernel_sum(Particles& p, const NeighborGrid& grid, const SphContext& ctx);

// Surface weight by the λ ramp: 1 at λ ≤ full, 0 at λ ≥ none, linear between.
inline Real surface_weight_from_kernel_sum(Real lambda, Real full, Real none) {
  if (lambda <= full) return 1.0;
  if (lambda >= none) return 0.0;
  return (none - lambda) / (none - full);
}

}  // namespace overtop::solver
