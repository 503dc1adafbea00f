#pragma once
// Monaghan (1992) artificial viscosity, the alternative to laminar + SPS used for like-for-like
// runs against DualSPHysics: Π_ij = −α c0 h (u_ij·r_ij)/(ρ̄_ij (|r_ij|²+η²)) on approaching pairs.
#include "types.h"

namespace overtop::solver {

inline Vec2 artificial_viscosity_acceleration(Real mj, Real alpha, Real c0, Real h, Real rho_mean,
                                              const Vec2& rij, Real r2, Real eta2, const Vec2& uij,
                                              const Vec2& grad_w) {
  const Real ur = uij.dot(rij);
  if (ur >= 0.0) return Vec2::Zero();
  const Real mu = h * ur / (r2 + eta2);
  const Real pi_ij = -alpha * c0 * mu / rho_mean;
  return -mj * pi_ij * grad_w;
}

}  // namespace overtop::solver
