#pragma once
// Smagorinsky sub-particle-scale turbulence (Gotoh et al. 2001): ν_T = (C_s dr0)² |S|, with the
// strain rate from the SPH velocity gradient, |S| = sqrt(2 S:S). Also the SPS turbulent kinetic
// energy k_sps = (ν_T / (0.08 dr0))² and the vorticity, both output fields.
//
// Near a wall the mirrored no-slip velocity makes |S| ≈ 2u/dr0 on the first row, so undamped ν_T
// grows with u·dr0 there: a resolution-dependent friction on run-up tongues and sheets (issue 26).
// The optional Van Driest (1956) damping scales the length by f = 1 − exp(−y⁺/A⁺), y⁺ = y u_τ/ν,
// with y the distance to the wall line and u_τ = sqrt(ν |S|) the friction velocity the resolved
// strain gives at the wall (a viscous-sublayer estimate; the wall shear is not known otherwise in
// SPH). It is the damping of LES codes' Smagorinsky model near walls (Moin & Kim 1982, Piomelli
// & Balaras 2002), in terms of what a particle knows: its strain and its nearest wall particle.
#include <cmath>
#include <limits>

#include "sph_context.h"

namespace overtop::solver {

// ∂u_a/∂x_b of one particle, pair by pair (walls with their mirrored velocity), so that another
// neighbour loop can carry it along; and the particle's distance to the nearest wall line.
struct VelocityGradientSum {
  Eigen::Matrix<Real, 2, 2> grad = Eigen::Matrix<Real, 2, 2>::Zero();
  Real wall_distance = std::numeric_limits<Real>::infinity();  // m; ∞: no wall in the support
  void add(Real vj, const Vec2& dv, const Vec2& rij, Real grad_factor) {
    grad += vj * dv * (rij * grad_factor).transpose();
  }
  // The first wall layer lies dr0/2 behind the wall line (geometry.cpp's layer_wall), so the
  // nearest wall particle at distance r puts the line at about r − dr0/2; exact on a flat wall,
  // within dr0/2 on slopes and corners.
  void add_wall(Real r, Real dr0) { wall_distance = std::min(wall_distance, std::max(r - 0.5 * dr0, 0.0)); }
};
inline Vec2 viscous_velocity(const Particles& p, std::size_t j) {
  return is_fluid(p.kind[j]) ? p.velocity[j] : p.wall_velocity[j];
}

// The Smagorinsky model of a run: C_s and the wall damping.
struct SpsModel {
  Real cs = 0.0;               // 0: ν_T = 0
  Real van_driest_a = 0.0;     // A⁺; 0: no wall damping
  Real nu = kWaterViscosity;   // m²/s, the molecular viscosity of y⁺
};

/// Van Driest's f = 1 − exp(−y⁺/A⁺) for wall distance y (m) and strain rate |S| (1/s); 1 without
/// damping or far from walls.
inline Real van_driest_factor(Real y, Real strain, const SpsModel& m) {
  if (m.van_driest_a <= 0.0 || !std::isfinite(y)) return 1.0;
  const Real u_tau = std::sqrt(m.nu * strain);
  return 1.0 - std::exp(-y * u_tau / (m.nu * m.van_driest_a));
}

// ν_T = (f l)² |S| with l = C_s dr0, and the vorticity.
void store_sps_turbulence(Particles& p, std::size_t i, const VelocityGradientSum& s, Real l2, const SpsModel& m);

// Sets nu_turbulent and vorticity of fluid particles; `cs` = 0 leaves ν_T = 0 but still
// computes the vorticity.
void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& m);
inline void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, Real cs) {
  compute_sps_turbulence(p, grid, ctx, SpsModel{cs, 0.0, kWaterViscosity});
}

// k_sps from ν_T: an output field only, so it is worked out when a snapshot is taken rather
// than stored per particle (8 bytes a particle).
inline Real sps_kinetic_energy(Real nu_t, Real dr0) {
  const Real k = dr0 > 0.0 ? nu_t / (0.08 * dr0) : 0.0;
  return k * k;
}

}  // namespace overtop::solver
