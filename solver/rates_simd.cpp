// Compiled once per instruction set by Highway's foreach_target (solver/rates_simd.h). The terms
// are the scalar pass's (wcsph_scheme.cpp and the pair terms it calls), rearranged to one
// division a pair and fused multiply-adds, so they round otherwise: change both together
// (tests/unit/simd_passes_test.cpp compares them within 1e-9 of the largest rate).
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
  const V one = hn::Set(d, 1.0), half = hn::Set(d, 0.5), four = hn::Set(d, 4.0);
  const V minus_two_delta_h_c0 = hn::Set(d, -2.0 * in.delta_h_c0), minus_alpha_c0_h = hn::Set(d, -in.alpha * in.c0 * in.h);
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
    const double nu_wall = in.nu_water + in.nu_turbulent[ui];
    const V mui_wall = hn::Set(d, rho_i * nu_wall), nui_wall = hn::Set(d, nu_wall);
    const V rho_dynamic_i = hn::Set(d, kDiffusion ? rho_i - in.rho_hydro[ui] : 0.0);
    V pl00 = zero, pl10 = zero, pl01 = zero, pl11 = zero;  // p_i/ρ_i² L_i
    if constexpr (kCorrected) {
      const double p = in.p_over_rho2[ui];
      pl00 = hn::Set(d, p * in.correction[4 * ui]);
      pl10 = hn::Set(d, p * in.correction[4 * ui + 1]);
      pl01 = hn::Set(d, p * in.correction[4 * ui + 2]);
      pl11 = hn::Set(d, p * in.correction[4 * ui + 3]);
    }
    V ax = zero, ay = zero, drho = zero;
    for_each_candidate_block(*in.grid, in.position[2 * ui], in.position[2 * ui + 1], in.count,
                             [&](const CandidateBlock& block, M lanes) HWY_ATTR __attribute__((always_inline)) {
        const auto [rx, ry, r2, in_support] = pairs_in_support(block, lanes, in.position, xi, yi, i, support2);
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
        const V r = hn::Sqrt(r2);
        const V q = hn::Mul(r, inv_h);
        // Zero outside the support: every term below vanishes there.
        const V f = hn::IfThenElseZero(in_support, gradient_factor<kWendland>(r, q, norm));
        const V gwx = hn::Mul(rx, f), gwy = hn::Mul(ry, f);
        const V r2f = hn::Mul(r2, f);
        // One division a pair (a division costs what ten multiplications do): 1 / (D (r² + η²)),
        // D the viscous term's denominator, (ρ_i + ρ_j)² or the artificial term's ρ̄_ij; e, the
        // viscous term's r² F / (D (r² + η²)), is with D the δ-SPH term's.
        const V rho_sum = hn::Add(rhoi, rhoj);
        const V denominator = kArtificial ? hn::Mul(half, rho_sum) : hn::Mul(rho_sum, rho_sum);
        const V inv = hn::Div(one, hn::Mul(denominator, hn::Add(r2, eta2)));
        const V e = hn::Mul(r2f, inv);
        const V wx = hn::IfThenElse(fluid_j, vjx, pvx), wy = hn::IfThenElse(fluid_j, vjy, pvy);
        const V uwx = hn::Sub(vix, wx), uwy = hn::Sub(viy, wy);
        drho = hn::MulAdd(mj, hn::MulAdd(uwx, gwx, hn::Mul(uwy, gwy)), drho);
        if constexpr (kDiffusion) {
          const V dyn = hn::Sub(hn::Sub(rhoj, rho_hydro_j), rho_dynamic_i);
          const V rate = hn::Mul(hn::Mul(minus_two_delta_h_c0, dyn), hn::Mul(hn::Mul(e, denominator), volj));
          drho = hn::Add(drho, hn::IfThenElseZero(fluid_j, rate));
        }
        if constexpr (kCorrected) {
          // −m_j (p_i/ρ_i² L_i + p_j/ρ_j² L_j) ∇W, the first matrix once a particle.
          const V a00 = hn::MulAdd(pj_rho2, l00, pl00), a10 = hn::MulAdd(pj_rho2, l10, pl10);
          const V a01 = hn::MulAdd(pj_rho2, l01, pl01), a11 = hn::MulAdd(pj_rho2, l11, pl11);
          const V neg_mj = hn::Neg(mj);
          ax = hn::MulAdd(neg_mj, hn::MulAdd(a00, gwx, hn::Mul(a01, gwy)), ax);
          ay = hn::MulAdd(neg_mj, hn::MulAdd(a10, gwx, hn::Mul(a11, gwy)), ay);
        } else {
          const V s = hn::Mul(hn::Neg(mj), hn::Add(pi_rho2, pj_rho2));
          ax = hn::MulAdd(s, gwx, ax);
          ay = hn::MulAdd(s, gwy, ay);
        }
        if constexpr (kArtificial) {
          const V ur = hn::MulAdd(uwx, rx, hn::Mul(uwy, ry));
          // −α c0 h u·r / ((r² + η²) ρ̄_ij)
          const V pi_ij = hn::Mul(hn::Mul(minus_alpha_c0_h, ur), inv);
          const V s = hn::IfThenElseZero(hn::Lt(ur, zero), hn::Mul(hn::Neg(mj), pi_ij));
          ax = hn::MulAdd(s, gwx, ax);
          ay = hn::MulAdd(s, gwy, ay);
        } else {
          const V ux = hn::Sub(vix, hn::IfThenElse(fluid_j, vjx, wvx));
          const V uy = hn::Sub(viy, hn::IfThenElse(fluid_j, vjy, wvy));
          const V mu_i = hn::IfThenElse(fluid_j, mui, mui_wall);
          // The wall's μ_j = (ρ_j / ρ_i) μ_i,wall = ρ_j (ν + ν_T,i).
          const V mu_j = hn::Mul(rhoj, hn::IfThenElse(fluid_j, nu_j, nui_wall));
          // 4 m_j (μ_i + μ_j) r² F / ((ρ_i + ρ_j)² (r² + η²))
          const V s = hn::Mul(hn::Mul(hn::Mul(mj, four), hn::Add(mu_i, mu_j)), e);
          ax = hn::MulAdd(s, ux, ax);
          ay = hn::MulAdd(s, uy, ay);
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
