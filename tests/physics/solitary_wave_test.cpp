// Solitary wave from Goring's paddle trajectory on a flat bed (cases/solitary_flat.json): crest
// amplitude loss at most 5 % between gauges 5 and 15 depths from the paddle, and celerity within
// 3 % of sqrt(g (d + H)). Tolerances from the wavemaker issue (#10), fixed before any result was
// seen. CI size: d/dr0 = 10 (the preset's default is 20; the issue sets no resolution for this
// check), h = 2 dr0 as the preset; the flume ends 5 depths past the last gauge, so the end wall's
// reflection is not back at it while the crest passes.
#include <cmath>

#include "tests/support/solver_run.h"
#include "tests/support/wave_measures.h"

using namespace overtop::test;

TEST(SolitaryWave, AmplitudeKeptAndCelerity) {
  const SolverRun run = run_solver("solitary_flat.json", {"dr0=0.01", "output.fps=100"});
  ASSERT_TRUE(run.completed);
  const Crest a5 = crest(run.probe("g5d"));
  const Crest a15 = crest(run.probe("g15d"));
  std::printf("solitary (d/dr0 = 10): crest %.5f m at %.4f s (5 d), %.5f m at %.4f s (15 d); target 0.02 m\n",
              a5.eta, a5.t, a15.eta, a15.t);
  expect_solitary_kept(a5, a15, "solitary (d/dr0 = 10)");
}
