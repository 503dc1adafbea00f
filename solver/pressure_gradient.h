#pragma once
// Symmetric SPH pressure force, −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_iW_ij: conserves momentum pairwise.
#include "types.h"

namespace overtop::solver {

inline Vec2 pressure_acceleration(Real mj, Real pi, Real rhoi, Real pj, Real rhoj, const Vec2& grad_w) {
  return -mj * (pi / (rhoi * rhoi) + pj / (rhoj * rhoj)) * grad_w;
}

}  // namespace overtop::solver
