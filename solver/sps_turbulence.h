#pragma once
// Smagorinsky sub-particle-scale turbulence (Gotoh et al. 2001): ν_T = (C_s dr0)² |S|, with the
// strain rate from the SPH velocity gradient, |S| = sqrt(2 S:S). Also the SPS turbulent kinetic
// energy k_sps = (ν_T / (0.08 dr0))² and the vorticity, both output fields.
#include "sph_context.h"

namespace overtop::solver {

// ∂u_a/∂x_b of one particle, pair by pair (walls with their mirrored velocity), so that another
// neighbour loop can carry it along.
struct VelocityGradientSum {
  Eigen::Matrix<Real, 2, 2> grad = Eigen::Matrix<Real, 2, 2>::Zero();
  void add(Real vj, const Vec2& dv, const Vec2& rij, Real grad_factor) {
    grad += vj * dv * (rij * grad_factor).transpose();
  }
};
inline Vec2 viscous_velocity(const Particles& p, std::size_t j) {
  return is_fluid(p.kind[j]) ? p.velocity[j] : p.wall_velocity[j];
}
// ν_T = l² |S| with l = C_s dr0, and the vorticity.
void store_sps_turbulence(Particles& p, std::size_t i, const VelocityGradientSum& s, Real l2);

// Sets nu_turbulent and vorticity of fluid particles; `cs` = 0 leaves ν_T = 0 but still
// computes the vorticity.
void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, Real cs);

// k_sps from ν_T: an output field only, so it is worked out when a snapshot is taken rather
// than stored per particle (8 bytes a particle).
inline Real sps_kinetic_energy(Real nu_t, Real dr0) {
  const Real k = dr0 > 0.0 ? nu_t / (0.08 * dr0) : 0.0;
  return k * k;
}

}  // namespace overtop::solver
