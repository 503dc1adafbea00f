#pragma once
// Dam-break surge front against Martin & Moyce (1952), n² = 2, shared by the WCSPH and ISPH
// tests: the front in T = t·sqrt(2g/a), Z/a, its relative error over T ∈ [0.5, 3.0], and the
// best shift ΔT ∈ [0, 0.4] (simulation ahead: the experiment's gate took time to lift). From the
// surge_front probe's series however it was obtained (in memory, or a run folder's front.csv).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/support/table.h"

namespace overtop::test {

constexpr double kColumnWidth = 0.146;  // a, m
inline const double kFrontTimeScale = std::sqrt(2.0 * 9.81 / kColumnWidth);

struct Front {
  std::vector<double> T, Z;  // dimensionless time and front position
};

// From the surge_front probe's series ("t [s]", "front_x [m]").
inline Front front_from(const Table& t) {
  Front f;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    f.T.push_back(t["t [s]"][i] * kFrontTimeScale);
    f.Z.push_back(t["front_x [m]"][i] / kColumnWidth);
  }
  return f;
}

inline Table martin_moyce() {
  return read_csv(std::filesystem::path(OVERTOP_SOURCE_DIR) / "cases/data/dambreak_front_MM1952_n2-2_table_lethe.csv");
}

struct FrontErrors {
  double mean = 0.0, max = 0.0;
};

// Relative error of the simulation shifted later by `shift` against the experiment.
inline FrontErrors front_errors(const Front& sim, const Table& exp, double shift) {
  FrontErrors e;
  int n = 0;
  const auto& T = exp["T_t_sqrt_2g_over_a [-]"];
  const auto& Z = exp["Z_over_a [-]"];
  for (std::size_t i = 0; i < T.size(); ++i) {
    if (T[i] < 0.5 || T[i] > 3.0) continue;
    const double rel = std::abs(interpolate(sim.T, sim.Z, T[i] - shift) - Z[i]) / Z[i];
    e.mean += rel;
    e.max = std::max(e.max, rel);
    ++n;
  }
  e.mean /= n;
  return e;
}

struct FrontComparison {
  FrontErrors raw, best;
  double shift = 0.0;
};

inline FrontComparison compare_front(const Front& sim, const Table& exp) {
  FrontComparison c;
  c.raw = c.best = front_errors(sim, exp, 0.0);
  for (double s = 0.0; s <= 0.4 + 1e-9; s += 0.01) {
    const FrontErrors e = front_errors(sim, exp, s);
    if (e.mean < c.best.mean) {
      c.best = e;
      c.shift = s;
    }
  }
  return c;
}

// The solver-core issue's front tolerances (fixed before any result): raw mean relative error
// ≤ 20 % (SPH fronts run ahead of this experiment), and after the best shift mean ≤ 5 %, max ≤ 10 %.
inline void expect_front_matches_martin_moyce(const Front& f, const std::string& label) {
  ASSERT_FALSE(f.T.empty()) << label;
  const FrontComparison c = compare_front(f, martin_moyce());
  std::printf("%s: raw mean %.3f, max %.3f; shift %.2f: mean %.3f, max %.3f\n", label.c_str(), c.raw.mean,
              c.raw.max, c.shift, c.best.mean, c.best.max);
  EXPECT_LE(c.raw.mean, 0.20) << label;
  EXPECT_LE(c.best.mean, 0.05) << label;
  EXPECT_LE(c.best.max, 0.10) << label;
}

}  // namespace overtop::test
