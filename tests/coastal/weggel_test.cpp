// The SPM/Weggel method against every worked example of the ACES User's Guide, section 5-2
// (tests/data/weggel_aces_userguide_examples.csv). These are computed
// examples, not measurements: they check the implementation of the formulas, not the physics.
#include "coastal/weggel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/coastal/reference_csv.h"

namespace overtop::coastal {
namespace {

using test::cell_number;
using test::CsvRow;

// ACES works in feet: g = 32.17 ft/s² (H0/gT² = 6.386/(32.17·100) = 0.001985 as printed).
constexpr double kGravityFt = 32.17;
constexpr double kMphPerKnot = 1.15078;
constexpr double kFootInMetres = 0.3048;

// Tolerances, set before the results were seen: one unit in the last digit ACES prints
// (3 decimals for heights, run-ups and Q, 6 for H0/gT², 4 for the m³/s per m conversion).
// ACES rounds its printed outputs; its intermediate values are not printed, so half a unit
// would fail on rounding that happened inside ACES rather than on a wrong formula.
constexpr double kHeightTolFt = 1e-3;
constexpr double kRatioTol = 1e-3;
constexpr double kSteepnessTol = 1e-6;
constexpr double kQTolFt = 1e-3;
constexpr double kQTolSi = 1e-4;

double need(const CsvRow& row, const std::string& column) {
  const std::optional<double> v = cell_number(row, column);
  if (!v) throw std::runtime_error("empty cell " + column);
  return *v;
}

TEST(WeggelAces, ReproducesEveryUserGuideExample) {
  const std::vector<CsvRow> rows = test::read_reference_csv("weggel_aces_userguide_examples.csv");
  ASSERT_EQ(rows.size(), 8u);
  int checked_runup = 0, checked_q = 0;
  for (const CsvRow& row : rows) {
    SCOPED_TRACE("ACES example " + row.at("example"));
    const double hi = need(row, "Hi_or_Hs [ft]"), t = need(row, "T_or_Tp [s]");
    const double ds = need(row, "ds_toe_depth [ft]"), cot = need(row, "cot_theta_structure [-]");
    const double f = need(row, "F_freeboard=hs-ds [ft] (computed)");
    EXPECT_NEAR(need(row, "hs_structure_height_above_toe [ft]") - ds, f, 1e-12);

    const double h0 = weggel_deepwater_height(hi, t, ds, kGravityFt);
    EXPECT_NEAR(h0, need(row, "H0_deepwater_out [ft]"), kHeightTolFt);
    EXPECT_NEAR(ds / h0, need(row, "ds_over_H0_out [-]"), kRatioTol);
    EXPECT_NEAR(h0 / (kGravityFt * t * t), need(row, "H0_over_gT2_out [-]"), kSteepnessTol);

    // Run-up on an infinitely high structure, from the height at the toe.
    const std::optional<double> a = cell_number(row, "a_rough_runup [-]");
    const std::optional<double> b = cell_number(row, "b_rough_runup [-]");
    const double runup = a && b ? rough_slope_runup(hi, t, cot, *a, *b, kGravityFt)
                                : ahrens_titus_runup(hi, t, ds, cot, kGravityFt);
    if (const std::optional<double> r_out = cell_number(row, "R_runup_out [ft]")) {
      EXPECT_NEAR(runup, *r_out, kHeightTolFt);
      ++checked_runup;
    }

    const std::optional<double> q_out = cell_number(row, "Q_overtopping_out [ft3/s per ft]");
    if (!q_out) continue;
    WeggelInputs in;
    in.deepwater_height = h0;
    in.freeboard = f;
    in.runup = cell_number(row, "R_given [ft]").value_or(runup);
    in.q0_star = need(row, "Qstar0_overtopping [-]");
    in.alpha = need(row, "alpha_overtopping [-]");
    in.cot_theta = cot;
    in.wind_speed_mph = need(row, "U_onshore_wind [kn]") * kMphPerKnot;
    in.g = kGravityFt;
    const bool irregular = row.at("wave_type").find("irregular") != std::string::npos;
    const double q = irregular ? weggel_irregular(in) : weggel_regular(in);
    EXPECT_NEAR(q, *q_out, kQTolFt);
    EXPECT_NEAR(q * kFootInMetres * kFootInMetres, need(row, "Q_overtopping_out [m3/s per m] (computed)"), kQTolSi);
    ++checked_q;
  }
  EXPECT_EQ(checked_runup, 6);  // examples 1, 2, 5, 6, 7, 8
  EXPECT_EQ(checked_q, 6);      // examples 3–8
}

TEST(WeggelAces, AlphaFromTheSlopeIsAcesApproximation) {
  // The examples' α = 0.076463 is ACES's α for a 1:3 slope (reference method CSV).
  EXPECT_NEAR(weggel_alpha_from_slope(3.0), 0.076463, 5e-7);
  EXPECT_NEAR(weggel_alpha_from_slope(0.0), 0.06, 1e-15);  // vertical: sin θ = 1
}

TEST(WeggelAces, NoOvertoppingWhenTheRunupDoesNotReachTheCrest) {
  WeggelInputs in;
  in.deepwater_height = 1.0;
  in.q0_star = 0.025;
  in.alpha = 0.076;
  in.cot_theta = 3.0;
  in.runup = 2.0;
  in.freeboard = 2.0;
  EXPECT_EQ(weggel_regular(in), 0.0);
  in.freeboard = 1.0;
  const double q_low = weggel_regular(in);
  in.freeboard = 1.5;
  EXPECT_GT(q_low, weggel_regular(in));  // a higher crest lets less over
  EXPECT_GT(weggel_regular(in), 0.0);
  in.q0_star = 0.0;  // not given
  EXPECT_EQ(weggel_regular(in), 0.0);
}

TEST(WeggelAces, DeepWaterHeightIsTheHeightInDeepWater) {
  // Ks → 1 in deep water (kd ≫ 1): a wave in 1000 m of water with T = 5 s is already deep.
  EXPECT_NEAR(weggel_deepwater_height(1.0, 5.0, 1000.0, 9.81), 1.0, 1e-9);
}

}  // namespace
}  // namespace overtop::coastal
