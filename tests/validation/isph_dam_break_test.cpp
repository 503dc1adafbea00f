// ISPH dam break against Martin & Moyce (1952), n² = 2, with surface viscosity off and on, and
// ISPH's time step against WCSPH's. Tolerances are the solver-core issue's (see
// dam_break_test.cpp), fixed before any result was seen: raw mean relative error ≤ 20 %; after the
// best shift ΔT ∈ [0, 0.4] mean ≤ 5 %, max ≤ 10 %. Issue 9: with c0 = 10 sqrt(2 g H) (the default)
// and CFL 0.2 in both schemes, ISPH's mean dt at least 3× WCSPH's over the same duration.
// CI size dr0 = a/30.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kA = 0.146;
const double kTimeScale = std::sqrt(2.0 * 9.81 / kA);
const std::string kDr0 = "dr0=" + std::to_string(kA / 30.0);

struct Front {
  std::vector<double> T, Z;
};

Front run_front(const std::string& folder, bool surface_viscosity) {
  const auto dir = run_preset("dam_break.json",
                              {"solver.scheme=isph", kDr0, "duration=" + std::to_string(3.05 / kTimeScale),
                               "output.fps=40", "output.playback=0.1",
                               std::string("surface_viscosity.enabled=") + (surface_viscosity ? "true" : "false")},
                              folder);
  Front f;
  if (dir.empty() || !std::filesystem::exists(dir / "probes" / "front.csv")) return f;
  const Table t = read_csv(dir / "probes" / "front.csv");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    f.T.push_back(t["t [s]"][i] * kTimeScale);
    f.Z.push_back(t["front_x [m]"][i] / kA);
  }
  return f;
}

struct Errors {
  double mean = 0.0, max = 0.0;
};

Errors errors(const Front& sim, const Table& exp, double shift) {
  Errors e;
  int n = 0;
  const auto& T = exp["T_t_sqrt_2g_over_a [-]"];
  const auto& Z = exp["Z_over_a [-]"];
  for (std::size_t i = 0; i < T.size(); ++i) {
    if (T[i] < 0.5 || T[i] > 3.0) continue;
    const double z = interpolate(sim.T, sim.Z, T[i] - shift);
    const double rel = std::abs(z - Z[i]) / Z[i];
    e.mean += rel;
    e.max = std::max(e.max, rel);
    ++n;
  }
  e.mean /= n;
  return e;
}

void check_front(const std::string& folder, bool surface_viscosity) {
  const Table exp = read_csv(std::filesystem::path(OVERTOP_REFERENCE_DIR) / "dambreak_front_MM1952_n2-2_table_lethe.csv");
  const Front f = run_front(folder, surface_viscosity);
  ASSERT_FALSE(f.T.empty());
  const Errors raw = errors(f, exp, 0.0);
  Errors best = raw;
  double best_shift = 0.0;
  for (double s = 0.0; s <= 0.4 + 1e-9; s += 0.01) {
    const Errors e = errors(f, exp, s);
    if (e.mean < best.mean) {
      best = e;
      best_shift = s;
    }
  }
  std::printf("ISPH dam break (SV %s): raw mean %.3f, max %.3f; shift %.2f: mean %.3f, max %.3f\n",
              surface_viscosity ? "on" : "off", raw.mean, raw.max, best_shift, best.mean, best.max);
  EXPECT_LE(raw.mean, 0.20);
  EXPECT_LE(best.mean, 0.05);
  EXPECT_LE(best.max, 0.10);
}

}  // namespace

TEST(IsphDamBreak, FrontAgainstMartinMoyceSurfaceViscosityOff) { check_front("isph_dam_break_sv_off", false); }

TEST(IsphDamBreak, FrontAgainstMartinMoyceSurfaceViscosityOn) { check_front("isph_dam_break_sv_on", true); }

TEST(IsphDamBreak, TimeStepAtLeastThreeTimesWcsph) {
  // 0.15 s: the column's collapse and the surge's start, where both schemes' dt are set by the flow.
  const std::vector<std::string> common{kDr0, "duration=0.15", "solver.cfl=0.2", "solver.c0=0", "output.fps=40",
                                        "output.playback=0.1"};
  auto sets = [&](const std::string& scheme) {
    std::vector<std::string> s = common;
    s.push_back("solver.scheme=" + scheme);
    return s;
  };
  const auto isph = read_json(run_preset("dam_break.json", sets("isph"), "isph_dam_break_dt_isph") / "summary.json");
  const auto wcsph = read_json(run_preset("dam_break.json", sets("wcsph"), "isph_dam_break_dt_wcsph") / "summary.json");
  const double steps_isph = isph["steps"], steps_wcsph = wcsph["steps"];
  std::printf("dam break steps over 0.15 s: ISPH %.0f, WCSPH %.0f, ratio of mean dt %.2f\n", steps_isph, steps_wcsph,
              steps_wcsph / steps_isph);
  EXPECT_GE(steps_wcsph, 3.0 * steps_isph);
}
