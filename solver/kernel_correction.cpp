#include "kernel_correction.h"

#include <Eigen/LU>

#include <algorithm>

namespace overtop::solver {

namespace {
constexpr Real kBlendWidth = 0.2;  // of det M, from I to the full inverse
}

Mat2 regularised_correction(const Mat2& m, Real min_determinant) {
  const Real det = m.determinant();
  const Real s = std::clamp((det - min_determinant) / kBlendWidth, 0.0, 1.0);
  if (s <= 0.0) return Mat2::Identity();
  Mat2 inverse;
  inverse << m(1, 1), -m(0, 1), -m(1, 0), m(0, 0);
  inverse /= det;
  return (1.0 - s) * Mat2::Identity() + s * inverse;
}

void compute_kernel_correction(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                               Real min_determinant, std::vector<Mat2>& out) {
  const Index n = static_cast<Index>(p.size());
  out.resize(p.size());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      out[ui] = Mat2::Identity();
      continue;
    }
    // M = Σ V_j (r_j − r_i) ⊗ ∇_iW_ij = −Σ V_j F r_ij ⊗ r_ij: symmetric.
    Real xx = 0.0, xy = 0.0, yy = 0.0;
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real c = -(p.mass[uj] / p.density[uj]) * ctx.kernel.gradient_factor(r);
      xx += c * rij[0] * rij[0];
      xy += c * rij[0] * rij[1];
      yy += c * rij[1] * rij[1];
    });
    Mat2 m;
    m << xx, xy, xy, yy;
    out[ui] = regularised_correction(m, min_determinant);
  }
}

}  // namespace overtop::solver
