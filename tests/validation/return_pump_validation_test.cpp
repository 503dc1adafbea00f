// The return pump's absolute level check (issue 25 part 2; tolerance set before the first run,
// with the physics test tests/physics/return_pump_test.cpp): on the CI-sized sloping seawall with
// the crest at still water, the mean level at the toe gauge over the report's steady window with
// the pump on is within 3 mm (0.05 H) of still water. It missed at this size when first run
// (inside the physics test, 21 Dec): −5.2 mm (pump off −9.4 mm); the gauge read −2.4 mm in the
// first 2 s of a run of this flume (`overtop run cases/sloping_seawall.json --set dr0=0.02`),
// before the waves reach the toe, which is the kernel-sum surface's bias at dr0 = 2 cm, and wave
// set-down at the toe is about −1.4 mm by linear theory. Kept here, missed, rather than loosened.
#include "tests/support/overtopping_run.h"
#include "tests/support/return_pump_run.h"

using namespace overtop::test;

TEST(ReturnPumpValidation, ToeLevelWithinThreeMillimetresOfStillWater) {
  const OvertoppingRecord on = run_overtopping("sloping_seawall.json", return_pump_short_flume(true));
  ASSERT_TRUE(on.completed);
  ASSERT_FALSE(on.toe_t.empty());
  const double toe = mean_from(on.toe_t, on.toe_eta, on.steady_from);
  std::printf("toe mean level from %.2f s with the pump on: %+.5f m\n", on.steady_from, toe);
  EXPECT_LE(std::abs(toe), 0.003);
}
