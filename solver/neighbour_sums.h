#pragma once
// The per-particle neighbour sums that come before the forces: the kernel sum (free-surface
// detection), the SPS velocity gradient and the kernel correction's M_i, any of them in one loop,
// since they read the same pairs (as two loops the first two made a wave step half as costly
// again; the correction's own loop was a fifth of a step: docs/performance.md). Each sum is the
// one its own loop makes, in the same pair order, so the fields are the same to the bit. The
// pairs are summed in SIMD (neighbour_sums_simd.h), in the order of the lanes; `simd` = false
// keeps the scalar loop, the reference the SIMD pass is tested against.
#include <algorithm>

#include "kernel_correction.h"
#include "kernel_sum.h"
#include "neighbour_sums_simd.h"
#include "sps_turbulence.h"

namespace overtop::solver {

template <bool kKernelSum, bool kSps, bool kCorrection, class P>
void compute_neighbour_sums_in_simd(P& p, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& sps,
                                    const CorrectionTarget& correction) {
  const Index n = static_cast<Index>(p.size());
  const Real l2 = (sps.cs * ctx.dr0) * (sps.cs * ctx.dr0);
  // V_j = m_j / ρ_j once per particle rather than once per pair.
  std::vector<Real> volume(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) volume[static_cast<std::size_t>(i)] = p.mass[static_cast<std::size_t>(i)] / p.density[static_cast<std::size_t>(i)];
  NeighbourSumsInput in;
  in.position = p.position.data()->data();
  in.velocity = p.velocity.data()->data();
  in.wall_velocity = p.wall_velocity.data()->data();
  in.volume = volume.data();
  in.kind = p.kind.data();
  in.grid = &grid;
  in.count = n;
  in.support2 = ctx.support2;
  in.inv_h = ctx.kernel.inv_h();
  in.norm = ctx.kernel.value(0.0);
  in.norm_over_h2 = ctx.kernel.norm_over_h2();
  in.dr0 = ctx.dr0;
  in.wendland = ctx.kernel.kind() == KernelKind::WendlandC2;
  in.kernel_sum = kKernelSum;
  in.sps = kSps;
  in.wall_distance = kSps && sps.van_driest_a > 0.0;
  in.correction = kCorrection;
  const Index chunks = (n + kNeighbourChunk - 1) / kNeighbourChunk;
#pragma omp parallel for schedule(dynamic, 1)
  for (Index c = 0; c < chunks; ++c) {
    const Index first = c * kNeighbourChunk, last = std::min<Index>(n, first + kNeighbourChunk);
    NeighbourSums out[kNeighbourChunk];
    compute_neighbour_sums_simd(in, first, last, out);
    for (Index i = first; i < last; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const NeighbourSums& s = out[i - first];
      if (!is_fluid(p.kind[ui])) {
        if constexpr (kKernelSum) store_wall_kernel_sum(p, ui);
        if constexpr (kCorrection) (*correction.out)[ui] = Mat2::Identity();
        continue;
      }
      if constexpr (kKernelSum) {
        KernelSumSums sums = start_kernel_sum(p, ui, ctx.kernel);
        sums.lambda += s.lambda;
        sums.divergence = s.divergence;
        sums.count = s.count;
        store_kernel_sum(p, ui, sums);
      }
      if constexpr (kSps) {
        VelocityGradientSum gradient;
        gradient.grad << s.grad[0], s.grad[2], s.grad[1], s.grad[3];
        if (in.wall_distance) gradient.wall_distance = s.wall_distance;
        store_sps_turbulence(p, ui, gradient, l2, sps);
      }
      if constexpr (kCorrection)
        (*correction.out)[ui] =
            regularised_correction(CorrectionMatrixSum{s.mxx, s.mxy, s.myy}.matrix(), correction.min_determinant);
    }
  }
}

// P is const Particles when only L is computed (nothing of p is written then).
template <bool kKernelSum, bool kSps, bool kCorrection = false, class P = Particles>
void compute_neighbour_sums(P& p, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& sps,
                            const CorrectionTarget& correction = {}, bool simd = true) {
  const Index n = static_cast<Index>(p.size());
  const Real l2 = (sps.cs * ctx.dr0) * (sps.cs * ctx.dr0);
  if constexpr (kCorrection) correction.out->resize(p.size());
  if (simd) return compute_neighbour_sums_in_simd<kKernelSum, kSps, kCorrection>(p, grid, ctx, sps, correction);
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
