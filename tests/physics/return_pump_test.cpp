// The return pump (issue 25 part 2, solver/return_pump): on the CI-sized sloping seawall of
// overtopping_gate_basin_test.cpp (paddle at x = 0.7 m, dr0 = 2 cm) with the crest at still water
// (Rc = 0, so that water goes over every wave), the same run with the pump on and off. Tolerances,
// set before the first run:
//  - pump on, the flume's water (fluid seaward of the gate) at the end is within 2 particles
//    (plus what is between the gate and the basin, not yet collected) of what it started with,
//    and off it has lost at least 10 particles (so the check is not vacuous);
//  - the mean level at the toe gauge (x = 1.75 m) over the report's steady window: pump on above
//    pump off by at least half the level that the off run's loss means spread over the flume's
//    wet length (the other level check set with it, pump on within 3 mm of still water, missed:
//    −5.2 mm at this size, the gauge reading −2.4 mm already before the waves arrive; it is
//    tests/validation/return_pump_validation_test.cpp);
//  - the gate still counts what goes over: its volume equals what is in the basin plus what the
//    pump returned, within 5 % (issue 11's tolerance).
#include "tests/support/overtopping_run.h"
#include "tests/support/return_pump_run.h"

using namespace overtop::test;

TEST(ReturnPump, HoldsTheLevelAtTheToeWhileTheSeawallOvertops) {
  const OvertoppingRecord on = run_overtopping("sloping_seawall.json", return_pump_short_flume(true));
  const OvertoppingRecord off = run_overtopping("sloping_seawall.json", return_pump_short_flume(false));
  ASSERT_TRUE(on.completed && off.completed);
  ASSERT_FALSE(on.toe_t.empty());
  print_record("pump on", on);
  print_record("pump off", off);
  const double particle = on.particle_volume;
  // Wet length of the short flume: 0.3 m of flat bed and the beach to the still-water line
  // (1:10 from y = 0 at x = 1.0 to the toe at 1.8, y = 0.08, then the 1:3 face to y = 0.2).
  const double wet_length = 2.16 - 0.7;
  const double loss_on = on.seaward_start - on.seaward_end, loss_off = off.seaward_start - off.seaward_end;
  const double toe_on = mean_from(on.toe_t, on.toe_eta, on.steady_from);
  const double toe_off = mean_from(off.toe_t, off.toe_eta, off.steady_from);
  std::printf("flume water lost: pump on %.6f m3/m (%.1f particles, %.6f in transit), off %.6f m3/m (%.1f); "
              "toe mean level from %.2f s: on %+.5f m, off %+.5f m; off's loss spread over %.2f m: %.5f m\n",
              loss_on, loss_on / particle, on.landward, loss_off, loss_off / particle, on.steady_from, toe_on,
              toe_off, wet_length, loss_off / wet_length);
  EXPECT_GE(loss_off, 10.0 * particle);
  EXPECT_LE(std::abs(loss_on), on.landward + 2.0 * particle);
  EXPECT_GT(on.returned, 10.0 * particle);
  EXPECT_GE(toe_on - toe_off, 0.5 * loss_off / wet_length);
  EXPECT_NEAR(on.final_gate, on.landward + on.returned, 0.05 * (on.landward + on.returned));
}
