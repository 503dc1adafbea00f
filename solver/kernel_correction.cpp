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
    CorrectionMatrixSum m;
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      m.add(p.mass[uj] / p.density[uj], rij, ctx.kernel.gradient_factor(r));
    });
    out[ui] = regularised_correction(m.matrix(), min_determinant);
  }
}

}  // namespace overtop::solver
