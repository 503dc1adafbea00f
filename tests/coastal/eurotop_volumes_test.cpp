// EurOtop (2018) individual overtopping volumes on smooth slopes (coastal/eurotop_volumes.h):
// run-up, P_ov, the Weibull scale and shape, V_max; and the mean-discharge formula on the two CLASH
// tests the validation presets reproduce (tests/data/clash_smooth_1to3_103-015_103-016.csv).
#include "coastal/eurotop_volumes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/coastal/reference_csv.h"

namespace overtop::coastal {
namespace {

EurotopConditions slope(double hm0, double tm10, double rc) {
  EurotopConditions c;
  c.hm0 = hm0;
  c.tm10 = tm10;
  c.crest_freeboard = rc;
  c.toe_depth = 0.7;
  c.cot_alpha = 3.0;
  return c;
}

// Tolerances, set before the results were seen: formula values are the same arithmetic done
// twice (relative 1e-12); numbers printed in a source carry its rounding (stated at each).
constexpr double kRelTol = 1e-12;

TEST(EurotopVolumes, RunupIsTheSmallerOfTheBreakingAndTheMaximumFormula) {
  // s = 0.04 on 1:3: ξ = (1/3)/0.2 = 1.667, breaking 1.65 ξ = 2.750 below the maximum
  // 4 − 1.5/sqrt(ξ) = 2.838 (eqs 5.1, 5.2 with γ = 1).
  EurotopConditions c = slope(0.1, std::sqrt(2.0 * M_PI * 0.1 / (9.81 * 0.04)), 0.1);
  const double xi = eurotop_breaker_parameter(c);
  EXPECT_NEAR(xi, 1.0 / 3.0 / 0.2, 1e-9);
  EXPECT_NEAR(eurotop_runup_2percent(c), 0.1 * 1.65 * xi, kRelTol);
  // Long waves on the same slope (s = 0.005, ξ = 4.71): the maximum 4 − 1.5/sqrt(ξ) = 3.309 governs.
  c.tm10 = std::sqrt(2.0 * M_PI * 0.1 / (9.81 * 0.005));
  const double xi_long = eurotop_breaker_parameter(c);
  EXPECT_NEAR(eurotop_runup_2percent(c), 0.1 * (4.0 - 1.5 / std::sqrt(xi_long)), kRelTol);
  c.cot_alpha = 0.0;
  EXPECT_EQ(eurotop_runup_2percent(c), 0.0);
}

TEST(EurotopVolumes, TwoPercentOfTheWavesOvertopACrestAtTheTwoPercentRunup) {
  EurotopConditions c = slope(0.15, 1.4, 0.0);
  c.crest_freeboard = eurotop_runup_2percent(c);  // the definition of Ru2%
  EXPECT_NEAR(eurotop_volume_distribution(c, 1e-3, 1.2).probability, 0.02, kRelTol);
  c.crest_freeboard = 0.0;  // a crest at still water: every wave overtops
  EXPECT_NEAR(eurotop_volume_distribution(c, 1e-3, 1.2).probability, 1.0, kRelTol);
}

TEST(EurotopVolumes, WeibullScaleShapeAndMaximum) {
  // EurOtop (2007) gives the scale for b = 0.75 as a = 0.84 T_m q / P_ov (printed to two
  // digits: 1/Γ(1 + 1/0.75) = 0.8399, so 0.5 %).
  const OvertoppingVolumeDistribution d = weibull_volumes(2e-3, 1.5, 0.2, 0.75);
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.a / (1.5 * 2e-3 / 0.2), 0.84, 0.005 * 0.84);
  // Volume balance: N_ow E[V] = q N_w T_m, so E[V] = q T_m / P_ov; the Weibull mean integrated
  // numerically (midpoint rule over the quantiles, 2e5 points: 1e-3).
  double mean = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) mean += d.a * std::pow(-std::log((i + 0.5) / n), 1.0 / d.b) / n;
  EXPECT_NEAR(mean, 2e-3 * 1.5 / 0.2, 1e-3 * mean);
  EXPECT_NEAR(d.exceedance(d.a), std::exp(-1.0), kRelTol);
  // V_max = a (ln N_ow)^(1/b): the volume exceeded once in N_ow.
  EXPECT_NEAR(d.exceedance(d.max_volume(250.0)), 1.0 / 250.0, 1e-12);
  EXPECT_FALSE(weibull_volumes(0.0, 1.5, 0.2, 0.75).ok);
}

TEST(EurotopVolumes, ShapeFactorForSmoothSlopes) {
  // b = 0.73 + 55 (q/(g Hm0 Tm-1,0))^0.8: 0.73 for small discharges, larger (volumes less
  // skewed) for large ones.
  const EurotopConditions c = slope(0.173, 1.409, 0.1);
  const double q = 4.31e-3;
  const OvertoppingVolumeDistribution d = eurotop_volume_distribution(c, q, 1.3);
  ASSERT_TRUE(d.ok) << d.note;
  EXPECT_NEAR(d.b, 0.73 + 55.0 * std::pow(q / (9.81 * 0.173 * 1.409), 0.8), kRelTol);
  EXPECT_NEAR(eurotop_volume_distribution(c, 1e-9, 1.3).b, 0.73, 1e-4);
  EurotopConditions wall = c;
  wall.cot_alpha = 0.0;
  EXPECT_FALSE(eurotop_volume_distribution(wall, q, 1.3).ok);
}

// CLASH tests 103-015 and 103-016 (smooth 1:3, flat foreshore): the CSV's computed breaker
// parameter is ours (printed to 6 digits: 1e-4), and EurOtop's mean q (the smaller of 5.10 and
// 5.11) for the measured toe conditions lies within a factor 3 of the measured q — a loose bound
// chosen before the numbers were seen: the formula is a fit through the CLASH data, whose
// scatter about it is of that order.
TEST(EurotopVolumes, ClashSmoothSlopeTestsAgainstTheMeanFormula) {
  const std::vector<test::CsvRow> rows = test::read_reference_csv("clash_smooth_1to3_103-015_103-016.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const test::CsvRow& r : rows) {
    EurotopConditions c;
    c.hm0 = std::stod(r.at("Hm0_toe [m]"));
    c.tm10 = std::stod(r.at("Tm-1,0_toe [s]"));
    c.crest_freeboard = std::stod(r.at("Rc [m]"));
    c.toe_depth = std::stod(r.at("h_toe [m]"));
    c.cot_alpha = std::stod(r.at("cot_alpha_d [-]"));
    const double measured = std::stod(r.at("q [m3/s per m]"));
    const double xi = std::stod(r.at("xi_m-1,0=tan(alpha)/sqrt(s_m-1,0) [-] (computed)"));
    EXPECT_NEAR(eurotop_breaker_parameter(c), xi, 1e-4 * xi) << r.at("Name");
    const EurotopPrediction p = eurotop_smooth_slope(c);
    std::printf("CLASH %s: EurOtop q = %.3g (band %.3g - %.3g), measured %.3g m3/s per m\n", r.at("Name").c_str(), p.q,
                p.q_lower, p.q_upper, measured);
    EXPECT_LT(measured, 3.0 * p.q) << r.at("Name");
    EXPECT_GT(measured, p.q / 3.0) << r.at("Name");
  }
}

}  // namespace
}  // namespace overtop::coastal
