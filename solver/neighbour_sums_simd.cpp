// Compiled once per instruction set by Highway's foreach_target (solver/neighbour_sums_simd.h).
// The pair terms are the scalar loop's (neighbour_sums.h and the sums it carries), with the sums
// as fused multiply-adds: change both together (tests/unit/simd_passes_test.cpp compares them).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "solver/neighbour_sums_simd.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include <limits>

#include "solver/neighbour_sums_simd.h"
#include "solver/simd_candidates-inl.h"

HWY_BEFORE_NAMESPACE();
namespace overtop::solver::HWY_NAMESPACE {

namespace {

template <bool kKernelSum, bool kSps, bool kCorrection, bool kWendland>
void sums_contiguous(const NeighbourSumsInput& in, Index first, Index last, NeighbourSums* out) {
  using V = hn::Vec<SimdD>;
  const SimdD d;
  const V support2 = hn::Set(d, in.support2), inv_h = hn::Set(d, in.inv_h);
  const V norm = hn::Set(d, in.norm), norm_over_h2 = hn::Set(d, in.norm_over_h2), zero = hn::Zero(d);
  const V half_dr0 = hn::Set(d, 0.5 * in.dr0), infinity = hn::Set(d, std::numeric_limits<double>::infinity());
  for (Index i = first; i < last; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(in.kind[ui])) continue;
    const V xi = hn::Set(d, in.position[2 * ui]), yi = hn::Set(d, in.position[2 * ui + 1]);
    const V vix = hn::Set(d, in.velocity[2 * ui]), viy = hn::Set(d, in.velocity[2 * ui + 1]);
    V lambda = zero, divergence = zero, g00 = zero, g10 = zero, g01 = zero, g11 = zero;
    V wall = infinity, mxx = zero, mxy = zero, myy = zero;
    std::size_t count = 0;
    for_each_candidate_block(*in.grid, in.position[2 * ui], in.position[2 * ui + 1], in.count,
                             [&](const CandidateBlock& block, hn::Mask<SimdD> lanes) HWY_ATTR __attribute__((always_inline)) {
        const auto [rx, ry, r2, in_support] = pairs_in_support(block, lanes, in.position, xi, yi, i, support2);
        if (hn::AllFalse(d, in_support)) return;
        const V r = hn::Sqrt(r2);
        const V q = hn::Mul(r, inv_h);
        // V_j zero outside the support: every term below vanishes there.
        const V vj = hn::IfThenElseZero(in_support, block.load(in.volume));
        const V f = gradient_factor<kWendland>(r, q, norm_over_h2);
        if constexpr (kKernelSum) {
          lambda = hn::MulAdd(vj, kernel_value<kWendland>(q, norm), lambda);
          divergence = hn::NegMulAdd(hn::Mul(vj, r2), f, divergence);
          count += hn::CountTrue(d, in_support);
        }
        if constexpr (kSps) {
          const auto fluid_j = block.fluid(in.kind);
          V ux, uy, wx, wy;
          block.load2(in.velocity, ux, uy);
          block.load2(in.wall_velocity, wx, wy);
          const V dvx = hn::Mul(vj, hn::Sub(hn::IfThenElse(fluid_j, ux, wx), vix));
          const V dvy = hn::Mul(vj, hn::Sub(hn::IfThenElse(fluid_j, uy, wy), viy));
          const V gx = hn::Mul(rx, f), gy = hn::Mul(ry, f);
          g00 = hn::MulAdd(dvx, gx, g00);
          g10 = hn::MulAdd(dvy, gx, g10);
          g01 = hn::MulAdd(dvx, gy, g01);
          g11 = hn::MulAdd(dvy, gy, g11);
          if (in.wall_distance) {
            const V y = hn::Max(hn::Sub(r, half_dr0), zero);
            wall = hn::Min(wall, hn::IfThenElse(hn::AndNot(fluid_j, in_support), y, infinity));
          }
        }
        if constexpr (kCorrection) {
          const V c = hn::Neg(hn::Mul(vj, f));
          const V crx = hn::Mul(c, rx);
          mxx = hn::MulAdd(crx, rx, mxx);
          mxy = hn::MulAdd(crx, ry, mxy);
          myy = hn::MulAdd(hn::Mul(c, ry), ry, myy);
        }
      });
    NeighbourSums& s = out[i - first];
    if constexpr (kKernelSum) {
      s.lambda = hn::GetLane(hn::SumOfLanes(d, lambda));
      s.divergence = hn::GetLane(hn::SumOfLanes(d, divergence));
      s.count = static_cast<Index>(count);
    }
    if constexpr (kSps) {
      s.grad[0] = hn::GetLane(hn::SumOfLanes(d, g00));
      s.grad[1] = hn::GetLane(hn::SumOfLanes(d, g10));
      s.grad[2] = hn::GetLane(hn::SumOfLanes(d, g01));
      s.grad[3] = hn::GetLane(hn::SumOfLanes(d, g11));
      s.wall_distance = hn::GetLane(hn::MinOfLanes(d, wall));
    }
    if constexpr (kCorrection) {
      s.mxx = hn::GetLane(hn::SumOfLanes(d, mxx));
      s.mxy = hn::GetLane(hn::SumOfLanes(d, mxy));
      s.myy = hn::GetLane(hn::SumOfLanes(d, myy));
    }
  }
}

}  // namespace

void ComputeNeighbourSums(const NeighbourSumsInput& in, Index first, Index last, NeighbourSums* out) {
  // One instance per switch, as the scalar loop: no choice but the wall distance is a branch in it.
  const int key = (in.kernel_sum ? 8 : 0) | (in.sps ? 4 : 0) | (in.correction ? 2 : 0) | (in.wendland ? 1 : 0);
  switch (key) {
    case 0: return sums_contiguous<false, false, false, false>(in, first, last, out);
    case 1: return sums_contiguous<false, false, false, true>(in, first, last, out);
    case 2: return sums_contiguous<false, false, true, false>(in, first, last, out);
    case 3: return sums_contiguous<false, false, true, true>(in, first, last, out);
    case 4: return sums_contiguous<false, true, false, false>(in, first, last, out);
    case 5: return sums_contiguous<false, true, false, true>(in, first, last, out);
    case 6: return sums_contiguous<false, true, true, false>(in, first, last, out);
    case 7: return sums_contiguous<false, true, true, true>(in, first, last, out);
    case 8: return sums_contiguous<true, false, false, false>(in, first, last, out);
    case 9: return sums_contiguous<true, false, false, true>(in, first, last, out);
    case 10: return sums_contiguous<true, false, true, false>(in, first, last, out);
    case 11: return sums_contiguous<true, false, true, true>(in, first, last, out);
    case 12: return sums_contiguous<true, true, false, false>(in, first, last, out);
    case 13: return sums_contiguous<true, true, false, true>(in, first, last, out);
    case 14: return sums_contiguous<true, true, true, false>(in, first, last, out);
    default: return sums_contiguous<true, true, true, true>(in, first, last, out);
  }
}

}  // namespace overtop::solver::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace overtop::solver {

HWY_EXPORT(ComputeNeighbourSums);

void compute_neighbour_sums_simd(const NeighbourSumsInput& in, Index first, Index last, NeighbourSums* out) {
  HWY_DYNAMIC_DISPATCH(ComputeNeighbourSums)(in, first, last, out);
}

}  // namespace overtop::solver
#endif
