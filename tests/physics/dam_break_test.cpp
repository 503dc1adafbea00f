// Dam-break surge front against Martin & Moyce (1952), n² = 2, and resolution convergence.
// Tolerances are the solver-core issue's, fixed before any result was seen: SPH fronts run
// 10–20 % ahead of these experiments (the gate took time to lift), so the raw mean relative
// error may be up to 20 %; after the best shift ΔT ∈ [0, 0.4] (simulation ahead) the mean must be
// ≤ 5 % and the max ≤ 10 %; the default run and one at 1.5·dr0 must differ by ≤ 5 % (mean
// relative difference of the front over the same instants).
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kA = 0.146;                 // column width, m
const double kTimeScale = std::sqrt(2.0 * 9.81 / kA);  // T = t·sqrt(2g/a)

struct Front {
  std::vector<double> T, Z;  // dimensionless time and front position
};

Front run_front(const std::string& folder, double dr0) {
  // To T = 3.05, sampled every 2.5 ms; video off. Surface viscosity on, as the preset ships.
  const auto dir = run_preset("dam_break.json",
                              {"dr0=" + std::to_string(dr0), "duration=" + std::to_string(3.05 / kTimeScale),
                               "output.fps=40", "output.playback=0.1"},
                              folder);
  const Table t = read_csv(dir / "probes" / "front.csv");
  Front f;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    f.T.push_back(t["t [s]"][i] * kTimeScale);
    f.Z.push_back(t["front_x [m]"][i] / kA);
  }
  return f;
}

struct Errors {
  double mean = 0.0, max = 0.0;
};

// Relative error of the (shifted) simulation against the experiment over T ∈ [0.5, 3.0].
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

}  // namespace

TEST(DamBreak, FrontAgainstMartinMoyceAndConvergence) {
  const Table exp = read_csv(std::filesystem::path(OVERTOP_REFERENCE_DIR) / "dambreak_front_MM1952_n2-2_table_lethe.csv");
  const double dr0 = kA / 40.0;  // the preset's default resolution
  const Front fine = run_front("dam_break_default", dr0);
  const Front coarse = run_front("dam_break_coarse", 1.5 * dr0);

  const Errors raw = errors(fine, exp, 0.0);
  double best_shift = 0.0;
  Errors best = raw;
  for (double s = 0.0; s <= 0.4 + 1e-9; s += 0.01) {
    const Errors e = errors(fine, exp, s);
    if (e.mean < best.mean) {
      best = e;
      best_shift = s;
    }
  }
  RecordProperty("raw_mean_error", std::to_string(raw.mean));
  RecordProperty("best_shift", std::to_string(best_shift));
  std::printf("dam break: raw mean %.3f, max %.3f; shift %.2f: mean %.3f, max %.3f\n", raw.mean,
              raw.max, best_shift, best.mean, best.max);
  EXPECT_LE(raw.mean, 0.20);
  EXPECT_LE(best.mean, 0.05);
  EXPECT_LE(best.max, 0.10);

  double diff = 0.0;
  int n = 0;
  for (double T = 0.5; T <= 3.0; T += 0.1, ++n)
    diff += std::abs(interpolate(fine.T, fine.Z, T) - interpolate(coarse.T, coarse.Z, T)) /
            interpolate(fine.T, fine.Z, T);
  diff /= n;
  std::printf("dam break: default vs 1.5 dr0 mean front difference %.3f\n", diff);
  EXPECT_LE(diff, 0.05);
}
