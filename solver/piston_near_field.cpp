#include "piston_near_field.h"

#include <cmath>

#include "coastal/linear_wave_theory.h"

namespace overtop::solver {

// Potential φ = A cosh k(d+z) sin(kx − ωt) + Σ C_n e^{−k_n x} cos k_n(d+z) cos ωt with
// ∂φ/∂x = (S/2) ω cos ωt on the face, projected on each mode (orthogonal over the depth):
// A = (Sω/2) sinh kd / (k² N_0), C_n = −(Sω/2) sin k_n d / (k_n² N_n), N = ∫ mode² dz;
// η = −(1/g) ∂φ/∂t at z = 0.
Real piston_near_field(Real omega, Real depth, Real x, Real g, int modes) {
  if (!(omega > 0.0 && depth > 0.0 && g > 0.0)) return 0.0;
  const Real d = depth, w2 = omega * omega;
  const Real k = coastal::wave_number(omega, d, g);
  const Real n0 = (2.0 * k * d + std::sinh(2.0 * k * d)) / (4.0 * k);
  const Real a = 0.5 * omega * std::sinh(k * d) / (k * k * n0);  // per unit stroke
  const Real progressive = omega * a * std::cosh(k * d) / g;     // H/2 per unit stroke
  if (!std::isfinite(progressive) || progressive <= 0.0) return 0.0;
  Real evanescent = 0.0;
  for (int n = 1; n <= modes; ++n) {
    // ω² + g q tan q / d = 0 has one root q = k_n d in ((n − ½)π, nπ), where it rises through 0.
    Real lo = (n - 0.5) * kPi + 1e-12, hi = n * kPi - 1e-12;
    for (int it = 0; it < 60; ++it) {
      const Real q = 0.5 * (lo + hi);
      if (w2 + g * (q / d) * std::tan(q) > 0.0) hi = q;
      else lo = q;
    }
    const Real q = 0.5 * (lo + hi), kn = q / d;
    const Real nn = (2.0 * q + std::sin(2.0 * q)) / (4.0 * kn);
    const Real cn = -0.5 * omega * std::sin(q) / (kn * kn * nn);
    evanescent += omega * cn * std::cos(q) / g * std::exp(-kn * x);
  }
  return evanescent / progressive;
}

}  // namespace overtop::solver
