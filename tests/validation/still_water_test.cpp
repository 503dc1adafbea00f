// Still water: hydrostatic pressure against ρ g (η̄ − y_p), a tank at rest stays at rest, mass
// is kept; and surface viscosity halves the free-surface velocity noise. Tolerances from the
// solver-core and surface-viscosity issues, fixed before any result was seen.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

// CI size: 30 particle rows deep (the preset's default is 60).
const std::vector<std::string> kCiSize{"dr0=0.01", "duration=2.0"};

}  // namespace

TEST(StillWater, HydrostaticPressureRestAndMassWithSurfaceViscosityOn) {
  const auto dir = run_preset("still_water.json", kCiSize, "still_water_on");
  const Table probe = read_csv(dir / "probes" / "bed_pressure.csv");
  const Table diag = read_csv(dir / "diagnostics.csv");

  // Mean free-surface level: the water's volume over the tank's width (0.6 m), which is what the
  // particles' volumes add up to.
  const double level = mean_over(diag, "fluid_volume [m^2]", 1.5, 2.0) / 0.6;
  const double expected = 1000.0 * 9.81 * (level - 0.05);
  const double measured = mean_over(probe, "pressure [Pa]", 1.5, 2.0);
  std::printf("still water: level %.5f m, probe %.2f Pa, rho g (eta - y) %.2f Pa\n", level, measured, expected);
  EXPECT_NEAR(measured, expected, 0.02 * expected);

  double max_speed = 0.0;
  for (std::size_t i = 0; i < diag.rows(); ++i)
    if (diag["t [s]"][i] >= 1.5) max_speed = std::max(max_speed, diag["max_speed [m/s]"][i]);
  EXPECT_LT(max_speed, 0.02 * std::sqrt(9.81 * 0.3));

  const double v0 = diag["fluid_volume [m^2]"].front(), v1 = diag["fluid_volume [m^2]"].back();
  EXPECT_NEAR(v1, v0, 0.005 * v0);
  EXPECT_EQ(diag["particles [-]"].front(), diag["particles [-]"].back());
  EXPECT_EQ(diag["removed [-]"].back(), 0.0);
}

TEST(StillWater, SurfaceViscosityHalvesSurfaceVelocityNoise) {
  const auto on = read_json(run_preset("still_water.json", kCiSize, "still_water_noise_on") / "summary.json");
  const auto off = read_json(
      run_preset("still_water.json", {"dr0=0.01", "duration=2.0", "surface_viscosity.enabled=false"},
                 "still_water_noise_off") / "summary.json");
  const double n_on = on["metrics"]["surface_velocity_rms_mean"];
  const double n_off = off["metrics"]["surface_velocity_rms_mean"];
  std::printf("still water noise: off %.3e m/s, on %.3e m/s, ratio %.3f\n", n_off, n_on, n_on / n_off);
  EXPECT_GT(n_off, 0.0);
  EXPECT_LE(n_on, 0.5 * n_off);
}
