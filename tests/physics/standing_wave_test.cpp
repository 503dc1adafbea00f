// Standing wave (first sloshing mode): period against linear theory, off and on; surface
// viscosity must not damp the wave itself: after three periods the amplitude with it on is within
// 10 % of the initial amplitude of the amplitude with it off. Tolerances from the
// surface-viscosity issue, fixed before any result was seen.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kLength = 0.5, kDepth = 0.25, kAmplitude = 0.0125, kG = 9.81;

double linear_period() {
  const double k = 2.0 * M_PI / (2.0 * kLength);
  return 2.0 * M_PI / std::sqrt(kG * k * std::tanh(k * kDepth));
}

struct Record {
  std::vector<double> t, eta;
};

Record run_wave(bool surface_viscosity, const std::string& folder) {
  const auto dir = run_preset("standing_wave.json",
                              {"dr0=0.01", "output.fps=50",
                               std::string("surface_viscosity.enabled=") + (surface_viscosity ? "true" : "false")},
                              folder);
  const Table g = read_csv(dir / "probes" / "left_gauge.csv");
  return {g["t [s]"], g["eta [m]"]};
}

// Mean period from the down-crossings of η (the record starts at a crest).
double measured_period(const Record& r) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (r.eta[i - 1] > 0.0 && r.eta[i] <= 0.0)
      crossings.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * r.eta[i - 1] / (r.eta[i - 1] - r.eta[i]));
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Crest height in the window of half a period around t.
double crest_near(const Record& r, double t, double half_width) {
  double crest = -1.0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (std::abs(r.t[i] - t) <= half_width) crest = std::max(crest, r.eta[i]);
  return crest;
}

}  // namespace

TEST(StandingWave, PeriodMatchesLinearTheoryAndSurfaceViscosityKeepsAmplitude) {
  const double T = linear_period();
  const Record off = run_wave(false, "standing_wave_off");
  const Record on = run_wave(true, "standing_wave_on");
  const double T_off = measured_period(off), T_on = measured_period(on);
  std::printf("standing wave: linear T %.4f s, off %.4f s, on %.4f s\n", T, T_off, T_on);
  EXPECT_NEAR(T_off, T, 0.03 * T);
  EXPECT_NEAR(T_on, T, 0.03 * T);

  const double a0 = crest_near(off, 0.0, 0.25 * T);
  const double a_off = crest_near(off, 3.0 * T, 0.25 * T);
  const double a_on = crest_near(on, 3.0 * T, 0.25 * T);
  std::printf("standing wave: initial crest %.5f m; after 3 T: off %.5f m, on %.5f m\n", a0, a_off, a_on);
  EXPECT_GT(a0, 0.8 * kAmplitude);
  EXPECT_NEAR(a_on, a_off, 0.10 * a0);
}
