// Compiled once per instruction set by Highway's foreach_target (solver/rates_simd.h). The terms
// are the scalar pass's (wcsph_scheme.cpp and the pair terms it calls), in its order within a
// pair: change both together (tests/unit/simd_passes_test.cpp compares them).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "solver/rates_simd.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include <algorithm>

#include "solver/rates_simd.h"
#include "solver/simd_candidates-inl.h"

HWY_BEFORE_NAMESPACE();
namespace overtop::solver::HWY_NAMESPACE {

namespace {

using D = SimdD;
using DI = SimdDI;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// Lanes over j: particle i's candidates are three contiguous index ranges of the cell-sorted
// arrays (NeighborGrid::candidate_ranges), loaded as vectors (a Vec2 array as two interleaved
// ones); a block that would read past the arrays' end gathers instead. Each lane sums its own
// candidates, the lanes are added at the end: a fixed order for a given vector width.
template <bool kArtificial, bool kDiffusion, bool kCorrected, bool kWendland>
void rates_contiguous(const RatesInput& in, Index first, Index last) {
  const D d;
  const V support2 = hn::Set(d, in.support2), eta2 = hn::Set(d, in.eta2), inv_h = hn::Set(d, in.inv_h);
  const V norm = hn::Set(d, in.norm_over_h2), zero = hn::Zero(d);
  const V two = hn::Set(d, 2.0), half = hn::Set(d, 0.5), four = hn::Set(d, 4.0);
  for (Index i = first; i < last; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(in.kind[ui])) {
      in.acceleration[2 * ui] = 0.0;
      in.acceleration[2 * ui + 1] = 0.0;
      in.density_rate[ui] = 0.0;
      continue;
    }
    const V xi = hn::Set(d, in.position[2 * ui]), yi = hn::Set(d, in.position[2 * ui + 1]);
    const V vix = hn::Set(d, in.velocity[2 * ui]), viy = hn::Set(d, in.velocity[2 * ui + 1]);
    const double rho_i = in.density[ui];
    const V rhoi = hn::Set(d, rho_i);
    const V pi_rho2 = hn::Set(d, in.p_over_rho2[ui]);
    const V mui = hn::Set(d, rho_i * in.nu_effective[ui]);
    const V mui_wall = hn::Set(d, rho_i * (in.nu_water + in.nu_turbulent[ui]));
    const V rho_hydro_i = hn::Set(d, kDiffusion ? in.rho_hydro[ui] : 0.0);
    V li00 = zero, li10 = zero, li01 = zero, li11 = zero;
    if constexpr (kCorrected) {
      li00 = hn::Set(d, in.correction[4 * ui]);
      li10 = hn::Set(d, in.correction[4 * ui + 1]);
      li01 = hn::Set(d, in.correction[4 * ui + 2]);
      li11 = hn::Set(d, in.correction[4 * ui + 3]);
    }
    V ax = zero, ay = zero, drho = zero;
    for_each_candidate_block(*in.grid, in.position[2 * ui], in.position[2 * ui + 1], in.count,
                             [&](const CandidateBlock& block, M lanes) HWY_ATTR __attribute__((always_inline)) {
        const auto [rx, ry, r2_raw, in_support] = pairs_in_support(block, lanes, in.position, xi, yi, i, support2);
        if (hn::AllFalse(d, in_support)) return;
        V vjx, vjy, pvx, pvy, wvx, wvy, l00, l10, l01, l11, volj, rho_hydro_j, nu_j;
        block.load2(in.velocity, vjx, vjy);
        block.load2(in.prescribed_velocity, pvx, pvy);
        if constexpr (!kArtificial) block.load2(in.wall_velocity, wvx, wvy);
        if constexpr (kCorrected) block.load4(in.correction, l00, l10, l01, l11);
        const V mj = block.load(in.mass), rhoj = block.load(in.density), pj_rho2 = block.load(in.p_over_rho2);
        if constexpr (kDiffusion) {
          volj = block.load(in.volume);
          rho_hydro_j = block.load(in.rho_hydro);
        }
        if constexpr (!kArtificial) nu_j = block.load(in.nu_effective);
        const M fluid_j = block.fluid(in.kind);
        const V r = hn::Sqrt(r2_raw);
        const V q = hn::Mul(r, inv_h);
        // Zero outside the support: every term below vanishes there.
        const V f = hn::IfThenElseZero(in_support, gradient_factor<kWendland>(r, q, norm));
        const V gwx = hn::Mul(rx, f), gwy = hn::Mul(ry, f);
        const V r2 = hn::Mul(r, r);
        const V wx = hn::IfThenElse(fluid_j, vjx, pvx), wy = hn::IfThenElse(fluid_j, vjy, pvy);
        const V uwx = hn::Sub(vix, wx), uwy = hn::Sub(viy, wy);
        drho = hn::Add(drho, hn::Mul(mj, hn::Add(hn::Mul(uwx, gwx), hn::Mul(uwy, gwy))));
        if constexpr (kDiffusion) {
          const V dyn = hn::Sub(hn::Sub(rhoj, rhoi), hn::Sub(rho_hydro_j, rho_hydro_i));
          const V rate = hn::Mul(
              hn::Div(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, in.delta_h_c0), two), dyn), hn::Mul(hn::Neg(r2), f)),
                      hn::Add(r2, eta2)),
              volj);
          drho = hn::Add(drho, hn::IfThenElseZero(fluid_j, rate));
        }
        if constexpr (kCorrected) {
          const V lix = hn::Add(hn::Mul(li00, gwx), hn::Mul(li01, gwy)), liy = hn::Add(hn::Mul(li10, gwx), hn::Mul(li11, gwy));
          const V ljx = hn::Add(hn::Mul(l00, gwx), hn::Mul(l01, gwy)), ljy = hn::Add(hn::Mul(l10, gwx), hn::Mul(l11, gwy));
          const V neg_mj = hn::Neg(mj);
          ax = hn::Add(ax, hn::Mul(neg_mj, hn::Add(hn::Mul(pi_rho2, lix), hn::Mul(pj_rho2, ljx))));
          ay = hn::Add(ay, hn::Mul(neg_mj, hn::Add(hn::Mul(pi_rho2, liy), hn::Mul(pj_rho2, ljy))));
        } else {
          const V s = hn::Mul(hn::Neg(mj), hn::Add(pi_rho2, pj_rho2));
          ax = hn::Add(ax, hn::Mul(s, gwx));
          ay = hn::Add(ay, hn::Mul(s, gwy));
        }
        if constexpr (kArtificial) {
          const V ur = hn::Add(hn::Mul(uwx, rx), hn::Mul(uwy, ry));
          const V mu = hn::Div(hn::Mul(hn::Set(d, in.h), ur), hn::Add(r2, eta2));
          const V rho_mean = hn::Mul(half, hn::Add(rhoi, rhoj));
          const V pi_ij = hn::Div(hn::Mul(hn::Mul(hn::Set(d, -in.alpha), hn::Set(d, in.c0)), mu), rho_mean);
          const V s = hn::IfThenElseZero(hn::Lt(ur, zero), hn::Mul(hn::Neg(mj), pi_ij));
          ax = hn::Add(ax, hn::Mul(s, gwx));
          ay = hn::Add(ay, hn::Mul(s, gwy));
        } else {
          const V ux = hn::Sub(vix, hn::IfThenElse(fluid_j, vjx, wvx));
          const V uy = hn::Sub(viy, hn::IfThenElse(fluid_j, vjy, wvy));
          const V mu_i = hn::IfThenElse(fluid_j, mui, mui_wall);
          const V mu_j = hn::IfThenElse(fluid_j, hn::Mul(rhoj, nu_j), hn::Mul(hn::Div(rhoj, rhoi), mui_wall));
          const V rho_sum = hn::Add(rhoi, rhoj);
          const V s = hn::Div(hn::Mul(hn::Div(hn::Mul(hn::Mul(mj, four), hn::Add(mu_i, mu_j)), hn::Mul(rho_sum, rho_sum)),
                                      hn::Mul(r2, f)),
                              hn::Add(r2, eta2));
          ax = hn::Add(ax, hn::Mul(s, ux));
          ay = hn::Add(ay, hn::Mul(s, uy));
        }
      });
    in.acceleration[2 * ui] = in.gravity_x + hn::GetLane(hn::SumOfLanes(d, ax));
    in.acceleration[2 * ui + 1] = in.gravity_y + hn::GetLane(hn::SumOfLanes(d, ay));
    in.density_rate[ui] = hn::GetLane(hn::SumOfLanes(d, drho));
  }
}

}  // namespace

void ComputeRates(const RatesInput& in, Index first, Index last) {
  // One instance per switch, as the scalar pass: no choice is a branch inside the pair loop.
  const int key = (in.artificial ? 8 : 0) | (in.diffusion ? 4 : 0) | (in.corrected ? 2 : 0) | (in.wendland ? 1 : 0);
  switch (key) {
    case 0: return rates_contiguous<false, false, false, false>(in, first, last);
    case 1: return rates_contiguous<false, false, false, true>(in, first, last);
    case 2: return rates_contiguous<false, false, true, false>(in, first, last);
    case 3: return rates_contiguous<false, false, true, true>(in, first, last);
    case 4: return rates_contiguous<false, true, false, false>(in, first, last);
    case 5: return rates_contiguous<false, true, false, true>(in, first, last);
    case 6: return rates_contiguous<false, true, true, false>(in, first, last);
    case 7: return rates_contiguous<false, true, true, true>(in, first, last);
    case 8: return rates_contiguous<true, false, false, false>(in, first, last);
    case 9: return rates_contiguous<true, false, false, true>(in, first, last);
    case 10: return rates_contiguous<true, false, true, false>(in, first, last);
    case 11: return rates_contiguous<true, false, true, true>(in, first, last);
    case 12: return rates_contiguous<true, true, false, false>(in, first, last);
    case 13: return rates_contiguous<true, true, false, true>(in, first, last);
    case 14: return rates_contiguous<true, true, true, false>(in, first, last);
    default: return rates_contiguous<true, true, true, true>(in, first, last);
  }
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace overtop::solver::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace overtop::solver {

HWY_EXPORT(ComputeRates);
HWY_EXPORT(TargetName);

void compute_rates_simd(const RatesInput& in, Index first, Index last) {
  HWY_DYNAMIC_DISPATCH(ComputeRates)(in, first, last);
}

const char* rates_simd_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace overtop::solver
#endif
