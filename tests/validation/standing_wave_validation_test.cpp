// Standing wave at the preset's default resolution (50 rows deep): period within 3 % of linear
// theory with surface viscosity off and on (tolerance from the surface-viscosity issue, fixed
// before any result was seen).
#include "tests/support/standing_wave.h"

using namespace overtop::test;

TEST(StandingWaveValidation, PeriodMatchesLinearTheoryOffAndOn) {
  const double T = linear_sloshing_period();
  for (const char* sv : {"false", "true"}) {
    const SloshingRecord r = run_sloshing({"output.fps=100", std::string("surface_viscosity.enabled=") + sv},
                                          std::string("standing_wave_sv_") + sv);
    const double measured = measured_period(r);
    std::printf("standing wave (50 rows), surface viscosity %s: period %.4f s, linear %.4f s (%+.1f %%)\n", sv,
                measured, T, 100.0 * (measured / T - 1.0));
    EXPECT_NEAR(measured, T, 0.03 * T) << "surface viscosity " << sv;
  }
}
