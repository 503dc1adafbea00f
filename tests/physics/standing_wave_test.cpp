// Standing wave, CI-sized (25 rows deep), at the preset's h = 2 dr0: period within 3 % of linear
// theory with surface viscosity off and on, and surface viscosity must not damp the wave itself —
// after three periods the amplitude with it on is within 10 % of the initial amplitude of the
// amplitude with it off. Tolerances from the surface-viscosity issue, fixed before any result.
// The validation label checks the period at 50 rows.
#include "tests/support/sloshing.h"
#include "tests/support/solver_run.h"

using namespace overtop::test;

TEST(StandingWave, SurfaceViscosityKeepsTheWaveAmplitude) {
  const double T = linear_sloshing_period();
  const std::vector<std::string> size{"dr0=0.01", "output.fps=50"};
  auto with = [&](const char* sv) {
    auto s = size;
    s.push_back(std::string("surface_viscosity.enabled=") + sv);
    return s;
  };
  auto run_sloshing = [](const std::vector<std::string>& sets) {
    const SolverRun run = run_solver("standing_wave.json", sets);
    EXPECT_TRUE(run.completed);
    return run.completed ? sloshing_record(run.probe("left_gauge"), run.probe("right_gauge")) : SloshingRecord{};
  };
  const SloshingRecord off = run_sloshing(with("false"));
  const SloshingRecord on = run_sloshing(with("true"));
  const double a0 = amplitude_near(off, 0.0, 0.05);
  const double a_off = amplitude_near(off, 3.0 * T, 0.25 * T);
  const double a_on = amplitude_near(on, 3.0 * T, 0.25 * T);
  std::printf("standing wave (25 rows): period off %.4f s, on %.4f s (linear %.4f s); amplitude at 0 %.5f m, "
              "after 3 T off %.5f m, on %.5f m\n",
              measured_period(off), measured_period(on), T, a0, a_off, a_on);
  EXPECT_GT(a0, 0.5 * kWaveAmplitude);  // the wave is there (the lattice quantises it to dr0)
  EXPECT_GT(a_off, 0.3 * a0);           // and still there after three periods
  EXPECT_NEAR(a_on, a_off, 0.10 * a0);
  EXPECT_NEAR(measured_period(off), T, 0.03 * T);
  EXPECT_NEAR(measured_period(on), T, 0.03 * T);
}
