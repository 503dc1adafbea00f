#include "coastal/eurotop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coastal/linear_wave_theory.h"

namespace overtop::coastal {
namespace {

double coefficient(const EurotopCoefficient& k, int sign) { return k.mean + sign * k.sigma; }

// The freeboard the formulas take: they are fitted for Rc >= 0 (EurOtop gives other equations
// for zero and negative freeboard), so a crest below still water is evaluated at Rc = 0 and the
// prediction says so.
double freeboard(const EurotopConditions& c) { return std::max(0.0, c.crest_freeboard); }

// q/sqrt(g Hm0³) of one equation; `sign` +1 gives the upper bound (a + σa, b − σb), −1 the lower.
double dimensionless_q(EurotopEquation e, const EurotopConditions& c, int sign) {
  const EurotopCoefficients k = eurotop_coefficients(e);
  const double a = coefficient(k.a, sign);
  const double b = coefficient(k.b, -sign);
  const double rc = freeboard(c);
  const double r = rc / c.hm0;  // relative freeboard Rc/Hm0
  switch (e) {
    case EurotopEquation::Slope510: {
      // EurOtop (2018) eq 5.10: a/sqrt(tan α) γb ξ exp(−(b Rc/(ξ Hm0 γb γf γβ γv))^c).
      const double tan_alpha = 1.0 / c.cot_alpha;
      const double xi = eurotop_breaker_parameter(c);
      return a / std::sqrt(tan_alpha) * c.gamma_b * xi *
             std::exp(-std::pow(b * r / (xi * c.gamma_b * c.gamma_f * c.gamma_beta * c.gamma_v), k.c));
    }
    case EurotopEquation::Slope511:
      // Eq 5.11: a exp(−(b Rc/(Hm0 γf γβ γ*))^c).
      return a * std::exp(-std::pow(b * r / (c.gamma_f * c.gamma_beta * c.gamma_star), k.c));
    case EurotopEquation::Vertical71:
      // Eq 7.1: a exp(−(b Rc/Hm0)^c), c = 1.3.
      return a * std::exp(-std::pow(b * r, k.c));
    case EurotopEquation::Vertical75:
      // Eq 7.5: a exp(−b Rc/Hm0).
      return a * std::exp(-b * r);
    case EurotopEquation::Vertical77:
    case EurotopEquation::Vertical78: {
      // Eqs 7.7 and 7.8, with s_m-1,0 = Hm0/L_m-1,0: a (Hm0/(h s))^0.5 times exp(−b Rc/Hm0)
      // (7.7) or (Rc/Hm0)^−3 (7.8).
      const double s = c.hm0 / deepwater_wavelength(c.tm10, c.g);
      const double impulse = std::sqrt(c.hm0 / (c.toe_depth * s));
      return e == EurotopEquation::Vertical77 ? a * impulse * std::exp(-b * r) : a * impulse * std::pow(r, -3.0);
    }
  }
  return 0.0;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace

const char* eurotop_equation_name(EurotopEquation e) {
  switch (e) {
    case EurotopEquation::Slope510: return "5.10";
    case EurotopEquation::Slope511: return "5.11";
    case EurotopEquation::Vertical71: return "7.1";
    case EurotopEquation::Vertical75: return "7.5";
    case EurotopEquation::Vertical77: return "7.7";
    case EurotopEquation::Vertical78: return "7.8";
  }
  return "";
}

EurotopCoefficients eurotop_coefficients(EurotopEquation e) {
  // EurOtop (2018) mean-value coefficients and their standard deviations, as the reference CSV
  // gives them (found in Sander-w/breakwater, which cites the manual's equation numbers).
  switch (e) {
    case EurotopEquation::Slope510: return {{0.023, 0.003}, {2.7, 0.2}, 1.3};
    case EurotopEquation::Slope511: return {{0.09, 0.0135}, {1.5, 0.15}, 1.3};
    case EurotopEquation::Vertical71: return {{0.047, 0.007}, {2.35, 0.23}, 1.3};
    case EurotopEquation::Vertical75: return {{0.05, 0.012}, {2.78, 0.17}, 1.0};
    case EurotopEquation::Vertical77: return {{0.011, 0.0045}, {2.2, 0.0}, 1.0};
    case EurotopEquation::Vertical78: return {{0.0014, 0.0006}, {0.0, 0.0}, 1.0};
  }
  return {};
}

double eurotop_breaker_parameter(const EurotopConditions& c) {
  if (!(c.cot_alpha > 0.0)) return 0.0;
  return (1.0 / c.cot_alpha) / std::sqrt(c.hm0 / deepwater_wavelength(c.tm10, c.g));
}

EurotopPrediction eurotop_equation(EurotopEquation e, const EurotopConditions& c) {
  EurotopPrediction p;
  p.equation = eurotop_equation_name(e);
  p.breaker_parameter = eurotop_breaker_parameter(c);
  if (!(c.hm0 > 0.0 && c.tm10 > 0.0 && c.g > 0.0)) {
    p.note = "no prediction: Hm0, T_m-1,0 and g must be > 0";
    return p;
  }
  p.dimensionless = dimensionless_q(e, c, 0);
  p.dimensionless_upper = dimensionless_q(e, c, +1);
  p.dimensionless_lower = dimensionless_q(e, c, -1);
  const double scale = std::sqrt(c.g * c.hm0 * c.hm0 * c.hm0);  // sqrt(g Hm0³), m²/s
  p.q = p.dimensionless * scale;
  p.q_upper = p.dimensionless_upper * scale;
  p.q_lower = p.dimensionless_lower * scale;
  if (c.crest_freeboard < 0.0) p.note = "crest below still water: evaluated at Rc = 0, outside the formula's range";
  return p;
}

EurotopPrediction eurotop_smooth_slope(const EurotopConditions& c) {
  const EurotopPrediction main = eurotop_equation(EurotopEquation::Slope510, c);
  const EurotopPrediction max = eurotop_equation(EurotopEquation::Slope511, c);
  // "The smaller of 5.10 and 5.11 applies"; each bound is the smaller of the two bounds too.
  EurotopPrediction p = main.dimensionless <= max.dimensionless ? main : max;
  p.dimensionless_lower = std::min(main.dimensionless_lower, max.dimensionless_lower);
  p.dimensionless_upper = std::min(main.dimensionless_upper, max.dimensionless_upper);
  p.q_lower = std::min(main.q_lower, max.q_lower);
  p.q_upper = std::min(main.q_upper, max.q_upper);
  const std::string why = "smooth slope 1:" + number(c.cot_alpha) + ", xi_m-1,0 = " + number(p.breaker_parameter) +
                          ": the smaller of eqs 5.10 and 5.11 is " + p.equation;
  p.note = p.note.empty() ? why : why + "; " + p.note;
  return p;
}

EurotopPrediction eurotop_vertical_wall(const EurotopConditions& c) {
  EurotopEquation e = EurotopEquation::Vertical71;
  std::string why;
  const double h_over_hm0 = c.hm0 > 0.0 ? c.toe_depth / c.hm0 : 0.0;
  const double impulsiveness =
      c.hm0 > 0.0 && c.tm10 > 0.0 ? c.toe_depth * c.toe_depth / (c.hm0 * deepwater_wavelength(c.tm10, c.g)) : 0.0;
  if (h_over_hm0 > 4.0) {
    why = "vertical wall, h/Hm0 = " + number(h_over_hm0) + " > 4: no foreshore influence, eq 7.1";
  } else if (impulsiveness >= 0.23) {
    e = EurotopEquation::Vertical75;
    why = "vertical wall, h/Hm0 = " + number(h_over_hm0) + " <= 4 and h^2/(Hm0 L_m-1,0) = " + number(impulsiveness) +
          " >= 0.23: non-impulsive, eq 7.5";
  } else {
    const bool low = c.hm0 > 0.0 && c.crest_freeboard / c.hm0 < 1.35;
    e = low ? EurotopEquation::Vertical77 : EurotopEquation::Vertical78;
    why = "vertical wall, h^2/(Hm0 L_m-1,0) = " + number(impulsiveness) + " < 0.23: impulsive, eq " +
          eurotop_equation_name(e);
  }
  EurotopPrediction p = eurotop_equation(e, c);
  p.note = p.note.empty() ? why : why + "; " + p.note;
  return p;
}

EurotopPrediction eurotop_mean_overtopping(const EurotopConditions& c) {
  return c.cot_alpha > 0.0 ? eurotop_smooth_slope(c) : eurotop_vertical_wall(c);
}

}  // namespace overtop::coastal
