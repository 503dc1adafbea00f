// The one-loop pass that compute_kernel_sum_and_sps runs when both the kernel sum and SPS are on
// gives exactly the fields of the two separate passes, on a disturbed block of water against a
// bed and a side wall.
#include <gtest/gtest.h>

#include <random>

#include "solver/case_builder.h"
#include "solver/kernel_correction.h"
#include "solver/kernel_sum.h"
#include "solver/particle_sort.h"
#include "solver/sps_turbulence.h"
#include "solver/viscosity_fields.h"
#include "solver/wall_boundary.h"

using namespace overtop::solver;

namespace {

struct Tank {
  CaseSpec spec;
  State state;
  NeighborGrid grid;
};

Tank disturbed_tank(NeighbourLists lists) {
  Tank t;
  t.spec.dr0 = 0.01;
  t.spec.solver.h_over_dr0 = 2.0;
  t.spec.domain = {Vec2(-0.05, -0.05), Vec2(0.35, 0.35)};
  // Walking this way, the wall rows go on the right-hand side: below the bed, outside the side wall.
  t.spec.walls.push_back({{Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.3)}, 0});
  FluidSpec f;
  f.box = Box{Vec2(0, 0), Vec2(0.3, 0.15)};
  t.spec.fluid.push_back(f);
  t.spec.turbulence.model = TurbulenceModel::Sps;
  t.spec.surface_viscosity.enabled = true;
  t.spec.surface_viscosity.coefficient = 0.1;
  t.spec.surface_viscosity.reference_depth = 0.15;
  t.state = build_initial_state(t.spec);
  Particles& p = t.state.particles;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> jitter(-0.2 * t.spec.dr0, 0.2 * t.spec.dr0);
  std::normal_distribution<Real> speed(0.0, 0.1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.position[i] += Vec2(jitter(rng), jitter(rng));
    p.velocity[i] = Vec2(speed(rng), speed(rng));
    p.density[i] *= 1.0 + 0.01 * jitter(rng) / t.spec.dr0;
  }
  const SphContext ctx = make_context(t.spec);
  const GridBounds b = grid_bounds(p, t.spec.domain.min, t.spec.domain.max, ctx.kernel.support());
  sort_particles(p, t.grid, b, lists);
  return t;
}

void expect_same_fields(NeighbourLists lists) {
  Tank fused = disturbed_tank(lists);
  Tank apart = disturbed_tank(lists);
  const SphContext ctx = make_context(fused.spec);
  const ViscositySettings settings = make_viscosity_settings(fused.spec);
  ASSERT_TRUE(settings.surface_each_step);
  ASSERT_GT(settings.cs, 0.0);
  extrapolate_wall_state(fused.state.particles, fused.grid, ctx);
  compute_kernel_sum_and_sps(fused.state.particles, fused.grid, ctx, settings);

  Particles& q = apart.state.particles;
  extrapolate_wall_state(q, apart.grid, ctx);
  compute_kernel_sum(q, apart.grid, ctx);
  compute_sps_turbulence(q, apart.grid, ctx, settings.cs);

  const Particles& p = fused.state.particles;
  ASSERT_EQ(p.size(), q.size());
  std::size_t fluid = 0, turbulent = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    ++fluid;
    if (q.nu_turbulent[i] > 0.0) ++turbulent;
    // Exact: the same sums in the same order, whichever loop carries them.
    ASSERT_EQ(p.kernel_sum[i], q.kernel_sum[i]) << i;
    ASSERT_EQ(p.position_divergence[i], q.position_divergence[i]) << i;
    ASSERT_EQ(p.neighbour_count[i], q.neighbour_count[i]) << i;
    ASSERT_EQ(p.nu_turbulent[i], q.nu_turbulent[i]) << i;
    ASSERT_EQ(p.vorticity[i], q.vorticity[i]) << i;
  }
  EXPECT_EQ(fluid, 450u);  // 30 × 15
  EXPECT_EQ(turbulent, fluid);  // the random velocities strain every particle
}

// The kernel correction's M_i carried in that loop (WCSPH's path) gives, to the bit, the L of its
// own loop, and leaves the loop's other fields as they were; with neither the kernel sum nor SPS
// to run, the loop reports that it did not compute L.
void expect_same_correction(NeighbourLists lists, bool surface, bool sps) {
  Tank fused = disturbed_tank(lists);
  Tank apart = disturbed_tank(lists);
  if (!sps) fused.spec.turbulence.model = TurbulenceModel::None;
  if (!surface) fused.spec.surface_viscosity.enabled = false;
  const SphContext ctx = make_context(fused.spec);
  const ViscositySettings settings = make_viscosity_settings(fused.spec);
  const Real min_det = 0.4;
  std::vector<Mat2> carried, own;
  extrapolate_wall_state(fused.state.particles, fused.grid, ctx);
  const bool done = compute_kernel_sum_and_sps(fused.state.particles, fused.grid, ctx, settings, {&carried, min_det});
  Particles& q = apart.state.particles;
  extrapolate_wall_state(q, apart.grid, ctx);
  compute_kernel_sum_and_sps(q, apart.grid, ctx, settings);
  compute_kernel_correction(q, apart.grid, ctx, min_det, own);
  if (!surface && !sps) {
    EXPECT_FALSE(done);
    EXPECT_TRUE(carried.empty());
    return;
  }
  ASSERT_TRUE(done);
  const Particles& p = fused.state.particles;
  ASSERT_EQ(carried.size(), own.size());
  std::size_t corrected = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(carried[i], own[i]) << i;
    if (is_fluid(p.kind[i]) && carried[i] != Mat2::Identity()) ++corrected;
    ASSERT_EQ(p.kernel_sum[i], q.kernel_sum[i]) << i;
    ASSERT_EQ(p.nu_turbulent[i], q.nu_turbulent[i]) << i;
  }
  EXPECT_GT(corrected, 300u);  // of 450 fluid particles: all but the top rows and the splashes
}

}  // namespace

TEST(ViscosityFields, CorrectionCarriedInTheLoopEqualsItsOwnLoop) {
  for (NeighbourLists lists : {NeighbourLists::None, NeighbourLists::Build})
    for (bool surface : {true, false})
      for (bool sps : {true, false}) {
        SCOPED_TRACE(::testing::Message() << "lists " << (lists == NeighbourLists::Build) << " surface " << surface
                                          << " sps " << sps);
        expect_same_correction(lists, surface, sps);
      }
}

TEST(ViscosityFields, OneLoopPassEqualsSeparatePassesOverCells) { expect_same_fields(NeighbourLists::None); }

TEST(ViscosityFields, OneLoopPassEqualsSeparatePassesOverLists) { expect_same_fields(NeighbourLists::Build); }
