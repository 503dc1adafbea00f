// Wall layering along polylines, fluid filling.
#include <gtest/gtest.h>

#include "solver/case_builder.h"
#include "solver/equation_of_state.h"
#include "solver/geometry.h"

using namespace overtop::solver;

TEST(WallLayering, SlopingPolylineGetsParallelRowsOnItsRightSide) {
  const Real dr0 = 0.01;
  // A 1:3 slope walked upwards: the right-hand side is below it, away from the fluid above.
  const Vec2 a(0.0, 0.0), b(0.3, 0.1);
  const auto pts = layer_wall({a, b}, 3, dr0);
  const Vec2 t = (b - a).normalized();
  const Vec2 n(t[1], -t[0]);
  int per_row[3] = {0, 0, 0};
  for (const Vec2& p : pts) {
    const Real depth = (p - a).dot(n);
    const Real along = (p - a).dot(t);
    EXPECT_GT(depth, 0.0) << "wall particle on the fluid side";
    EXPECT_GE(along, 0.0);
    EXPECT_LE(along, (b - a).norm());
    const int row = static_cast<int>(std::lround(depth / dr0 - 0.5));
    ASSERT_GE(row, 0);
    ASSERT_LT(row, 3);
    EXPECT_NEAR(depth, (row + 0.5) * dr0, 1e-12);
    ++per_row[row];
  }
  const int expected = static_cast<int>(std::lround((b - a).norm() / dr0));
  for (int r = 0; r < 3; ++r) EXPECT_EQ(per_row[r], expected);
}

TEST(WallLayering, TankCornerIsFilledWithoutDuplicates) {
  const Real dr0 = 0.01;
  const auto pts = layer_wall({Vec2(0, 0.2), Vec2(0, 0), Vec2(0.3, 0)}, 3, dr0);
  bool corner = false;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    corner |= pts[i][0] < 0 && pts[i][1] < 0;
    for (std::size_t j = i + 1; j < pts.size(); ++j) EXPECT_GE((pts[i] - pts[j]).norm(), 0.5 * dr0);
  }
  EXPECT_TRUE(corner);
}

TEST(FluidFilling, BoxHoldsExactColumnsAndHydrostaticDensity) {
  CaseSpec c;
  c.dr0 = 0.01;
  c.domain = {Vec2(0, 0), Vec2(1, 1)};
  FluidSpec f;
  f.box = Box{Vec2(0, 0), Vec2(0.2, 0.1)};
  c.fluid.push_back(f);
  const State s = build_initial_state(c);
  ASSERT_EQ(s.particles.size(), 200u);
  // The bottom row sits dr0/2 above the bed at depth 0.095 m below a surface at 0.1 m.
  const EquationOfState eos(c.solver.rho0, resolved_sound_speed(c));
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Real depth = 0.1 - s.particles.position[i][1];
    EXPECT_NEAR(s.particles.pressure[i], 1000.0 * 9.81 * depth, 1e-6 * 1000.0);
    EXPECT_NEAR(s.particles.mass[i] / s.particles.density[i], c.dr0 * c.dr0, 1e-15);
  }
}
