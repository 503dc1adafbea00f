// The SIMD neighbour passes against the scalar loops they replace (solver/rates_simd.h,
// neighbour_sums_simd.h, wall_extrapolation_simd.h): the same pair terms, the sums in another
// order. A dam break ten steps after release, so that particles are off the lattice, the surface
// is curved and the velocities are not zero, with the walls' Adami pressures, SPS and surface
// viscosity on, so that every term is non-zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/case_builder.h"
#include "solver/neighbour_sums.h"
#include "solver/particle_sort.h"
#include "solver/step_profile.h"
#include "solver/wall_boundary.h"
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
  spec.solver.alpha = 0.02;
  spec.turbulence.model = TurbulenceModel::Sps;
  spec.surface_viscosity.enabled = true;
  spec.surface_viscosity.nu = 1e-3;
  return spec;
}

double max_abs(const std::vector<Real>& a) {
  double m = 0.0;
  for (Real x : a) m = std::max(m, std::abs(x));
  return m;
}

// ---- Rates: ten steps of each pass from the same state, compared at the last evaluation.

struct Rates {
  std::vector<Vec2> acceleration;
  std::vector<Real> density_rate;
};
Rates run(const CaseSpec& spec, bool simd) {
  State state = build_initial_state(spec);
  WcsphScheme scheme(spec, state);
  scheme.set_simd(simd);
  StepProfile profile;
  for (int k = 0; k < 10; ++k) scheme.step(state, profile);
  return {state.particles.acceleration, state.particles.density_rate};
}

// The state ten steps after release, sorted into a grid with lists, for one evaluation of a pass.
struct Sorted {
  SphContext ctx;
  Particles p;
  NeighborGrid grid;
};
Sorted released(const CaseSpec& spec) {
  State state = build_initial_state(spec);
  WcsphScheme scheme(spec, state);
  StepProfile profile;
  for (int k = 0; k < 10; ++k) scheme.step(state, profile);
  Sorted s{scheme.context(), state.particles, {}};
  sort_particles(s.p, s.grid, grid_bounds(s.p, spec.domain.min, spec.domain.max, s.ctx.kernel.support()),
                 NeighbourLists::Build);
  return s;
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

// ---- Neighbour sums: one evaluation each way from the same sorted state.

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

template <bool kKernelSum, bool kSps, bool kCorrection>
void compare(KernelKind kernel, Real van_driest_a) {
  SCOPED_TRACE(::testing::Message() << "kernel sum " << kKernelSum << ", SPS " << kSps << ", correction "
                                    << kCorrection << ", cubic " << (kernel == KernelKind::CubicSpline)
                                    << ", A+ " << van_driest_a);
  const Sorted s = released(tank(kernel));
  const SphContext& ctx = s.ctx;
  const Particles& p = s.p;
  const NeighborGrid& grid = s.grid;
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

TEST(RatesSimd, AgreesWithTheScalarLoopForEverySwitch) {
  for (ViscosityModel viscosity : {ViscosityModel::LaminarSps, ViscosityModel::Artificial})
    for (bool diffusion : {false, true})
      for (bool corrected : {false, true})
        for (KernelKind kernel : {KernelKind::WendlandC2, KernelKind::CubicSpline}) {
          CaseSpec spec = tank(kernel);
          spec.solver.viscosity = viscosity;
          spec.solver.density_diffusion.enabled = diffusion;
          spec.solver.kernel_correction.enabled = corrected;
          const Rates scalar = run(spec, false), simd = run(spec, true);
          ASSERT_EQ(scalar.acceleration.size(), simd.acceleration.size());
          double a_scale = 0.0, d_scale = 0.0, a_diff = 0.0, d_diff = 0.0;
          for (std::size_t i = 0; i < scalar.acceleration.size(); ++i) {
            a_scale = std::max(a_scale, scalar.acceleration[i].norm());
            d_scale = std::max(d_scale, std::abs(scalar.density_rate[i]));
            a_diff = std::max(a_diff, (scalar.acceleration[i] - simd.acceleration[i]).norm());
            d_diff = std::max(d_diff, std::abs(scalar.density_rate[i] - simd.density_rate[i]));
          }
          // Ten steps of sums of ≈ 50 pair terms in another order: each evaluation differs by a
          // few units of the last place of its largest terms, and ten steps carry that forward
          // unamplified at this scale. 1e-9 of the largest rate, chosen before the first run.
          const std::string what = "viscosity " + std::to_string(static_cast<int>(viscosity)) + " diffusion " +
                                   std::to_string(diffusion) + " corrected " + std::to_string(corrected) + " kernel " +
                                   std::to_string(static_cast<int>(kernel));
          EXPECT_GT(a_scale, 1.0) << what;
          EXPECT_GT(d_scale, 0.0) << what;
          EXPECT_LE(a_diff, 1e-9 * a_scale) << what;
          EXPECT_LE(d_diff, 1e-9 * d_scale) << what;
        }
}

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

TEST(WallExtrapolationSimd, AgreesWithTheScalarLoop) {
  for (KernelKind kernel : {KernelKind::WendlandC2, KernelKind::CubicSpline}) {
    SCOPED_TRACE(::testing::Message() << "cubic " << (kernel == KernelKind::CubicSpline));
    const Sorted s = released(tank(kernel));
    Particles scalar = s.p, simd = s.p;
    extrapolate_wall_state(scalar, s.grid, s.ctx, false);
    extrapolate_wall_state(simd, s.grid, s.ctx, true);
    std::vector<Real> u_scalar, u_simd, p_wall;
    std::size_t wetted = 0;
    for (std::size_t i = 0; i < scalar.size(); ++i) {
      if (is_fluid(scalar.kind[i])) continue;
      u_scalar.push_back(scalar.wall_velocity[i].norm());
      u_simd.push_back(simd.wall_velocity[i].norm());
      if (scalar.pressure[i] > 0.0) ++wetted;
    }
    EXPECT_GT(wetted, 50u);  // the bed and the left wall under the water
    expect_near_fields(scalar.pressure, simd.pressure, "wall pressure");
    expect_near_fields(scalar.density, simd.density, "wall density");
    expect_near_fields(u_scalar, u_simd, "ghost speed");
    double diff = 0.0;
    for (std::size_t i = 0; i < scalar.size(); ++i)
      diff = std::max(diff, (scalar.wall_velocity[i] - simd.wall_velocity[i]).norm());
    EXPECT_LE(diff, kTolerance * std::max(max_abs(u_scalar), 1e-300)) << "ghost velocity";
  }
}
