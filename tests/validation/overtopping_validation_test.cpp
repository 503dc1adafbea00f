// Overtopping on the sloping seawall at the default resolution (dr0 = 1 cm) and at 1.5·dr0:
// volume per wave over the report's steady window agrees within 30 % (issue 11's tolerance,
// fixed before any result), with the default crest. Also prints the gate-versus-basin balance
// of both runs. About 15 minutes of runs on a quiet 2-core machine.
#include "tests/support/overtopping_run.h"

using namespace overtop::test;

TEST(SlopingSeawallValidation, VolumePerWaveAgreesAtOneAndAHalfTimesTheSpacing) {
  const OvertoppingRecord fine = run_overtopping("sloping_seawall.json", {});
  const OvertoppingRecord coarse = run_overtopping("sloping_seawall.json", {"dr0=0.015"});
  print_record("dr0 = 0.01", fine);
  print_record("dr0 = 0.015", coarse);
  ASSERT_TRUE(fine.completed && coarse.completed);
  const overtop::coastal::OvertoppingRate a = steady_rate(fine), b = steady_rate(coarse);
  ASSERT_GE(a.waves, 3);
  ASSERT_GT(a.volume_per_wave, 0.0);
  EXPECT_NEAR(b.volume_per_wave, a.volume_per_wave, 0.30 * a.volume_per_wave);
  // What the return pump (on in the preset) took from the basin was counted by the gate too.
  const double over = fine.landward + fine.returned;
  EXPECT_NEAR(fine.final_gate, over, 0.05 * over);
}
