// Kernels: normalisation, symmetry, gradient against finite differences.
#include <gtest/gtest.h>

#include "solver/kernels.h"

using namespace overtop::solver;

namespace {

class KernelTest : public ::testing::TestWithParam<KernelKind> {};

TEST_P(KernelTest, IntegratesToOneIn2D) {
  const Kernel k(GetParam(), 0.013);
  // Midpoint rule on a fine lattice over the support.
  const Real d = k.h() / 200.0;
  Real sum = 0.0;
  for (Real x = -k.support() + d / 2; x < k.support(); x += d)
    for (Real y = -k.support() + d / 2; y < k.support(); y += d) sum += k.value(std::hypot(x, y)) * d * d;
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST_P(KernelTest, VanishesAtSupportAndIsNonNegative) {
  const Kernel k(GetParam(), 1.0);
  EXPECT_EQ(k.value(2.0), 0.0);
  EXPECT_EQ(k.value(2.5), 0.0);
  EXPECT_EQ(k.gradient_factor(2.0), 0.0);
  for (Real r = 0.0; r < 2.0; r += 0.01) EXPECT_GE(k.value(r), 0.0);
}

TEST_P(KernelTest, GradientIsAntisymmetricAndMatchesFiniteDifferences) {
  const Kernel k(GetParam(), 0.5);
  for (Real r = 0.05; r < 0.99; r += 0.037) {
    const Vec2 rij(r * 0.6, r * 0.8);
    const Vec2 grad_ij = rij * k.gradient_factor(rij.norm());
    const Vec2 grad_ji = (-rij) * k.gradient_factor(rij.norm());
    EXPECT_NEAR((grad_ij + grad_ji).norm(), 0.0, 1e-12);
    const Real eps = 1e-6;
    for (int a = 0; a < 2; ++a) {
      Vec2 e = Vec2::Zero();
      e[a] = eps;
      const Real fd = (k.value((rij + e).norm()) - k.value((rij - e).norm())) / (2 * eps);
      EXPECT_NEAR(grad_ij[a], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "r = " << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelTest,
                         ::testing::Values(KernelKind::WendlandC2, KernelKind::CubicSpline));

}  // namespace
