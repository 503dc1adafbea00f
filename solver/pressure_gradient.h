#pragma once
// Symmetric SPH pressure force, −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_iW_ij: conserves momentum pairwise.
#include "types.h"

namespace overtop::solver {

// Takes p/ρ² of both particles, which the caller computes once per particle.
inline Vec2 pressure_acceleration(Real mj, Real pi_over_rhoi2, Real pj_over_rhoj2, const Vec2& grad_w) {
  return -mj * (pi_over_rhoi2 + pj_over_rhoj2) * grad_w;
}

// With the kernel gradient correction (kernel_correction.h): each particle's pressure is taken
// with its own L, −Σ m_j (p_i/ρ_i² L_i + p_j/ρ_j² L_j) ∇_iW_ij, as SPHinXsys's kernel-corrected
// pressure relaxation pairs p_i B_i + p_j B_j: still antisymmetric in i and j, so momentum stays
// conserved pairwise, and the plain form where L = I.
inline Vec2 corrected_pressure_acceleration(Real mj, Real pi_over_rhoi2, Real pj_over_rhoj2,
                                            const Eigen::Matrix<Real, 2, 2>& li,
                                            const Eigen::Matrix<Real, 2, 2>& lj, const Vec2& grad_w) {
  return -mj * (pi_over_rhoi2 * (li * grad_w) + pj_over_rhoj2 * (lj * grad_w));
}

}  // namespace overtop::solver
