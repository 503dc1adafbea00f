// The surface-viscosity ramp relative to the lattice (issue 26): its thresholds follow the kernel
// and h/dr0, so the rows of a flat surface get the same weights at h = 1.3 and 2 dr0.
#include <gtest/gtest.h>

#include "solver/kernel_sum.h"
#include "solver/lattice_kernel_sums.h"
#include "solver/surface_viscosity.h"

using namespace overtop::solver;

namespace {

// λ of the particle `depth` rows below the top row of a flat lattice surface, summed here
// independently of lattice_kernel_sums (rows above the surface are absent).
Real row_sum(const Kernel& kernel, Real dr0, int depth) {
  Real s = 0.0;
  for (int j = -12; j <= depth; ++j)
    for (int i = -12; i <= 12; ++i) s += dr0 * dr0 * kernel.value(dr0 * std::hypot(Real(i), Real(j)));
  return s;
}

Real row_weight(const SurfaceViscositySpec& sv, Real h_over_dr0, int depth) {
  const Real dr0 = 0.01;
  const Kernel kernel(KernelKind::WendlandC2, h_over_dr0 * dr0);
  const SurfaceViscositySpec r = resolve_surface_ramp(sv, kernel, dr0);
  return surface_weight_from_kernel_sum(row_sum(kernel, dr0, depth), r.ramp_full, r.ramp_none);
}

}  // namespace

TEST(LatticeKernelSums, MatchTheFigures) {
  // DESIGN.md §2 quotes 1.01 bulk and 0.79 top row for Wendland C2 at h = 1.3 dr0.
  const LatticeKernelSums s = lattice_kernel_sums(Kernel(KernelKind::WendlandC2, 0.013), 0.01);
  EXPECT_NEAR(s.bulk, 1.0105, 1e-3);
  EXPECT_NEAR(s.top_row, 0.7938, 1e-3);
  EXPECT_NEAR(s.top_row, row_sum(Kernel(KernelKind::WendlandC2, 0.013), 0.01, 0), 1e-12);
  // Independent of dr0 at fixed h/dr0.
  const LatticeKernelSums t = lattice_kernel_sums(Kernel(KernelKind::WendlandC2, 0.26), 0.2);
  EXPECT_NEAR(t.bulk, s.bulk, 1e-12);
}

TEST(SurfaceRamp, RelativeRampGivesTheSameRowWeightsAtBothSmoothingLengths) {
  SurfaceViscositySpec sv;
  sv.ramp_relative = true;
  for (int depth = 0; depth < 4; ++depth)
    EXPECT_NEAR(row_weight(sv, 1.3, depth), row_weight(sv, 2.0, depth), 0.02) << "row " << depth;
  EXPECT_NEAR(row_weight(sv, 1.3, 0), 0.78, 0.02);  // the absolute ramp's weight at 1.3
  EXPECT_EQ(row_weight(sv, 2.0, 1), 0.0);
  // The absolute ramp does not: the top row gets 1 at 2 dr0 and the second row 0.10.
  SurfaceViscositySpec absolute;
  EXPECT_NEAR(row_weight(absolute, 1.3, 0), 0.78, 0.02);
  EXPECT_EQ(row_weight(absolute, 2.0, 0), 1.0);
  EXPECT_NEAR(row_weight(absolute, 2.0, 1), 0.107, 0.01);
}

TEST(SurfaceRamp, AbsoluteRampIsLeftAsGiven) {
  SurfaceViscositySpec sv;
  sv.ramp_full = 0.7;
  sv.ramp_none = 0.9;
  const SurfaceViscositySpec r = resolve_surface_ramp(sv, Kernel(KernelKind::CubicSpline, 0.02), 0.01);
  EXPECT_EQ(r.ramp_full, 0.7);
  EXPECT_EQ(r.ramp_none, 0.9);
}
