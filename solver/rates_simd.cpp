// Compiled once per instruction set by Highway's foreach_target (solver/rates_simd.h). The terms
// are the scalar pass's (wcsph_scheme.cpp and the pair terms it calls), in its order within a
// pair: change both together (tests/unit/rates_simd_test.cpp compares them).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "solver/rates_simd.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

#include <algorithm>

#include "solver/rates_simd.h"

HWY_BEFORE_NAMESPACE();
namespace overtop::solver::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// Lanes over j: particle i's candidates are three contiguous index ranges of the cell-sorted
// arrays (NeighborGrid::candidate_ranges), loaded as vectors (a Vec2 array as two interleaved
// ones); a block that would read past the arrays' end gathers instead. Each lane sums its own
// candidates, the lanes are added at the end: a fixed order for a given vector width.
template <bool kArtificial, bool kDiffusion, bool kCorrected, bool kWendland>
void rates_contiguous(const RatesInput& in, Index first, Index last) {
  const D d;
  const DI di;
  const auto n = static_cast<Index>(hn::Lanes(d));
  const V support2 = hn::Set(d, in.support2), eta2 = hn::Set(d, in.eta2), inv_h = hn::Set(d, in.inv_h);
  const V norm = hn::Set(d, in.norm_over_h2), zero = hn::Zero(d);
  const V two = hn::Set(d, 2.0), half = hn::Set(d, 0.5), four = hn::Set(d, 4.0);
  const hn::Rebind<std::uint8_t, D> d8;
  const hn::Rebind<std::int32_t, D> d32;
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
    Index begin[3], end[3];
    in.grid->candidate_ranges({in.position[2 * ui], in.position[2 * ui + 1]}, begin, end);
    for (int row = 0; row < 3; ++row)
      for (Index j0 = begin[row]; j0 < end[row]; j0 += n) {
        const auto jj = hn::Add(hn::Iota(di, 0), hn::Set(di, j0));
        const M lanes = hn::FirstN(d, static_cast<std::size_t>(end[row] - j0));
        V xj, yj, vjx, vjy, pvx, pvy, wvx, wvy, l00, l10, l01, l11, fluid_v;
        V mj, rhoj, pj_rho2, volj, rho_hydro_j, nu_j;
        if (j0 + n <= in.count) {
          const auto uj = static_cast<std::size_t>(j0);
          hn::LoadInterleaved2(d, in.position + 2 * uj, xj, yj);
          hn::LoadInterleaved2(d, in.velocity + 2 * uj, vjx, vjy);
          hn::LoadInterleaved2(d, in.prescribed_velocity + 2 * uj, pvx, pvy);
          if constexpr (!kArtificial) hn::LoadInterleaved2(d, in.wall_velocity + 2 * uj, wvx, wvy);
          if constexpr (kCorrected) hn::LoadInterleaved4(d, in.correction + 4 * uj, l00, l10, l01, l11);
          mj = hn::LoadU(d, in.mass + uj);
          rhoj = hn::LoadU(d, in.density + uj);
          pj_rho2 = hn::LoadU(d, in.p_over_rho2 + uj);
          if constexpr (kDiffusion) {
            volj = hn::LoadU(d, in.volume + uj);
            rho_hydro_j = hn::LoadU(d, in.rho_hydro + uj);
          }
          if constexpr (!kArtificial) nu_j = hn::LoadU(d, in.nu_effective + uj);
          fluid_v = hn::PromoteTo(d, hn::PromoteTo(d32, hn::LoadU(d8, reinterpret_cast<const std::uint8_t*>(in.kind) + uj)));
        } else {
          const auto jc = hn::Min(jj, hn::Set(di, in.count - 1));
          const auto j2 = hn::Add(jc, jc), j2y = hn::Add(j2, hn::Set(di, 1));
          xj = hn::GatherIndex(d, in.position, j2);
          yj = hn::GatherIndex(d, in.position, j2y);
          vjx = hn::GatherIndex(d, in.velocity, j2);
          vjy = hn::GatherIndex(d, in.velocity, j2y);
          pvx = hn::GatherIndex(d, in.prescribed_velocity, j2);
          pvy = hn::GatherIndex(d, in.prescribed_velocity, j2y);
          if constexpr (!kArtificial) {
            wvx = hn::GatherIndex(d, in.wall_velocity, j2);
            wvy = hn::GatherIndex(d, in.wall_velocity, j2y);
          }
          if constexpr (kCorrected) {
            const auto j4 = hn::Add(j2, j2);
            l00 = hn::GatherIndex(d, in.correction, j4);
            l10 = hn::GatherIndex(d, in.correction, hn::Add(j4, hn::Set(di, 1)));
            l01 = hn::GatherIndex(d, in.correction, hn::Add(j4, hn::Set(di, 2)));
            l11 = hn::GatherIndex(d, in.correction, hn::Add(j4, hn::Set(di, 3)));
          }
          mj = hn::GatherIndex(d, in.mass, jc);
          rhoj = hn::GatherIndex(d, in.density, jc);
          pj_rho2 = hn::GatherIndex(d, in.p_over_rho2, jc);
          if constexpr (kDiffusion) {
            volj = hn::GatherIndex(d, in.volume, jc);
            rho_hydro_j = hn::GatherIndex(d, in.rho_hydro, jc);
          }
          if constexpr (!kArtificial) nu_j = hn::GatherIndex(d, in.nu_effective, jc);
          HWY_ALIGN double f[HWY_MAX_BYTES / 8];
          for (Index l = 0; l < n; ++l)
            f[l] = static_cast<double>(static_cast<std::uint8_t>(in.kind[static_cast<std::size_t>(std::min(j0 + l, in.count - 1))]));
          fluid_v = hn::Load(d, f);
        }
        const M fluid_j = hn::Eq(fluid_v, zero);  // ParticleKind::Fluid = 0
        const V rx = hn::Sub(xi, xj), ry = hn::Sub(yi, yj);
        const V r2_raw = hn::Add(hn::Mul(rx, rx), hn::Mul(ry, ry));
        const M self = hn::RebindMask(d, hn::Eq(jj, hn::Set(di, i)));
        const M in_support = hn::AndNot(self, hn::And(lanes, hn::Lt(r2_raw, support2)));
        if (hn::AllFalse(d, in_support)) continue;
        const V r = hn::Sqrt(r2_raw);
        const V q = hn::Mul(r, inv_h);
        V f;
        if constexpr (kWendland) {
          const V a = hn::Sub(hn::Set(d, 1.0), hn::Mul(half, q));
          f = hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, -5.0), norm), a), a), a);
        } else {
          const V inner = hn::Mul(norm, hn::Add(hn::Set(d, -3.0), hn::Mul(hn::Set(d, 2.25), q)));
          const V b = hn::Sub(two, q);
          const V outer = hn::IfThenElse(hn::Gt(r, zero),
                                         hn::Div(hn::Mul(hn::Mul(hn::Mul(hn::Neg(norm), hn::Set(d, 0.75)), b), b), q), zero);
          f = hn::IfThenElse(hn::Lt(q, hn::Set(d, 1.0)), inner, outer);
        }
        f = hn::IfThenElseZero(in_support, f);  // zero outside: every term below vanishes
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
      }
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
