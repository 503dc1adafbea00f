// Compiled once per instruction set by Highway's foreach_target (solver/wall_extrapolation_simd.h).
// The pair terms are the scalar loop's (wall_boundary.cpp), in its order within a pair: change
// both together (tests/unit/simd_passes_test.cpp compares them).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "solver/wall_extrapolation_simd.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include "solver/simd_candidates-inl.h"
#include "solver/wall_extrapolation_simd.h"

HWY_BEFORE_NAMESPACE();
namespace overtop::solver::HWY_NAMESPACE {

namespace {

template <bool kWendland>
void wall_sums_contiguous(const WallSumsInput& in, Index first, Index last, WallSums* out) {
  using V = hn::Vec<SimdD>;
  const SimdD d;
  const V support2 = hn::Set(d, in.support2), inv_h = hn::Set(d, in.inv_h), norm = hn::Set(d, in.norm);
  const V zero = hn::Zero(d);
  for (Index i = first; i < last; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(in.kind[ui])) continue;
    const V xi = hn::Set(d, in.position[2 * ui]), yi = hn::Set(d, in.position[2 * ui + 1]);
    V w_sum = zero, p_sum = zero, ux_sum = zero, uy_sum = zero, rx_sum = zero, ry_sum = zero;
    for_each_candidate_block(*in.grid, in.position[2 * ui], in.position[2 * ui + 1], in.count,
                             [&](const CandidateBlock& block, hn::Mask<SimdD> lanes) HWY_ATTR __attribute__((always_inline)) {
        const auto fluid = hn::And(block.fluid(in.kind), lanes);
        if (hn::AllFalse(d, fluid)) return;  // the wall's own layers: most blocks
        const auto [rx, ry, r2, pairs] = pairs_in_support(block, fluid, in.position, xi, yi, i, support2);
        if (hn::AllFalse(d, pairs)) return;
        const V w = hn::IfThenElseZero(pairs, kernel_value<kWendland>(hn::Mul(hn::Sqrt(r2), inv_h), norm));
        V ux, uy;
        block.load2(in.velocity, ux, uy);
        // Wall lanes are not read: other threads are writing those walls' pressure and density.
        const V rho = block.load_only(pairs, in.density, i);
        w_sum = hn::Add(w_sum, w);
        p_sum = hn::Add(p_sum, hn::Mul(block.load_only(pairs, in.pressure, i), w));
        ux_sum = hn::Add(ux_sum, hn::Mul(ux, w));
        uy_sum = hn::Add(uy_sum, hn::Mul(uy, w));
        rx_sum = hn::Add(rx_sum, hn::Mul(hn::Mul(rho, rx), w));
        ry_sum = hn::Add(ry_sum, hn::Mul(hn::Mul(rho, ry), w));
      });
    WallSums& s = out[i - first];
    s.w = hn::GetLane(hn::SumOfLanes(d, w_sum));
    s.p = hn::GetLane(hn::SumOfLanes(d, p_sum));
    s.ux = hn::GetLane(hn::SumOfLanes(d, ux_sum));
    s.uy = hn::GetLane(hn::SumOfLanes(d, uy_sum));
    s.rho_rx = hn::GetLane(hn::SumOfLanes(d, rx_sum));
    s.rho_ry = hn::GetLane(hn::SumOfLanes(d, ry_sum));
  }
}

}  // namespace

void ComputeWallSums(const WallSumsInput& in, Index first, Index last, WallSums* out) {
  if (in.wendland) return wall_sums_contiguous<true>(in, first, last, out);
  wall_sums_contiguous<false>(in, first, last, out);
}

}  // namespace overtop::solver::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace overtop::solver {

HWY_EXPORT(ComputeWallSums);

void compute_wall_sums_simd(const WallSumsInput& in, Index first, Index last, WallSums* out) {
  HWY_DYNAMIC_DISPATCH(ComputeWallSums)(in, first, last, out);
}

}  // namespace overtop::solver
#endif
