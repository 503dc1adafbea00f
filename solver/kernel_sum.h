#pragma once
// Free-surface detection. λ_i = Σ_j V_j W_ij over fluid and wall neighbours (walls included, or
// every particle on the bed would look like a surface particle), and the divergence of
// position ∇·r_i = −Σ_j V_j r_ij·∇_iW_ij (≈ 2 in the bulk of a 2D lattice, ≈ 1.25 on its top row).
#include "sph_context.h"

namespace overtop::solver {

// The sums of one particle, pair by pair, so that another neighbour loop can carry them along
// (viscosity_fields runs them with the SPS velocity gradient in one pass).
struct KernelSumSums {
  Real lambda;  // starts at the particle's own V_i W(0)
  Real divergence = 0.0;
  Index count = 0;
  void add(Real vj, const Vec2& rij, Real r, Real grad_factor, const Kernel& kernel) {
    lambda += vj * kernel.value(r);
    divergence -= vj * rij.squaredNorm() * grad_factor;
    ++count;
  }
};
inline KernelSumSums start_kernel_sum(const Particles& p, std::size_t i, const Kernel& kernel) {
  return KernelSumSums{kernel.value(0.0) * p.mass[i] / p.density[i]};
}
inline void store_kernel_sum(Particles& p, std::size_t i, const KernelSumSums& s) {
  p.kernel_sum[i] = s.lambda;
  p.position_divergence[i] = s.divergence;
  p.neighbour_count[i] = s.count;
}
// What wall particles hold, so that neighbours and outputs read a full kernel there.
inline void store_wall_kernel_sum(Particles& p, std::size_t i) {
  p.kernel_sum[i] = 1.0;
  p.position_divergence[i] = 2.0;
}

// Sets kernel_sum, position_divergence and neighbour_count of fluid particles.
void compute_kernel_sum(Particles& p, const NeighborGrid& grid, const SphContext& ctx);

// Surface weight by the λ ramp: 1 at λ ≤ full, 0 at λ ≥ none, linear between.
inline Real surface_weight_from_kernel_sum(Real lambda, Real full, Real none) {
  if (lambda <= full) return 1.0;
  if (lambda >= none) return 0.0;
  return (none - lambda) / (none - full);
}

}  // namespace overtop::solver
