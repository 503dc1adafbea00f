// Overtopping on the sloping seawall, CI-sized: the same beach, seawall and basin as
// cases/sloping_seawall.json, but the paddle moved from x = 0 to 0.7 m (0.3 m of flat bed before the
// beach instead of 1.0 m), dr0 = 2 cm and one whole wave in the report's steady window. Checks, both
// issue 11's with the tolerance fixed there before any result: the gate's cumulative volume equals
// the fluid found landward of it at the end (the basin, and the crest behind the gate) within 5 %,
// and the volume per wave falls as the crest rises. The long version (whole flume, 8 s) is
// tests/validation/overtopping_gate_basin_test.cpp.
#include "tests/support/overtopping_run.h"
#include "tests/support/short_seawall_flume.h"

using namespace overtop::test;

namespace {

std::vector<std::string> with_crest(const char* rc) {
  std::vector<std::string> sets = short_seawall_flume(/*toe_gauge=*/false);
  sets.push_back(std::string("structure.crest_height=") + rc);
  return sets;
}

}  // namespace

// One test for both checks: ctest runs each test in a process of its own, so two tests would
// run the two simulations twice.
TEST(SlopingSeawallShortFlume, GateMatchesTheBasinAndVolumePerWaveFallsAsTheCrestRises) {
  const OvertoppingRecord low = run_overtopping("sloping_seawall.json", with_crest("0"));
  // At this size Rc = 0.015 m still lets a few particles over per wave (Rc = 0.03 m none), so both
  // crests test the gate against the basin and "falls" compares two measured volumes.
  const OvertoppingRecord high = run_overtopping("sloping_seawall.json", with_crest("0.015"));
  expect_gate_matches_basin_and_volume_falls(low, high);
}
