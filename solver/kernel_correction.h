#pragma once
// Kernel gradient correction (Bonet & Lok 1999; the CSPH / "renormalised" gradient of Randles &
// Libersky 1996): L_i = M_i⁻¹ with M_i = Σ_j V_j (r_j − r_i) ⊗ ∇_iW_ij, so that L_i ∇_iW_ij
// differentiates any linear field exactly, also where the support is truncated. WCSPH applies it
// in its pressure force (issue 26), a stage of its own after the neighbour search.
//
// At a free surface M_i is ill-conditioned: det M ≈ 0.37 on the top row of a lattice at h =
// 1.3 dr0, 0.34 at 2 dr0 (0.88 and 0.65 one row below, 0.95 and 1.0 in the bulk), and on a
// splash or a lone particle near 0. Full correction there amplifies the one-sided sums
// by 2×. So L_i blends from I at det ≤ min_determinant to M_i⁻¹ at det ≥ min_determinant + 0.2:
// the default 0.4 leaves the top row of a flat surface uncorrected and corrects the rows under
// it. Schulze et al. (2025) apply the correction in a surface layer only, to save its cost; here
// it is computed for every fluid particle (in the bulk L ≈ I, so that restriction would change
// the result little): simpler, and the cost is measured (docs/performance.md). Its sums read the
// same pairs as the kernel sum and the SPS gradient, so WCSPH carries them in that loop
// (neighbour_sums.h); compute_kernel_correction is the loop of its own, for runs without either.
#include <vector>

#include "sph_context.h"

namespace overtop::solver {

using Mat2 = Eigen::Matrix<Real, 2, 2>;

/// The blend of I and M⁻¹ above; I when det M ≤ min_determinant.
Mat2 regularised_correction(const Mat2& m, Real min_determinant);

// M_i of one particle, pair by pair, so that another neighbour loop can carry it along.
// M = Σ V_j (r_j − r_i) ⊗ ∇_iW_ij = −Σ V_j F r_ij ⊗ r_ij: symmetric, three sums.
struct CorrectionMatrixSum {
  Real xx = 0.0, xy = 0.0, yy = 0.0;
  void add(Real vj, const Vec2& rij, Real grad_factor) {
    const Real c = -vj * grad_factor;
    xx += c * rij[0] * rij[0];
    xy += c * rij[0] * rij[1];
    yy += c * rij[1] * rij[1];
  }
  Mat2 matrix() const {
    Mat2 m;
    m << xx, xy, xy, yy;
    return m;
  }
};

// Where a loop that carries the sums stores L: out[i] for every particle (I on walls, as
// compute_kernel_correction). No out: the loop computes no correction.
struct CorrectionTarget {
  std::vector<Mat2>* out = nullptr;
  Real min_determinant = 0.4;
};

/// L_i of every particle: fluid from its fluid and wall neighbours, walls I (their pressure is
/// extrapolated from the fluid, which the fluid rows' L already corrects). Writes out[i] only.
void compute_kernel_correction(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                               Real min_determinant, std::vector<Mat2>& out);

/// The corrected gradient of a per-particle field at i: Σ_j V_j (f_j − f_i) L_i ∇_iW_ij, over
/// fluid and wall neighbours; exact for a linear f where L_i = M_i⁻¹. With L_i = I it is the
/// plain first-order-difference SPH gradient. Units of f per m.
template <class Field>
Vec2 corrected_gradient(const Particles& p, const NeighborGrid& grid, const SphContext& ctx, const Mat2& li,
                        Index i, const Field& f) {
  const Real fi = f(static_cast<std::size_t>(i));
  Vec2 g = Vec2::Zero();
  for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
    const auto uj = static_cast<std::size_t>(j);
    g += (p.mass[uj] / p.density[uj]) * (f(uj) - fi) * (rij * ctx.kernel.gradient_factor(r));
  });
  return li * g;
}

}  // namespace overtop::solver
