// ISPH dam break against Martin & Moyce (1952), n² = 2, surface viscosity on as the preset ships,
// at the CI size dr0 = a/30 (the surface-viscosity-off run and the time-step check are in
// tests/validation/isph_dam_break_test.cpp). Tolerances are the solver-core issue's (see
// dam_break_test.cpp), fixed before any result was seen: raw mean relative error ≤ 20 %; after the
// best shift ΔT ∈ [0, 0.4] mean ≤ 5 %, max ≤ 10 %.
#include "tests/support/solver_run.h"
#include "tests/support/surge_front.h"

using namespace overtop::test;

TEST(IsphDamBreak, FrontAgainstMartinMoyceSurfaceViscosityOn) {
  const SolverRun run = run_solver("dam_break.json", {"solver.scheme=isph", "dr0=" + std::to_string(kColumnWidth / 30.0),
                                                      "duration=" + std::to_string(3.05 / kFrontTimeScale),
                                                      "output.fps=40", "output.playback=0.1",
                                                      "surface_viscosity.enabled=true"});
  const Front f = run.completed ? front_from(run.probe("front")) : Front{};
  expect_front_matches_martin_moyce(f, "ISPH dam break (SV on)");
}
