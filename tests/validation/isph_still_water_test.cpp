// ISPH on the still-water preset (`--set solver.scheme=isph`): hydrostatic probe pressure, surface
// pressure noise against WCSPH's, and what surface viscosity does to the surface velocity noise.
// Tolerances are issue 9's, fixed before any result was seen: probe within 1 % of ρ g (η̄ − y_p)
// averaged over t = 1.5–2 s (η̄ = fluid volume / 0.6 m, as the WCSPH test); ISPH's surface pressure
// noise (first interior layer) below WCSPH's; surface viscosity (the preset's C_S = 0.1) at least
// halves ISPH's surface velocity noise.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

// CI size: 30 particle rows deep (the preset's default is 60).
const std::vector<std::string> kIsph{"solver.scheme=isph", "dr0=0.01", "duration=2.0"};

std::vector<std::string> with(std::vector<std::string> sets, const std::string& extra) {
  sets.push_back(extra);
  return sets;
}

}  // namespace

TEST(IsphStillWater, HydrostaticProbePressureWithinOnePercent) {
  const auto dir = run_preset("still_water.json", kIsph, "isph_still_water_on");
  const Table probe = read_csv(dir / "probes" / "bed_pressure.csv");
  const Table diag = read_csv(dir / "diagnostics.csv");
  const double level = mean_over(diag, "fluid_volume [m^2]", 1.5, 2.0) / 0.6;
  const double expected = 1000.0 * 9.81 * (level - 0.05);
  const double measured = mean_over(probe, "pressure [Pa]", 1.5, 2.0);
  std::printf("ISPH still water: level %.5f m, probe %.2f Pa, rho g (eta - y) %.2f Pa\n", level, measured, expected);
  EXPECT_NEAR(measured, expected, 0.01 * expected);
  EXPECT_GT(diag["ppe_iterations [-]"].back(), 0.0);
}

// Both schemes over 1 s (noise window 0.5–1 s) to keep WCSPH's small steps CI-sized.
TEST(IsphStillWater, SurfacePressureNoiseBelowWcsph) {
  const auto isph = read_json(
      run_preset("still_water.json", {"solver.scheme=isph", "dr0=0.01", "duration=1.0"}, "isph_still_water_noise_isph") /
      "summary.json");
  const auto wcsph = read_json(
      run_preset("still_water.json", {"solver.scheme=wcsph", "dr0=0.01", "duration=1.0"}, "isph_still_water_noise_wcsph") /
      "summary.json");
  const double n_isph = isph["metrics"]["surface_pressure_rms_mean"];
  const double n_wcsph = wcsph["metrics"]["surface_pressure_rms_mean"];
  std::printf("still water surface pressure noise: ISPH %.3e, WCSPH %.3e\n", n_isph, n_wcsph);
  EXPECT_GT(n_wcsph, 0.0);
  EXPECT_LT(n_isph, n_wcsph);
}

TEST(IsphStillWater, SurfaceViscosityHalvesSurfaceVelocityNoise) {
  const auto on = read_json(run_preset("still_water.json", kIsph, "isph_still_water_sv_on") / "summary.json");
  const auto off = read_json(run_preset("still_water.json", with(kIsph, "surface_viscosity.enabled=false"),
                                        "isph_still_water_sv_off") / "summary.json");
  const double n_on = on["metrics"]["surface_velocity_rms_mean"];
  const double n_off = off["metrics"]["surface_velocity_rms_mean"];
  std::printf("ISPH still water noise: off %.3e m/s, on %.3e m/s, ratio %.3f\n", n_off, n_on, n_on / n_off);
  EXPECT_GT(n_off, 0.0);
  EXPECT_LE(n_on, 0.5 * n_off);
}
