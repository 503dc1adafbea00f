#include "kernel_correction.h"

#include <Eigen/LU>

#include <algorithm>

#include "neighbour_sums.h"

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
  // The loop that carries the kernel sum and SPS, with only M_i: the same L to the bit.
  compute_neighbour_sums<false, false, true>(p, grid, ctx, SpsModel{}, CorrectionTarget{&out, min_determinant});
}

}  // namespace overtop::solver
