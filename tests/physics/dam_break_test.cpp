// Dam-break surge front against Martin & Moyce (1952), n² = 2, and resolution convergence.
// Tolerances are the solver-core issue's, fixed before any result was seen: SPH fronts run
// 10–20 % ahead of these experiments (the gate took time to lift), so the raw mean relative
// error may be up to 20 %; after the best shift ΔT ∈ [0, 0.4] (simulation ahead) the mean must be
// ≤ 5 % and the max ≤ 10 %; the default run and one at 1.5·dr0 must differ by ≤ 5 % (mean
// relative difference of the front over the same instants).
#include "tests/support/solver_run.h"
#include "tests/support/surge_front.h"

using namespace overtop::test;

namespace {

Front run_front(double dr0) {
  // To T = 3.05, sampled every 2.5 ms. Surface viscosity on, as the preset ships.
  const SolverRun run = run_solver("dam_break.json", {"dr0=" + std::to_string(dr0),
                                                      "duration=" + std::to_string(3.05 / kFrontTimeScale),
                                                      "output.fps=40", "output.playback=0.1"});
  return run.completed ? front_from(run.probe("front")) : Front{};
}

}  // namespace

TEST(DamBreak, FrontAgainstMartinMoyceAndConvergence) {
  const double dr0 = kColumnWidth / 40.0;  // the preset's default resolution
  const Front fine = run_front(dr0);
  const Front coarse = run_front(1.5 * dr0);
  ASSERT_FALSE(fine.T.empty());
  ASSERT_FALSE(coarse.T.empty());
  expect_front_matches_martin_moyce(fine, "dam break");

  double diff = 0.0;
  int n = 0;
  for (double T = 0.5; T <= 3.0; T += 0.1, ++n)
    diff += std::abs(interpolate(fine.T, fine.Z, T) - interpolate(coarse.T, coarse.Z, T)) /
            interpolate(fine.T, fine.Z, T);
  diff /= n;
  std::printf("dam break: default vs 1.5 dr0 mean front difference %.3f\n", diff);
  EXPECT_LE(diff, 0.05);
}
