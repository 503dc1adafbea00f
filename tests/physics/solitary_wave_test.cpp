// Solitary wave from Goring's paddle trajectory on a flat bed (cases/solitary_flat.json): crest
// amplitude loss at most 5 % between gauges 5 and 15 depths from the paddle, and celerity within
// 3 % of sqrt(g (d + H)). Tolerances from the wavemaker issue (#10), fixed before any result was
// seen. CI size: d/dr0 = 10 (the preset's default is 20; the issue sets no resolution for this
// check), h = 2 dr0 as the preset; the flume ends 5 depths past the last gauge, so the end wall's
// reflection is not back at it while the crest passes.
#include <cmath>

#include "tests/support/wave_records.h"

using namespace overtop::test;

namespace {

constexpr double kDepth = 0.1, kG = 9.81;

}  // namespace

TEST(SolitaryWave, AmplitudeKeptAndCelerity) {
  const auto dir = run_preset("solitary_flat.json", {"dr0=0.01", "output.fps=100"}, "solitary_wave");
  const Crest a5 = crest(read_csv(dir / "probes" / "g5d.csv"));
  const Crest a15 = crest(read_csv(dir / "probes" / "g15d.csv"));
  std::printf("solitary (d/dr0 = 10): crest %.5f m at %.4f s (5 d), %.5f m at %.4f s (15 d); target 0.02 m\n",
              a5.eta, a5.t, a15.eta, a15.t);
  ASSERT_TRUE(a5.whole && a15.whole) << "the crest's top half must pass both gauges within the run";
  EXPECT_GT(a5.eta, 0.5 * 0.02);  // a wave did arrive

  const double loss = 1.0 - a15.eta / a5.eta;
  std::printf("solitary (d/dr0 = 10): amplitude loss 5 d -> 15 d %.2f %%\n", 100.0 * loss);
  EXPECT_LE(loss, 0.05);

  // Celerity of the crest between 5 and 15 depths, against sqrt(g (d + H)) with H the mean
  // measured crest height over that stretch.
  const double c = (1.5 - 0.5) / (a15.t - a5.t);
  const double H = 0.5 * (a5.eta + a15.eta);
  const double c_theory = std::sqrt(kG * (kDepth + H));
  std::printf("solitary (d/dr0 = 10): celerity %.4f m/s, sqrt(g (d + H)) %.4f m/s (%+.1f %%)\n", c, c_theory,
              100.0 * (c / c_theory - 1.0));
  EXPECT_NEAR(c, c_theory, 0.03 * c_theory);
}
