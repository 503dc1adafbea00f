#pragma once
// Symmetric SPH pressure force, −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_iW_ij: conserves momentum pairwise.
#include "types.h"

namespace overtop::solver {

// Takes p/ρ² of both particles, which the caller computes once per particle.
inline Vec2 pressure_acceleration(Real mj, Real pi_over_rhoi2, Real pj_over_rhoj2, const Vec2& grad_w) {
  return -mj * (pi_over_rhoi2 + pj_over_rhoj2) * grad_w;
}

}  // namespace overtop::solver
