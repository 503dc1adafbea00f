#pragma once
// Lo & Shao (2002) laminar + turbulent (+ surface) viscous term with per-particle viscosities
// combined pairwise, so that momentum is conserved:
// (ν_E∇²u)_i = Σ_j m_j · 4(μ_i+μ_j)/(ρ_i+ρ_j)² · (r_ij·∇_iW_ij)/(|r_ij|²+η²) · u_ij,  μ = ρ ν_E.
#include "types.h"

namespace overtop::solver {

// r_ij·∇_iW_ij = r² · gradient_factor(r), so only |r_ij|² and the kernel factor are needed.
inline Vec2 viscous_acceleration(Real mj, Real mui, Real rhoi, Real muj, Real rhoj, Real r2,
                                 Real eta2, Real grad_factor, const Vec2& uij) {
  const Real rho_sum = rhoi + rhoj;
  return (mj * 4.0 * (mui + muj) / (rho_sum * rho_sum) * (r2 * grad_factor) / (r2 + eta2)) * uij;
}

}  // namespace overtop::solver
