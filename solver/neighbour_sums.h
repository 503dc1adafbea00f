#pragma once
// The per-particle neighbour sums that come before the forces: the kernel sum (free-surface
// detection), the SPS velocity gradient and the kernel correction's M_i, any of them in one loop,
// since they read the same pairs (as two loops the first two made a wave step half as costly
// again; the correction's own loop was a fifth of a step: docs/performance.md). Each sum is the
// one its own loop makes, in the same pair order, so the fields are the same to the bit.
#include "kernel_correction.h"
#include "kernel_sum.h"
#include "sps_turbulence.h"

namespace overtop::solver {

template <bool kKernelSum, bool kSps, bool kCorrection = false>
void compute_neighbour_sums(Particles& p, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& sps,
                            const CorrectionTarget& correction = {}) {
  const Index n = static_cast<Index>(p.size());
  const Real l2 = (sps.cs * ctx.dr0) * (sps.cs * ctx.dr0);
  if constexpr (kCorrection) correction.out->resize(p.size());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      if constexpr (kKernelSum) store_wall_kernel_sum(p, ui);
      if constexpr (kCorrection) (*correction.out)[ui] = Mat2::Identity();
      continue;
    }
    KernelSumSums sums = start_kernel_sum(p, ui, ctx.kernel);
    VelocityGradientSum gradient;
    CorrectionMatrixSum matrix;
    const Vec2 vi = p.velocity[ui];
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real vj = p.mass[uj] / p.density[uj];
      const Real f = ctx.kernel.gradient_factor(r);
      if constexpr (kKernelSum) sums.add(vj, rij, r, f, ctx.kernel);
      if constexpr (kSps) {
        gradient.add(vj, viscous_velocity(p, uj) - vi, rij, f);
        if (sps.van_driest_a > 0.0 && !is_fluid(p.kind[uj])) gradient.add_wall(r, ctx.dr0);
      }
      if constexpr (kCorrection) matrix.add(vj, rij, f);
    });
    if constexpr (kKernelSum) store_kernel_sum(p, ui, sums);
    if constexpr (kSps) store_sps_turbulence(p, ui, gradient, l2, sps);
    if constexpr (kCorrection)
      (*correction.out)[ui] = regularised_correction(matrix.matrix(), correction.min_determinant);
  }
}

}  // namespace overtop::solver
