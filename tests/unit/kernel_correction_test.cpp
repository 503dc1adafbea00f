// Kernel gradient correction (Bonet & Lok 1999; issue 26): the corrected gradient of a linear
// field is exact in the bulk, next to a wall and under a free surface, and the correction matrix
// is close to I in the bulk of a lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "solver/case_builder.h"
#include "solver/kernel_correction.h"
#include "solver/particle_sort.h"

using namespace overtop::solver;

namespace {

struct Block {
  CaseSpec spec;
  State state;
  NeighborGrid grid;
};

// Water 0.3 m × 0.15 m on a bed and against a side wall, optionally with jittered positions.
Block block(Real h_over_dr0, Real jitter) {
  Block t;
  t.spec.dr0 = 0.01;
  t.spec.solver.h_over_dr0 = h_over_dr0;
  t.spec.domain = {Vec2(-0.1, -0.1), Vec2(0.45, 0.35)};
  t.spec.walls.push_back({{Vec2(0, 0.3), Vec2(0, 0), Vec2(0.3, 0)}, 0});
  FluidSpec f;
  f.box = Box{Vec2(0, 0), Vec2(0.3, 0.15)};
  t.spec.fluid.push_back(f);
  t.state = build_initial_state(t.spec);
  Particles& p = t.state.particles;
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-jitter * t.spec.dr0, jitter * t.spec.dr0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i])) p.position[i] += Vec2(u(rng), u(rng));
  const SphContext ctx = make_context(t.spec);
  sort_particles(p, t.grid, grid_bounds(p, t.spec.domain.min, t.spec.domain.max, ctx.kernel.support()),
                 NeighbourLists::Build);
  return t;
}

// f = 3 + 2x − 5y (units arbitrary): its gradient is (2, −5) everywhere.
Real linear(const Particles& p, std::size_t i) { return 3.0 + 2.0 * p.position[i].x() - 5.0 * p.position[i].y(); }

}  // namespace

TEST(KernelCorrection, RegularisedCorrectionBlendsToIdentity) {
  Mat2 m;
  m << 0.8, 0.1, 0.1, 0.5;  // det 0.39
  EXPECT_EQ(regularised_correction(m, 0.4), Mat2::Identity());
  EXPECT_LT((regularised_correction(m, 0.0) - m.inverse()).norm(), 1e-12);
  const Mat2 half = regularised_correction(m, 0.29);  // s = 0.5
  EXPECT_LT((half - 0.5 * (Mat2::Identity() + m.inverse())).norm(), 1e-12);
}

TEST(KernelCorrection, LinearFieldIsExactEverywhereItIsCorrected) {
  for (Real h : {1.3, 2.0})
    for (Real jitter : {0.0, 0.2}) {
      Block t = block(h, jitter);
      const SphContext ctx = make_context(t.spec);
      const Particles& p = t.state.particles;
      std::vector<Mat2> full, none;
      compute_kernel_correction(p, t.grid, ctx, -1.0, full);  // M⁻¹ on every fluid particle
      int bulk = 0, near_wall = 0, surface = 0;
      Real plain_error_max = 0.0;
      const auto f = [&](std::size_t j) { return linear(p, j); };
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (!is_fluid(p.kind[i])) continue;
        const Vec2 x = p.position[i];
        const Vec2 g = corrected_gradient(p, t.grid, ctx, full[i], static_cast<Index>(i), f);
        ASSERT_NEAR(g.x(), 2.0, 1e-9) << "h " << h << " at " << x.transpose();
        ASSERT_NEAR(g.y(), -5.0, 1e-9) << "h " << h << " at " << x.transpose();
        const Vec2 plain = corrected_gradient(p, t.grid, ctx, Mat2::Identity(), static_cast<Index>(i), f);
        const bool top = x.y() > 0.15 - t.spec.dr0;
        if (top) plain_error_max = std::max(plain_error_max, (plain - Vec2(2.0, -5.0)).norm());
        if (top) ++surface;
        else if (x.x() < 0.02 || x.y() < 0.02) ++near_wall;
        else ++bulk;
      }
      EXPECT_GT(bulk, 100);
      EXPECT_GT(near_wall, 20);
      EXPECT_GT(surface, 20);
      // Uncorrected, the top row's gradient is far off (one-sided sum): the test can fail.
      EXPECT_GT(plain_error_max, 1.0) << "h " << h;
    }
}

TEST(KernelCorrection, MatrixIsNearIdentityInTheBulk) {
  for (Real h : {1.3, 2.0}) {
    Block t = block(h, 0.0);
    const SphContext ctx = make_context(t.spec);
    const Particles& p = t.state.particles;
    std::vector<Mat2> l;
    compute_kernel_correction(p, t.grid, ctx, 0.4, l);
    // Bulk of the lattice (≥ 2h from the walls and the surface): Σ V r⊗∇W is 0.974 I at h = 1.3 dr0
    // and 0.999 I at 2 dr0 (lattice sums worked out before this test), so L within 3 % of I.
    int bulk = 0, top = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!is_fluid(p.kind[i])) continue;
      const Vec2 x = p.position[i];
      const Real reach = 2.0 * h * t.spec.dr0;
      if (x.x() > reach && x.x() < 0.3 - reach && x.y() > reach && x.y() < 0.15 - reach) {
        EXPECT_LT((l[i] - Mat2::Identity()).cwiseAbs().maxCoeff(), 0.03) << x.transpose();
        ++bulk;
      }
      // The top row's det M ≈ 0.35 is below the default threshold: left uncorrected.
      if (x.y() > 0.14 && x.x() > reach && x.x() < 0.3 - reach) {
        EXPECT_EQ(l[i], Mat2::Identity()) << x.transpose();
        ++top;
      }
    }
    EXPECT_GT(bulk, 20);
    EXPECT_GT(top, 10);
  }
}
