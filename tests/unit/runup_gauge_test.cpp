// Run-up gauge on a hand-made 1:3 slope: the highest fluid particle within 1.5·dr0 of the face,
// measured from still water; spray further off the face and fluid under it do not count; the
// running maximum keeps the highest value seen.
#include "solver/probes/runup_gauge.h"

#include <gtest/gtest.h>

#include "solver/sph_context.h"

using namespace overtop::solver;

namespace {

constexpr Real kDr0 = 0.01, kLevel = 0.2;
const Vec2 kToe(1.0, 0.1), kTop(1.6, 0.3);  // 1:3, crest 0.1 m above still water

// Fluid on the lattice above the face up to `top`, resting dr0/2 off it.
Particles wet_face(Real top) {
  Particles p;
  const Vec2 t = (kTop - kToe).normalized(), n(-t[1], t[0]);
  for (int i = 0; i < 60; ++i) {
    const Vec2 x = kToe + (i + 0.5) * kDr0 * t + 0.5 * kDr0 * n;
    if (x[1] <= top) p.add(x, Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  }
  return p;
}

}  // namespace

TEST(RunupGauge, HighestFluidInContactWithTheFace) {
  Particles p = wet_face(0.26);
  const Real highest = p.position.back()[1];
  EXPECT_NEAR(runup_on_face(p, kToe, kTop, kLevel, 1.5 * kDr0), highest - kLevel, 1e-12);
  // A drop 3·dr0 above the face is spray, not run-up; one under the face (inside the wall's
  // side) is not fluid in contact either.
  const Vec2 t = (kTop - kToe).normalized(), n(-t[1], t[0]);
  p.add(kToe + 0.55 * t + 3.0 * kDr0 * n, Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  p.add(kToe + 0.58 * t - 0.5 * kDr0 * n, Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  EXPECT_NEAR(runup_on_face(p, kToe, kTop, kLevel, 1.5 * kDr0), highest - kLevel, 1e-12);
  // A film one particle thick lifted to 1.2·dr0 off the face still counts.
  p.add(kToe + 0.5 * t + 1.2 * kDr0 * n, Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  EXPECT_NEAR(runup_on_face(p, kToe, kTop, kLevel, 1.5 * kDr0), (kToe + 0.5 * t + 1.2 * kDr0 * n)[1] - kLevel,
              1e-12);
}

TEST(RunupGauge, WaterOverTheCrestReadsTheCrest) {
  // The whole face wet and a sheet crossing the crest, its particles within 1.5·dr0 of the face's
  // top end but above it: the gauge ends at the crest and reads Rc, not the sheet's height.
  Particles p = wet_face(kTop[1]);
  for (int k = 0; k < 3; ++k)
    p.add(kTop + Vec2((k - 1) * 0.5 * kDr0, (0.5 + 0.4 * k) * kDr0), Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  EXPECT_NEAR(runup_on_face(p, kToe, kTop, kLevel, 1.5 * kDr0), kTop[1] - kLevel, 1e-12);
}

TEST(RunupGauge, RunningMaximumAndColumns) {
  RunupGauge gauge("runup", kToe, kTop, kLevel, kDr0);
  ASSERT_EQ(gauge.columns().size(), 2u);
  EXPECT_EQ(gauge.columns()[0].name, "runup");
  EXPECT_EQ(gauge.columns()[1].name, "runup_max");
  State s;
  s.particles = wet_face(0.25);
  gauge.observe(s);
  const Real high = s.particles.position.back()[1] - kLevel;
  s.particles = wet_face(0.21);  // the swash falls back
  const std::vector<Real> row = gauge.sample(s, make_context(CaseSpec{}));
  EXPECT_NEAR(row[0], s.particles.position.back()[1] - kLevel, 1e-12);
  EXPECT_NEAR(row[1], high, 1e-12);
}
