// Solitary wave from Goring's paddle trajectory on a flat bed: crest amplitude loss at most 5 %
// between gauges 5 and 15 depths from the paddle, and celerity within 3 % of sqrt(g (d + H)).
// Tolerances from the wavemaker issue (#10), fixed before any result was seen. CI size: d/dr0 =
// 15 (the preset's default is 20); the flume ends 5 depths past the last gauge, so the wall's
// reflection of the wave's leading edge has not come back to it when the crest passes.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kDepth = 0.1, kG = 9.81;

struct Crest {
  double t = 0.0, eta = -1.0;
};

// Crest height: the highest sample. Crest arrival: the centroid in time of the part of the
// record above half that height, which for a symmetric pulse is the crest's time and, using a
// few dozen samples, does not jump with the gauge noise the way the single highest sample does.
Crest crest(const Table& g) {
  const auto& t = g["t [s]"];
  const auto& eta = g["eta [m]"];
  Crest c;
  for (double e : eta) c.eta = std::max(c.eta, e);
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (eta[i] > 0.5 * c.eta) {
      sum += t[i] * eta[i];
      weight += eta[i];
    }
  c.t = sum / weight;
  return c;
}

}  // namespace

TEST(WavesSolitary, AmplitudeKeptAndCelerity) {
  const auto dir = run_preset("solitary_flat.json", {"dr0=0.006666666666666667"}, "waves_solitary");
  const Crest a5 = crest(read_csv(dir / "probes" / "g5d.csv"));
  const Crest a10 = crest(read_csv(dir / "probes" / "g10d.csv"));
  const Crest a15 = crest(read_csv(dir / "probes" / "g15d.csv"));
  std::printf(
      "solitary: crest %.5f m at %.3f s (5 d), %.5f m at %.3f s (10 d), %.5f m at %.3f s (15 d); target 0.02 "
      "m\n",
      a5.eta, a5.t, a10.eta, a10.t, a15.eta, a15.t);
  const double loss = 1.0 - a15.eta / a5.eta;
  std::printf("solitary: amplitude loss 5 d -> 15 d %.2f %%\n", 100.0 * loss);
  EXPECT_LE(loss, 0.05);
  EXPECT_GT(a5.eta, 0.0);

  // Celerity of the crest between 5 and 15 depths, against sqrt(g (d + H)) with H the mean
  // measured crest height over that stretch.
  const double c = 1.0 / (a15.t - a5.t);
  const double H = 0.5 * (a5.eta + a15.eta);
  const double c_theory = std::sqrt(kG * (kDepth + H));
  std::printf("solitary: celerity %.4f m/s, sqrt(g (d + H)) %.4f m/s (%+.1f %%)\n", c, c_theory,
              100.0 * (c / c_theory - 1.0));
  EXPECT_NEAR(c, c_theory, 0.03 * c_theory);
}
