// Active absorption at the paddle: in a closed flume one wavelength long, whose end wall reflects
// every wave and whose paddle would re-reflect them in phase, the incident height near the paddle
// (Mansard & Funke, three gauges) after five reflections (end wall, paddle, wall, paddle, wall)
// grows by at most 20 % over the height before the first reflection came back with absorption on,
// and visibly more (by 20 points or more) with it off. Tolerance from the wavemaker issue (#10),
// fixed before any result was seen. CI size: d/dr0 = 10 as the preset (h = 2 dr0), 7 s (the
// preset runs 11.6 s); two runs of about 1 100 particles, about 75 s of one core each here.
#include <cmath>

#include "coastal/reflection_analysis.h"
#include "tests/support/solver_run.h"

using namespace overtop::test;

namespace {

constexpr double kT = 0.8, kDepth = 0.1, kG = 9.81;

std::vector<overtop::coastal::GaugeRecord> gauges(const SolverRun& run) {
  std::vector<overtop::coastal::GaugeRecord> out;
  for (const auto& [name, x] : {std::pair<std::string, double>{"m1", 0.15}, {"m2", 0.221}, {"m3", 0.33}}) {
    const Table& t = run.probe(name);
    out.push_back({x, t["t [s]"], t["eta [m]"]});
  }
  return out;
}

double incident(const std::vector<overtop::coastal::GaugeRecord>& g, double t0, int periods) {
  const auto r =
      overtop::coastal::separate_incident_reflected(g, kDepth, kG, t0, t0 + periods * kT, 0.5 / kT, 1.5 / kT);
  EXPECT_TRUE(r.ok);
  return r.incident_height;
}

// Growth of the incident height: [1.3, 2.1] s is after the 0.8 s ramp has reached the gauges and
// before a wave re-reflected by the paddle is back at them; [5.4, 7.0] s is after the fifth
// reflection (at the end wall, about 5 s: the flume is crossed in about 1 s at cg = 0.72 m/s)
// has reached them.
double growth(const std::vector<std::string>& sets, const char* label) {
  const SolverRun run = run_solver("wave_absorption.json", sets);
  EXPECT_TRUE(run.completed);
  if (!run.completed) return NAN;
  const auto g = gauges(run);
  const double early = incident(g, 1.3, 1);
  const double late = incident(g, 5.4, 2);
  std::printf("absorption (%s): incident height early %.5f m, after five reflections %.5f m\n",
              label, early, late);
  return late / early - 1.0;
}

}  // namespace

TEST(WavesAbsorption, IncidentHeightDoesNotBuildUpWithAbsorption) {
  const std::vector<std::string> ci{"duration=7.0", "reflection_analysis.from_t=5.4"};
  std::vector<std::string> off_sets = ci;
  off_sets.push_back("waves.absorption=false");
  const double on = growth(ci, "waves_absorption_on");
  const double off = growth(off_sets, "waves_absorption_off");
  std::printf("absorption: growth on %+.1f %%, off %+.1f %%\n", 100.0 * on, 100.0 * off);
  EXPECT_LE(on, 0.20);
  EXPECT_GT(off, on + 0.2);
}
