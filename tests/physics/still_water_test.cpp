// Still water, CI-sized (15 rows deep, dr0 = 0.02 m, the preset's h = 2 dr0): hydrostatic
// pressure, a tank at rest stays at rest, mass kept. The 30-row run is in the validation label.
#include "tests/support/solver_run.h"
#include "tests/support/still_tank.h"

using namespace overtop::test;

TEST(StillWater, CiSizedTankStaysStillWithHydrostaticPressure) {
  const SolverRun run = run_solver("still_water.json", {"dr0=0.02", "duration=2.0"});
  ASSERT_TRUE(run.completed);
  expect_still_tank(run.probe("bed_pressure"), run.diagnostics);
}
