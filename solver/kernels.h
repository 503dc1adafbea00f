#pragma once
// Smoothing kernels normalised in 2D, support 2h. ∇W_ij = r_ij · gradient_factor(|r_ij|).
#include <cmath>

#include "spec.h"
#include "types.h"

namespace overtop::solver {

class Kernel {
 public:
  Kernel(KernelKind kind, Real h) : kind_(kind), h_(h), inv_h_(1.0 / h) {
    const Real h2 = h * h;
    norm_ = (kind == KernelKind::WendlandC2) ? 7.0 / (4.0 * kPi * h2) : 10.0 / (7.0 * kPi * h2);
    norm_over_h2_ = norm_ / h2;
  }

  Real h() const { return h_; }
  Real support() const { return 2.0 * h_; }
  KernelKind kind() const { return kind_; }
  // gradient_factor's constants, for the SIMD rates pass (rates_simd.h).
  Real inv_h() const { return inv_h_; }
  Real norm_over_h2() const { return norm_over_h2_; }

  Real value(Real r) const {
    const Real q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (kind_ == KernelKind::WendlandC2) {
      const Real a = 1.0 - 0.5 * q;
      const Real a2 = a * a;
      return norm_ * a2 * a2 * (2.0 * q + 1.0);
    }
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const Real b = 2.0 - q;
    return norm_ * 0.25 * b * b * b;
  }

  // dW/dr divided by r, so that ∇_i W_ij = (r_i − r_j) · gradient_factor(r); finite at r → 0.
  Real gradient_factor(Real r) const {
    const Real q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (kind_ == KernelKind::WendlandC2) {
      const Real a = 1.0 - 0.5 * q;
      return -5.0 * norm_over_h2_ * a * a * a;  // dW/dq = −5 q a³ ⇒ dW/dr / r = −5 a³ / h²
    }
    if (q < 1.0) return norm_over_h2_ * (-3.0 + 2.25 * q);
    const Real b = 2.0 - q;
    return r > 0.0 ? -norm_over_h2_ * 0.75 * b * b / q : 0.0;
  }

 private:
  KernelKind kind_;
  Real h_;
  Real inv_h_;
  Real norm_;
  Real norm_over_h2_;
};

}  // namespace overtop::solver
