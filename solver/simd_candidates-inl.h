// What the SIMD neighbour passes (rates_simd.cpp, neighbour_sums_simd.cpp) share, compiled once
// per instruction set (Highway's -inl.h convention: no #pragma once, the guard toggles per
// target): a block of a particle's contiguous candidates and the kernel in lanes.
#if defined(OVERTOP_SOLVER_SIMD_CANDIDATES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef OVERTOP_SOLVER_SIMD_CANDIDATES_INL_H_
#undef OVERTOP_SOLVER_SIMD_CANDIDATES_INL_H_
#else
#define OVERTOP_SOLVER_SIMD_CANDIDATES_INL_H_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>

#include "solver/neighbor_grid.h"
#include "solver/particles.h"
#include "solver/types.h"

HWY_BEFORE_NAMESPACE();
namespace overtop::solver::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using SimdD = hn::ScalableTag<double>;
using SimdDI = hn::RebindToSigned<SimdD>;

// Candidates j0 … j0 + lanes − 1 of the cell-sorted arrays: loaded as vectors (a Vec2 array as
// two interleaved ones, a 2×2 matrix as four), or gathered with the index clamped when the block
// would read past the arrays' end. Lanes past the range hold some particle's values; the caller
// masks them out.
class CandidateBlock {
 public:
  CandidateBlock(Index j0, Index count)
      : j0_(static_cast<std::size_t>(j0)),
        contiguous_(j0 + static_cast<Index>(hn::Lanes(SimdD())) <= count),
        index_(hn::Add(hn::Iota(SimdDI(), 0), hn::Set(SimdDI(), j0))),
        clamped_(hn::Min(index_, hn::Set(SimdDI(), count - 1))),
        count_(count) {}

  // The candidates' indices, for the self mask.
  hn::Vec<SimdDI> index() const { return index_; }

  hn::Vec<SimdD> load(const double* a) const {
    const SimdD d;
    return contiguous_ ? hn::LoadU(d, a + j0_) : hn::GatherIndex(d, a, clamped_);
  }
  // As load, reading only the lanes of `m` (the others zero): for arrays other threads write at
  // the lanes left out. The gather reads lane `own` there instead, a particle only this thread
  // writes.
  hn::Vec<SimdD> load_only(hn::Mask<SimdD> m, const double* a, Index own) const {
    const SimdD d;
    if (contiguous_) return hn::MaskedLoad(m, d, a + j0_);
    const auto j = hn::IfThenElse(hn::RebindMask(SimdDI(), m), clamped_, hn::Set(SimdDI(), own));
    return hn::IfThenElseZero(m, hn::GatherIndex(d, a, j));
  }
  void load2(const double* a, hn::Vec<SimdD>& x, hn::Vec<SimdD>& y) const {
    const SimdD d;
    if (contiguous_) return hn::LoadInterleaved2(d, a + 2 * j0_, x, y);
    const auto j2 = hn::Add(clamped_, clamped_);
    x = hn::GatherIndex(d, a, j2);
    y = hn::GatherIndex(d, a, hn::Add(j2, hn::Set(SimdDI(), 1)));
  }
  void load4(const double* a, hn::Vec<SimdD>& m0, hn::Vec<SimdD>& m1, hn::Vec<SimdD>& m2, hn::Vec<SimdD>& m3) const {
    const SimdD d;
    const SimdDI di;
    if (contiguous_) return hn::LoadInterleaved4(d, a + 4 * j0_, m0, m1, m2, m3);
    const auto j4 = hn::ShiftLeft<2>(clamped_);
    m0 = hn::GatherIndex(d, a, j4);
    m1 = hn::GatherIndex(d, a, hn::Add(j4, hn::Set(di, 1)));
    m2 = hn::GatherIndex(d, a, hn::Add(j4, hn::Set(di, 2)));
    m3 = hn::GatherIndex(d, a, hn::Add(j4, hn::Set(di, 3)));
  }
  // True in the lanes whose candidate is fluid (ParticleKind::Fluid = 0).
  hn::Mask<SimdD> fluid(const ParticleKind* kind) const {
    const SimdD d;
    if (contiguous_) {
      const hn::Rebind<std::uint8_t, SimdD> d8;
      const hn::Rebind<std::int32_t, SimdD> d32;
      const auto k = hn::PromoteTo(d, hn::PromoteTo(d32, hn::LoadU(d8, reinterpret_cast<const std::uint8_t*>(kind) + j0_)));
      return hn::Eq(k, hn::Zero(d));
    }
    HWY_ALIGN double k[HWY_MAX_BYTES / 8];
    const auto n = static_cast<Index>(hn::Lanes(d));
    for (Index l = 0; l < n; ++l) {
      const auto j = static_cast<std::size_t>(std::min(static_cast<Index>(j0_) + l, count_ - 1));
      k[l] = static_cast<double>(static_cast<std::uint8_t>(kind[j]));
    }
    return hn::Eq(hn::Load(d, k), hn::Zero(d));
  }

 private:
  std::size_t j0_;
  bool contiguous_;
  hn::Vec<SimdDI> index_, clamped_;
  Index count_;
};

// Calls f(block, lanes) for each block of the candidates of the particle at (x, y), cell rows in
// order, `lanes` true for those in the row's range. Give f `__attribute__((always_inline))`: as a
// call per block the wave step took 13 % longer.
template <class F>
HWY_INLINE void for_each_candidate_block(const NeighborGrid& grid, double x, double y, Index count, F&& f) {
  const SimdD d;
  const auto n = static_cast<Index>(hn::Lanes(d));
  Index begin[NeighborGrid::kRanges], end[NeighborGrid::kRanges];
  grid.candidate_ranges({x, y}, begin, end);
  for (int row = 0; row < NeighborGrid::kRanges; ++row)
    for (Index j0 = begin[row]; j0 < end[row]; j0 += n)
      f(CandidateBlock(j0, count), hn::FirstN(d, static_cast<std::size_t>(end[row] - j0)));
}

// r_ij = r_i − r_j of a block's candidates, |r_ij|², and the lanes inside the support other than i.
struct BlockPairs {
  hn::Vec<SimdD> rx, ry, r2;
  hn::Mask<SimdD> in_support;
};
HWY_INLINE BlockPairs pairs_in_support(const CandidateBlock& block, hn::Mask<SimdD> lanes, const double* position,
                                       hn::Vec<SimdD> xi, hn::Vec<SimdD> yi, Index i, hn::Vec<SimdD> support2) {
  const SimdD d;
  hn::Vec<SimdD> xj, yj;
  block.load2(position, xj, yj);
  BlockPairs b;
  b.rx = hn::Sub(xi, xj);
  b.ry = hn::Sub(yi, yj);
  b.r2 = hn::Add(hn::Mul(b.rx, b.rx), hn::Mul(b.ry, b.ry));
  const auto self = hn::RebindMask(d, hn::Eq(block.index(), hn::Set(SimdDI(), i)));
  b.in_support = hn::AndNot(self, hn::And(lanes, hn::Lt(b.r2, support2)));
  return b;
}

// Kernel::gradient_factor in lanes, the same operations in the same order (kernels.h).
template <bool kWendland>
hn::Vec<SimdD> gradient_factor(hn::Vec<SimdD> r, hn::Vec<SimdD> q, hn::Vec<SimdD> norm_over_h2) {
  const SimdD d;
  if constexpr (kWendland) {
    const auto a = hn::Sub(hn::Set(d, 1.0), hn::Mul(hn::Set(d, 0.5), q));
    return hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, -5.0), norm_over_h2), a), a), a);
  } else {
    const auto inner = hn::Mul(norm_over_h2, hn::Add(hn::Set(d, -3.0), hn::Mul(hn::Set(d, 2.25), q)));
    const auto b = hn::Sub(hn::Set(d, 2.0), q);
    const auto outer = hn::IfThenElse(
        hn::Gt(r, hn::Zero(d)),
        hn::Div(hn::Mul(hn::Mul(hn::Mul(hn::Neg(norm_over_h2), hn::Set(d, 0.75)), b), b), q), hn::Zero(d));
    return hn::IfThenElse(hn::Lt(q, hn::Set(d, 1.0)), inner, outer);
  }
}

// Kernel::value in lanes, likewise.
template <bool kWendland>
hn::Vec<SimdD> kernel_value(hn::Vec<SimdD> q, hn::Vec<SimdD> norm) {
  const SimdD d;
  if constexpr (kWendland) {
    const auto a = hn::Sub(hn::Set(d, 1.0), hn::Mul(hn::Set(d, 0.5), q));
    const auto a2 = hn::Mul(a, a);
    return hn::Mul(hn::Mul(hn::Mul(norm, a2), a2), hn::Add(hn::Mul(hn::Set(d, 2.0), q), hn::Set(d, 1.0)));
  } else {
    const auto t1 = hn::Mul(hn::Mul(hn::Set(d, 1.5), q), q);
    const auto t2 = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 0.75), q), q), q);
    const auto inner = hn::Mul(norm, hn::Add(hn::Sub(hn::Set(d, 1.0), t1), t2));
    const auto b = hn::Sub(hn::Set(d, 2.0), q);
    const auto outer = hn::Mul(hn::Mul(hn::Mul(hn::Mul(norm, hn::Set(d, 0.25)), b), b), b);
    return hn::IfThenElse(hn::Lt(q, hn::Set(d, 1.0)), inner, outer);
  }
}

}  // namespace overtop::solver::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
