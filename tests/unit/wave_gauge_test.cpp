// Wave gauge and damping zone on hand-made particle sets: the gauge reads the still level (the
// λ = 0.5 crossing half a spacing above the top row), also beside a dry wall standing above the
// water; the damping zone leaves fluid before from_x alone and stops it at to_x.
#include "solver/probes/wave_gauge.h"

#include <gtest/gtest.h>

#include "solver/damping_zone.h"
#include "solver/sph_context.h"

using namespace overtop::solver;

namespace {

constexpr Real kDr0 = 0.01, kLevel = 0.2;

CaseSpec lattice_spec() {
  CaseSpec spec;
  spec.dr0 = kDr0;
  spec.fluid.push_back(FluidSpec{Box{Vec2(0, 0), Vec2(0.4, kLevel)}, {}});
  return spec;
}

// Water 0.4 m × 0.2 m on a three-layer bed, with a wall column at x ∈ [0.4, 0.43] up to 0.5 m.
Particles tank() {
  Particles p;
  const Real m = 1000.0 * kDr0 * kDr0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j)
      p.add(Vec2((i + 0.5) * kDr0, (j + 0.5) * kDr0), Vec2::Zero(), 1000.0, m, ParticleKind::Fluid);
  for (int i = -3; i < 43; ++i)
    for (int k = 0; k < 3; ++k)
      p.add(Vec2((i + 0.5) * kDr0, -(k + 0.5) * kDr0), Vec2::Zero(), 1000.0, m, ParticleKind::Wall);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 50; ++j)
      p.add(Vec2(0.4 + (k + 0.5) * kDr0, (j + 0.5) * kDr0), Vec2::Zero(), 1000.0, m, ParticleKind::Wall);
  return p;
}

}  // namespace

TEST(WaveGauge, ReadsTheStillLevelAlsoBesideADryWall) {
  const CaseSpec spec = lattice_spec();
  const SphContext ctx = make_context(spec);
  const Particles p = tank();
  EXPECT_NEAR(surface_height_at(p, ctx, 0.2, 0.0), kLevel, 0.1 * kDr0);
  // One spacing from the wall face: the wall above the water must not read as water.
  EXPECT_NEAR(surface_height_at(p, ctx, 0.39, 0.0), kLevel, 0.15 * kDr0);
  EXPECT_DOUBLE_EQ(still_water_level(spec), kLevel);
}

TEST(DampingZone, QuadraticRiseFromStartToEnd) {
  Particles p;
  for (Real x : {0.5, 1.25, 2.0}) p.add(Vec2(x, 0.05), Vec2(1.0, 0.5), 1000.0, 0.1, ParticleKind::Fluid);
  p.add(Vec2(2.0, -0.005), Vec2(1.0, 0.0), 1000.0, 0.1, ParticleKind::Wall);
  DampingZoneSpec zone;
  zone.enabled = true;
  zone.from_x = 1.0;
  zone.to_x = 2.0;
  zone.strength = 10.0;
  apply_damping_zone(p, zone, 0.01);
  EXPECT_EQ(p.velocity[0], Vec2(1.0, 0.5));                          // before the zone
  EXPECT_NEAR(p.velocity[1][0], 1.0 - 0.01 * 10.0 * 0.0625, 1e-12);  // s = 1/4
  EXPECT_NEAR(p.velocity[2][1], 0.5 * (1.0 - 0.1), 1e-12);           // s = 1
  EXPECT_EQ(p.velocity[3], Vec2(1.0, 0.0));                          // walls untouched
}
