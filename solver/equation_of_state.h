#pragma once
// Tait equation of state, p = B((ρ/ρ0)^γ − 1), B = c0² ρ0 / γ, γ = 7.
#include <cmath>

#include "types.h"

namespace overtop::solver {

class EquationOfState {
 public:
  EquationOfState(Real rho0, Real c0) : rho0_(rho0), c0_(c0), b_(c0 * c0 * rho0 / kGamma) {}

  Real pressure(Real rho) const {
    const Real r = rho / rho0_;
    const Real r2 = r * r;
    return b_ * (r2 * r2 * r2 * r - 1.0);
  }
  Real density(Real p) const { return rho0_ * std::pow(std::max(1.0 + p / b_, 1e-6), 1.0 / kGamma); }

  Real rho0() const { return rho0_; }
  Real c0() const { return c0_; }
  Real b() const { return b_; }
  static constexpr Real kGamma = 7.0;

 private:
  Real rho0_, c0_, b_;
};

}  // namespace overtop::solver
