// The SIMD neighbour sums (solver/neighbour_sums_simd.h) against the scalar loop they replace:
// kernel sum, position divergence, neighbour count, SPS ν_T and vorticity (with and without Van
// Driest's wall distance) and the kernel correction L, for every combination the schemes run and
// both kernels. One evaluation on a dam break ten steps after release, so that particles are off
// the lattice, the surface is curved and the velocities are not zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/case_builder.h"
#include "solver/neighbour_sums.h"
#include "solver/particle_sort.h"
#include "solver/step_profile.h"
#include "solver/wcsph_scheme.h"

using namespace overtop::solver;

namespace {

CaseSpec tank(KernelKind kernel) {
  CaseSpec spec;
  spec.dr0 = 0.02;
  spec.duration = 1.0;
  spec.domain = {Vec2(-0.1, -0.1), Vec2(1.1, 0.8)};
  spec.walls.push_back({{Vec2(0.0, 0.8), Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.8)}, 0});
  spec.fluid.push_back({Box{Vec2(0.0, 0.0), Vec2(0.6, 0.5)}, {}});
  spec.solver.scheme = SchemeKind::Wcsph;
  spec.solver.kernel = kernel;
  spec.solver.h_over_dr0 = 2.0;
  spec.solver.c0 = 25.0;
  spec.turbulence.model = TurbulenceModel::Sps;
  return spec;
}

struct Fields {
  Particles p;
  std::vector<Mat2> correction;
};

template <bool kKernelSum, bool kSps, bool kCorrection>
Fields evaluate(const Particles& start, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& sps, bool simd) {
  Fields f{start, {}};
  compute_neighbour_sums<kKernelSum, kSps, kCorrection>(f.p, grid, ctx, sps, CorrectionTarget{&f.correction, 0.4},
                                                       simd);
  return f;
}

double max_abs(const std::vector<Real>& a) {
  double m = 0.0;
  for (Real x : a) m = std::max(m, std::abs(x));
  return m;
}

// One evaluation, sums of ≈ 50 pair terms in another order: a few units of the last place of the
// largest term. 1e-12 of each field's largest magnitude, chosen before the first run; the
// neighbour count and the wall distance (a minimum) are exact.
constexpr double kTolerance = 1e-12;

void expect_near_fields(const std::vector<Real>& scalar, const std::vector<Real>& simd, const char* name) {
  const double scale = std::max(max_abs(scalar), 1e-300);
  double diff = 0.0;
  for (std::size_t i = 0; i < scalar.size(); ++i) diff = std::max(diff, std::abs(scalar[i] - simd[i]));
  EXPECT_LE(diff, kTolerance * scale) << name << ": largest difference " << diff << " of " << scale;
}

template <bool kKernelSum, bool kSps, bool kCorrection>
void compare(KernelKind kernel, Real van_driest_a) {
  SCOPED_TRACE(::testing::Message() << "kernel sum " << kKernelSum << ", SPS " << kSps << ", correction "
                                    << kCorrection << ", cubic " << (kernel == KernelKind::CubicSpline)
                                    << ", A+ " << van_driest_a);
  const CaseSpec spec = tank(kernel);
  State state = build_initial_state(spec);
  WcsphScheme scheme(spec, state);
  StepProfile profile;
  for (int k = 0; k < 10; ++k) scheme.step(state, profile);
  const SphContext& ctx = scheme.context();
  Particles p = state.particles;
  NeighborGrid grid;
  sort_particles(p, grid, grid_bounds(p, spec.domain.min, spec.domain.max, ctx.kernel.support()),
                 NeighbourLists::Build);
  ASSERT_TRUE(grid.has_lists());
  const SpsModel sps{0.12, van_driest_a, kWaterViscosity};
  const Fields scalar = evaluate<kKernelSum, kSps, kCorrection>(p, grid, ctx, sps, false);
  const Fields simd = evaluate<kKernelSum, kSps, kCorrection>(p, grid, ctx, sps, true);
  if constexpr (kKernelSum) {
    expect_near_fields(scalar.p.kernel_sum, simd.p.kernel_sum, "kernel sum");
    expect_near_fields(scalar.p.position_divergence, simd.p.position_divergence, "position divergence");
    EXPECT_EQ(scalar.p.neighbour_count, simd.p.neighbour_count);
  }
  if constexpr (kSps) {
    ASSERT_GT(max_abs(scalar.p.nu_turbulent), 0.0);
    expect_near_fields(scalar.p.nu_turbulent, simd.p.nu_turbulent, "nu_T");
    std::vector<Real> w_scalar(scalar.p.vorticity.begin(), scalar.p.vorticity.end());
    std::vector<Real> w_simd(simd.p.vorticity.begin(), simd.p.vorticity.end());
    const double scale = max_abs(w_scalar);
    double diff = 0.0;
    for (std::size_t i = 0; i < w_scalar.size(); ++i) diff = std::max(diff, std::abs(w_scalar[i] - w_simd[i]));
    EXPECT_LE(diff, 1e-6 * scale) << "vorticity (float)";
  }
  if constexpr (kCorrection) {
    ASSERT_EQ(scalar.correction.size(), simd.correction.size());
    double diff = 0.0;
    for (std::size_t i = 0; i < scalar.correction.size(); ++i)
      diff = std::max(diff, (scalar.correction[i] - simd.correction[i]).cwiseAbs().maxCoeff());
    EXPECT_LE(diff, kTolerance * 10.0) << "L (entries of order 1; the inverse amplifies by 1/det ≤ 1/0.4)";
  }
}

}  // namespace

TEST(NeighbourSumsSimd, AgreesWithTheScalarLoopForEveryCombination) {
  for (KernelKind kernel : {KernelKind::WendlandC2, KernelKind::CubicSpline})
    for (Real van_driest_a : {0.0, 26.0}) {
      compare<true, false, false>(kernel, van_driest_a);
      compare<false, true, false>(kernel, van_driest_a);
      compare<true, true, false>(kernel, van_driest_a);
      compare<true, false, true>(kernel, van_driest_a);
      compare<false, true, true>(kernel, van_driest_a);
      compare<true, true, true>(kernel, van_driest_a);
    }
}
