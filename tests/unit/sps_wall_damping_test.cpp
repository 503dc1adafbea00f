// Van Driest damping of the Smagorinsky length near walls (issue 26): on a known profile, a
// uniform shear u = γ y over a flat bed, ν_T is scaled by f² = (1 − exp(−y⁺/A⁺))² with y the
// particle's height above the bed line and u_τ = sqrt(ν |S|); away from the wall it is untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "solver/case_builder.h"
#include "solver/particle_sort.h"
#include "solver/sps_turbulence.h"
#include "solver/wall_boundary.h"

using namespace overtop::solver;

namespace {

struct Shear {
  CaseSpec spec;
  State state;
  NeighborGrid grid;
};

Shear shear_flow(Real gamma) {
  Shear t;
  t.spec.dr0 = 0.01;
  t.spec.solver.h_over_dr0 = 2.0;
  t.spec.domain = {Vec2(-0.1, -0.1), Vec2(0.7, 0.3)};
  t.spec.walls.push_back({{Vec2(-0.05, 0), Vec2(0.65, 0)}, 0});
  FluidSpec f;
  f.box = Box{Vec2(0, 0), Vec2(0.6, 0.2)};
  t.spec.fluid.push_back(f);
  t.state = build_initial_state(t.spec);
  Particles& p = t.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i])) p.velocity[i] = Vec2(gamma * p.position[i].y(), 0.0);
  const SphContext ctx = make_context(t.spec);
  sort_particles(p, t.grid, grid_bounds(p, t.spec.domain.min, t.spec.domain.max, ctx.kernel.support()),
                 NeighbourLists::Build);
  extrapolate_wall_state(p, t.grid, ctx);
  return t;
}

}  // namespace

TEST(VanDriest, FactorFollowsTheLaw) {
  const SpsModel m{0.1, 26.0, 1e-6};
  // y⁺ = y sqrt(ν |S|) / ν: at |S| = 100 1/s, u_τ = 0.01 m/s and y⁺ = 1e4 y.
  EXPECT_NEAR(van_driest_factor(26.0e-4, 100.0, m), 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(van_driest_factor(0.0, 100.0, m), 0.0, 1e-15);
  EXPECT_EQ(van_driest_factor(std::numeric_limits<Real>::infinity(), 100.0, m), 1.0);
  EXPECT_EQ(van_driest_factor(1e-4, 100.0, SpsModel{0.1, 0.0, 1e-6}), 1.0);  // off
}

TEST(VanDriest, DampsTheShearLayerOnTheBedOnly) {
  // γ = 0.04 1/s: u_τ = 2e-4 m/s, so y⁺ = 0.2 per mm and the first rows (y = 5, 15 mm) are well
  // inside A⁺ = 26: f² = 0.0015 and 0.012 there; 1 where no wall particle is in the support,
  // from 3.5 dr0 above the bed line (2h − dr0/2: how far the damping reaches).
  const Real gamma = 0.04;
  Shear plain = shear_flow(gamma), damped = shear_flow(gamma);
  const SphContext ctx = make_context(plain.spec);
  const SpsModel off{0.1, 0.0, 1e-6}, on{0.1, 26.0, 1e-6};
  compute_sps_turbulence(plain.state.particles, plain.grid, ctx, off);
  compute_sps_turbulence(damped.state.particles, damped.grid, ctx, on);
  const Particles& a = plain.state.particles;
  const Particles& b = damped.state.particles;
  const Real l2 = 1e-6;  // (C_s dr0)²
  std::map<int, int> rows;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!is_fluid(a.kind[i]) || a.position[i].x() < 0.1 || a.position[i].x() > 0.5) continue;
    ASSERT_EQ(a.id[i], b.id[i]);
    const Real y = a.position[i].y();
    const int row = static_cast<int>(std::floor(y / 0.01));
    if (row > 14) continue;  // the free surface's one-sided strain is no part of this test
    const Real strain = a.nu_turbulent[i] / l2;
    ASSERT_GT(strain, 0.0);
    if (row >= 4) {
      // Beyond the support (4 dr0) of the first wall layer, dr0/2 below the bed line.
      EXPECT_EQ(b.nu_turbulent[i], a.nu_turbulent[i]) << "row " << row;
    } else if (row < 3) {  // row 3 is exactly one support from the first wall layer: either way
      const Real f = 1.0 - std::exp(-y * std::sqrt(1e-6 * strain) / (1e-6 * 26.0));
      EXPECT_NEAR(b.nu_turbulent[i], f * f * a.nu_turbulent[i], 1e-9 * a.nu_turbulent[i]) << "row " << row;
      EXPECT_LT(b.nu_turbulent[i], 0.1 * a.nu_turbulent[i]) << "row " << row;
    }
    ++rows[row];
  }
  EXPECT_EQ(rows.size(), 15u);
  // Off the bed the resolved strain is γ (a linear field: exact in the bulk of a lattice).
  int probed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!is_fluid(a.kind[i]) || std::abs(a.position[i].y() - 0.105) > 1e-6 || std::abs(a.position[i].x() - 0.305) > 1e-6)
      continue;
    EXPECT_NEAR(a.nu_turbulent[i] / l2, gamma, 0.02 * gamma);
    ++probed;
  }
  EXPECT_EQ(probed, 1);
}
