#include "render/default_range.h"

#include <gtest/gtest.h>

#include <cmath>

namespace overtop::render {
namespace {

PhysicalScales dam_break() {
  PhysicalScales s;
  s.rho0 = 1000.0;
  s.g = 9.81;
  s.height = 0.6;
  s.nu_s = 1e-3;
  s.nu_w = 1e-6;
  s.dr0 = 0.01;
  return s;
}

TEST(DefaultRange, PressureIsHydrostaticAtTheBed) {
  const ValueRange r = default_range(solver::Field::Pressure, dam_break());
  EXPECT_FLOAT_EQ(r.min, 0.0f);
  EXPECT_NEAR(r.max, 1000.0 * 9.81 * 0.6, 1e-2);
  EXPECT_FALSE(r.log);
}

TEST(DefaultRange, SpeedIsTheDamBreakScale) {
  const ValueRange r = default_range(solver::Field::Speed, dam_break());
  EXPECT_FLOAT_EQ(r.min, 0.0f);
  EXPECT_NEAR(r.max, std::sqrt(2 * 9.81 * 0.6), 1e-5);
}

TEST(DefaultRange, ViscositiesShareALogRangeAboveNuS) {
  for (auto f : {solver::Field::EffectiveViscosity, solver::Field::TurbulentViscosity,
                 solver::Field::SurfaceViscosity}) {
    const ValueRange r = default_range(f, dam_break());
    EXPECT_TRUE(r.log);
    EXPECT_FLOAT_EQ(r.min, 1e-6f);
    EXPECT_FLOAT_EQ(r.max, 1e-2f);  // 1.5·ν_S = 1.5e-3, rounded up to a decade
  }
  PhysicalScales no_sv = dam_break();
  no_sv.nu_s = 0.0;
  no_sv.dr0 = 0.0001;  // ν_T scale 4e-6 below 10 ν_w: one decade above ν_w, then rounded up
  EXPECT_FLOAT_EQ(default_range(solver::Field::EffectiveViscosity, no_sv).max, 1e-4f);
}

TEST(DefaultRange, SignedFieldsAreSymmetric) {
  const ValueRange rho = default_range(solver::Field::DensityError, dam_break());
  EXPECT_FLOAT_EQ(rho.min, -0.01f);
  EXPECT_FLOAT_EQ(rho.max, 0.01f);
  const ValueRange w = default_range(solver::Field::Vorticity, dam_break());
  EXPECT_FLOAT_EQ(w.min, -w.max);
  EXPECT_NEAR(w.max, 2 * std::sqrt(2 * 9.81 * 0.6) / 0.6, 1e-4);
}

TEST(DefaultRange, DimensionlessFields) {
  EXPECT_FLOAT_EQ(default_range(solver::Field::SurfaceFlag, dam_break()).max, 1.0f);
  EXPECT_FLOAT_EQ(default_range(solver::Field::KernelSum, dam_break()).max, 1.2f);
  EXPECT_FLOAT_EQ(default_range(solver::Field::KernelSum, dam_break()).min, 0.0f);
}

TEST(DefaultRange, EveryFieldHasANonEmptyRange) {
  for (int k = 0; k < solver::kFieldCount; ++k) {
    const ValueRange r = default_range(static_cast<solver::Field>(k), dam_break());
    EXPECT_GT(r.max, r.min) << solver::field_name(static_cast<solver::Field>(k));
    if (r.log) {
      EXPECT_GT(r.min, 0.0f);
    }
  }
}

}  // namespace
}  // namespace overtop::render
