// The return pump (issue 25 part 2, solver/return_pump): on the CI-sized sloping seawall of
// overtopping_gate_basin_test.cpp (paddle at x = 0.7 m, dr0 = 2 cm) with the crest at still water
// (Rc = 0, so that water goes over every wave), the same run with the pump on and off. Tolerances,
// set before the first run:
//  - pump on, the flume's water (fluid seaward of the gate) at the end is within 2 particles
//    (plus what is between the gate and the basin, not yet collected) of what it started with,
//    and off it has lost at least 10 particles (so the check is not vacuous);
//  - the mean level at the toe gauge (x = 1.75 m) over the report's steady window: pump on
//    within 3 mm (0.05 H) of still water; and pump on above pump off by at least half the level
//    that the off run's loss means spread over the flume's wet length;
//  - the gate still counts what goes over: its volume equals what is in the basin plus what the
//    pump returned, within 5 % (issue 11's tolerance).
#include "tests/support/overtopping_run.h"

using namespace overtop::test;

namespace {

std::vector<std::string> short_flume(bool pump) {
  return {
      "dr0=0.02",
      "waves.paddle_x=0.7",
      "domain.min=[0.45, -0.1]",
      R"(walls=[{"points": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08]]}])",
      R"(fluid=[{"polygon": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08], [2.16, 0.2], [0.7, 0.2]]}])",
      R"(probes=[{"name": "g1", "type": "wave_gauge", "x": 0.8}, {"name": "g2", "type": "wave_gauge", "x": 0.86},
                 {"name": "g3", "type": "wave_gauge", "x": 0.95}, {"name": "toe", "type": "wave_gauge", "x": 1.75},
                 {"name": "gate", "type": "overtopping_gate"}])",
      "duration=5.3",
      "reflection_analysis.from_t=3",
      "structure.crest_height=0",
      // The return zone on the short flume's flat bed, clear of the absorber's gauge.
      "return_pump.x=[0.82, 0.98]",
      std::string("return_pump.enabled=") + (pump ? "true" : "false"),
  };
}

double mean_from(const std::vector<double>& t, const std::vector<double>& v, double from) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) s += v[i], ++n;
  return n ? s / n : 0.0;
}

}  // namespace

TEST(ReturnPump, HoldsTheLevelAtTheToeWhileTheSeawallOvertops) {
  const OvertoppingRecord on = run_overtopping("sloping_seawall.json", short_flume(true));
  const OvertoppingRecord off = run_overtopping("sloping_seawall.json", short_flume(false));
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
  EXPECT_LE(std::abs(toe_on), 0.003);
  EXPECT_GE(toe_on - toe_off, 0.5 * loss_off / wet_length);
  EXPECT_NEAR(on.final_gate, on.landward + on.returned, 0.05 * (on.landward + on.returned));
}
