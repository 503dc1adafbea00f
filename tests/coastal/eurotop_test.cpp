// EurOtop (2018) mean overtopping against the reference CSV
// (tests/data/eurotop2018_mean_overtopping_formulas.csv): the coefficients, their σ
// and design columns, and each equation's value against the CSV's formula text evaluated here
// from the CSV's own numbers.
#include "coastal/eurotop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/coastal/reference_csv.h"

namespace overtop::coastal {
namespace {

using test::cell_number;
using test::CsvRow;

// Tolerances, set before the results were seen. Coefficients are typed from the CSV, so they
// must agree to rounding (1e-12). The CSV's design columns are printed to the digits that
// mean ± σ needs, so 1e-9. Formula values are the same arithmetic done twice: relative 1e-12.
constexpr double kCoefficientTol = 1e-12;
constexpr double kDesignTol = 1e-9;
constexpr double kRelTol = 1e-12;

const CsvRow& row_for(const std::vector<CsvRow>& rows, const std::string& eq) {
  for (const CsvRow& r : rows)
    if (r.at("eq_no") == eq) return r;
  throw std::runtime_error("no row " + eq);
}

struct Case {
  EurotopEquation equation;
  const char* eq_no;
};
const Case kCases[] = {{EurotopEquation::Slope510, "5.10"},  {EurotopEquation::Slope511, "5.11"},
                       {EurotopEquation::Vertical71, "7.1"}, {EurotopEquation::Vertical75, "7.5"},
                       {EurotopEquation::Vertical77, "7.7"}, {EurotopEquation::Vertical78, "7.8"}};

TEST(EurotopOvertopping, CoefficientsAreTheReferenceCsvs) {
  const std::vector<CsvRow> rows = test::read_reference_csv("eurotop2018_mean_overtopping_formulas.csv");
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.eq_no);
    const CsvRow& row = row_for(rows, c.eq_no);
    const EurotopCoefficients k = eurotop_coefficients(c.equation);
    EXPECT_EQ(std::string(eurotop_equation_name(c.equation)), c.eq_no);
    EXPECT_NEAR(k.a.mean, cell_number(row, "a_mean [-]").value(), kCoefficientTol);
    EXPECT_NEAR(k.a.sigma, cell_number(row, "sigma_a [-]").value(), kCoefficientTol);
    EXPECT_NEAR(k.b.mean, cell_number(row, "b_mean [-]").value_or(0.0), kCoefficientTol);
    EXPECT_NEAR(k.b.sigma, cell_number(row, "sigma_b [-]").value_or(0.0), kCoefficientTol);
    EXPECT_NEAR(k.c, cell_number(row, "exponent_c [-]").value_or(1.0), kCoefficientTol);
    // The upper bound uses the CSV's design coefficients: a + σa and b − σb.
    EXPECT_NEAR(k.a.mean + k.a.sigma, cell_number(row, "a_design_mean_plus_1sigma [-] (computed)").value(),
                kDesignTol);
    if (auto b_design = cell_number(row, "b_design_mean_minus_1sigma [-] (computed)")) {
      EXPECT_NEAR(k.b.mean - k.b.sigma, *b_design, kDesignTol);
    }
  }
}

// The CSV's formula column, written out here from the CSV's numbers with a and b given.
double csv_formula(const std::string& eq, double a, double b, double c, const EurotopConditions& k) {
  const double r = k.crest_freeboard / k.hm0;
  const double l = k.g * k.tm10 * k.tm10 / (2.0 * M_PI);
  if (eq == "5.10") {
    const double tan_a = 1.0 / k.cot_alpha;
    const double xi = tan_a / std::sqrt(k.hm0 / l);
    return a / std::sqrt(tan_a) * xi * std::exp(-std::pow(b * r / xi, c));
  }
  if (eq == "5.11" || eq == "7.1") return a * std::exp(-std::pow(b * r, c));
  if (eq == "7.5") return a * std::exp(-b * r);
  const double s = k.hm0 / l;
  if (eq == "7.7") return a * std::sqrt(k.hm0 / (k.toe_depth * s)) * std::exp(-b * r);
  return a * std::sqrt(k.hm0 / (k.toe_depth * s)) * std::pow(r, -3.0);  // 7.8
}

TEST(EurotopOvertopping, EachEquationIsTheCsvFormulaWithItsBand) {
  const std::vector<CsvRow> rows = test::read_reference_csv("eurotop2018_mean_overtopping_formulas.csv");
  // A lab-scale 1:3 slope and wall: Hm0 = 0.1 m, T = 1.6 s, h = 0.3 m, Rc from 0.05 to 0.2 m.
  for (const Case& c : kCases)
    for (double rc : {0.05, 0.1, 0.15, 0.2}) {
      SCOPED_TRACE(std::string(c.eq_no) + " Rc = " + std::to_string(rc));
      const CsvRow& row = row_for(rows, c.eq_no);
      EurotopConditions k;
      k.hm0 = 0.1;
      k.tm10 = 1.6;
      k.toe_depth = 0.3;
      k.crest_freeboard = rc;
      k.cot_alpha = c.equation == EurotopEquation::Slope510 ? 3.0 : 0.0;
      const double a = cell_number(row, "a_mean [-]").value(), sa = cell_number(row, "sigma_a [-]").value();
      const double b = cell_number(row, "b_mean [-]").value_or(0.0), sb = cell_number(row, "sigma_b [-]").value_or(0.0);
      const double e = cell_number(row, "exponent_c [-]").value_or(1.0);
      const EurotopPrediction p = eurotop_equation(c.equation, k);
      const double mean = csv_formula(c.eq_no, a, b, e, k);
      EXPECT_NEAR(p.dimensionless, mean, kRelTol * mean);
      EXPECT_NEAR(p.dimensionless_upper, csv_formula(c.eq_no, a + sa, b - sb, e, k), kRelTol * mean);
      EXPECT_NEAR(p.dimensionless_lower, csv_formula(c.eq_no, a - sa, b + sb, e, k), kRelTol * mean);
      EXPECT_LT(p.dimensionless_lower, p.dimensionless);
      EXPECT_GT(p.dimensionless_upper, p.dimensionless);
      EXPECT_NEAR(p.q, mean * std::sqrt(k.g * 1e-3), kRelTol * p.q);  // sqrt(g Hm0³), Hm0 = 0.1
    }
}

TEST(EurotopOvertopping, HandValues) {
  // At Rc = 0 eqs 7.1 and 5.11 give their a; at Rc/Hm0 = 1 eq 7.1 gives 0.047 exp(−2.35^1.3)
  // = 0.047 · 0.047997 = 2.2559e-3 (by hand: ln 2.35 = 0.854415, 2.35^1.3 = 3.03662; a first
  // hand product, 2.2555e-3, was mis-multiplied and is corrected here, the tolerance unchanged).
  EurotopConditions k;
  k.hm0 = 1.0;
  k.tm10 = 8.0;
  k.toe_depth = 10.0;
  EXPECT_DOUBLE_EQ(eurotop_equation(EurotopEquation::Vertical71, k).dimensionless, 0.047);
  EXPECT_DOUBLE_EQ(eurotop_equation(EurotopEquation::Slope511, k).dimensionless, 0.09);
  k.crest_freeboard = 1.0;
  EXPECT_NEAR(eurotop_equation(EurotopEquation::Vertical71, k).dimensionless, 2.2559e-3, 1e-7);
}

TEST(EurotopOvertopping, SmoothSlopeTakesTheSmallerOfTheTwo) {
  EurotopConditions k;
  k.hm0 = 0.1;
  k.toe_depth = 0.3;
  k.crest_freeboard = 0.1;
  k.cot_alpha = 3.0;
  k.tm10 = 1.0;  // ξ = 1.32: breaking, 5.10 (4.1e-3) is below 5.11 (1.7e-2)
  EXPECT_EQ(eurotop_smooth_slope(k).equation, "5.10");
  k.cot_alpha = 1.5;
  k.tm10 = 4.0;  // ξ = 10.5: surging, 5.10 (0.25) is capped by 5.11
  const EurotopPrediction p = eurotop_smooth_slope(k);
  EXPECT_EQ(p.equation, "5.11");
  EXPECT_DOUBLE_EQ(p.dimensionless, eurotop_equation(EurotopEquation::Slope511, k).dimensionless);
  EXPECT_LE(p.dimensionless_upper, eurotop_equation(EurotopEquation::Slope510, k).dimensionless_upper);
  EXPECT_EQ(eurotop_mean_overtopping(k).equation, "5.11");
}

TEST(EurotopOvertopping, VerticalWallRegimes) {
  EurotopConditions k;
  k.hm0 = 0.05;
  k.tm10 = 1.2;
  k.crest_freeboard = 0.05;
  k.toe_depth = 0.3;  // h/Hm0 = 6 > 4
  EXPECT_EQ(eurotop_vertical_wall(k).equation, "7.1");
  k.toe_depth = 0.15;  // h/Hm0 = 3; h²/(Hm0 L) = 0.0225/(0.05·2.25) = 0.2 < 0.23: impulsive
  EXPECT_EQ(eurotop_vertical_wall(k).equation, "7.7");
  k.crest_freeboard = 0.1;  // Rc/Hm0 = 2 >= 1.35
  EXPECT_EQ(eurotop_vertical_wall(k).equation, "7.8");
  k.tm10 = 1.0;  // L = 1.56 m: h²/(Hm0 L) = 0.288 >= 0.23
  EXPECT_EQ(eurotop_mean_overtopping(k).equation, "7.5");
}

TEST(EurotopOvertopping, CrestBelowStillWaterIsEvaluatedAtZeroAndSaysSo) {
  EurotopConditions k;
  k.hm0 = 0.1;
  k.tm10 = 1.5;
  k.toe_depth = 1.0;
  k.crest_freeboard = -0.02;
  const EurotopPrediction p = eurotop_vertical_wall(k);
  EXPECT_DOUBLE_EQ(p.dimensionless, 0.047);
  EXPECT_NE(p.note.find("outside"), std::string::npos);
}

}  // namespace
}  // namespace overtop::coastal
