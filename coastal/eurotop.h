#pragma once
// EurOtop (2018) mean overtopping discharge q (m³/s per m) for smooth slopes (eqs 5.10/5.11)
// and plain vertical walls (eqs 7.1, 7.5, 7.7, 7.8), with the band the scatter of the fitted
// coefficients gives. Empirical formulas for the report beside a run's measured q; nothing here
// runs a simulation. Coefficients: tests/data/eurotop2018_mean_overtopping_formulas.csv.
//
// The formulas are fitted to irregular waves (spectral Hm0 and T_m-1,0 at the toe). For the
// regular waves of this program's presets the convention is Hm0 = H (the regular wave height)
// and T_m-1,0 = T (its period): the choice the reference README suggests for an order-of-magnitude
// check. The energy-equivalent alternative, Hm0 = 4 sqrt(m0) = sqrt(2) H for a sine wave, gives a
// larger q; overtopping_report states which was used.
#include <string>

namespace overtop::coastal {

/// A fitted coefficient: its mean and its standard deviation (EurOtop's "mean value approach").
struct EurotopCoefficient {
  double mean = 0.0;
  double sigma = 0.0;
};

enum class EurotopEquation {
  Slope510,    ///< smooth slope, main formula (breaking waves)
  Slope511,    ///< smooth slope, maximum (non-breaking, surging)
  Vertical71,  ///< vertical wall, no foreshore influence
  Vertical75,  ///< vertical wall with foreshore, non-impulsive
  Vertical77,  ///< vertical wall with foreshore, impulsive, Rc/Hm0 < 1.35
  Vertical78,  ///< vertical wall with foreshore, impulsive, Rc/Hm0 >= 1.35
};

/// The equation's number as EurOtop prints it: "5.10", "7.1", ...
const char* eurotop_equation_name(EurotopEquation e);

/// q/sqrt(g Hm0³) = a·… exp(−(b Rc/Hm0 …)^c): the coefficients of one equation as the
/// reference CSV gives them (a 0 sigma where the CSV has none; b unused by 7.8).
struct EurotopCoefficients {
  EurotopCoefficient a, b;
  double c = 1.0;
};
EurotopCoefficients eurotop_coefficients(EurotopEquation e);

/// The conditions at the toe of the structure. All lengths in m, periods in s.
struct EurotopConditions {
  double hm0 = 0.0;              ///< spectral wave height at the toe (regular waves: H)
  double tm10 = 0.0;             ///< spectral period T_m-1,0 (regular waves: T)
  double crest_freeboard = 0.0;  ///< Rc, crest height above still water
  double toe_depth = 0.0;        ///< h, still-water depth at the toe
  double cot_alpha = 0.0;        ///< seaward slope cot α; 0 for a vertical wall
  double g = 9.81;               ///< m/s²
  // Influence factors, 1 for a smooth, impermeable, normally attacked structure with no berm
  // or wall on top (the only structures this program builds).
  double gamma_b = 1.0, gamma_f = 1.0, gamma_beta = 1.0, gamma_v = 1.0, gamma_star = 1.0;
};

/// A prediction: the mean, and the ±1σ band from the coefficients' scatter. The band is taken
/// as the reference CSV's design columns are, with a and b moved together the way that raises
/// (upper: a + σa, b − σb) or lowers (lower: a − σa, b + σb) q, so it brackets every
/// combination within one σ of each coefficient.
struct EurotopPrediction {
  std::string equation;            ///< "5.10", "5.11", "7.1", "7.5", "7.7", "7.8"
  double dimensionless = 0.0;      ///< q/sqrt(g Hm0³), mean coefficients
  double dimensionless_lower = 0.0, dimensionless_upper = 0.0;
  double q = 0.0;                  ///< m³/s per m
  double q_lower = 0.0, q_upper = 0.0;
  double breaker_parameter = 0.0;  ///< ξ_m-1,0 (slopes; 0 for walls)
  std::string note;                ///< why this equation, and anything outside its range
};

/// Breaker parameter ξ_m-1,0 = tan α / sqrt(Hm0 / L_m-1,0).
double eurotop_breaker_parameter(const EurotopConditions& c);

/// One equation evaluated as written, whatever the conditions.
EurotopPrediction eurotop_equation(EurotopEquation e, const EurotopConditions& c);
/// Smooth slope: the smaller of 5.10 and 5.11 (band: the smaller of each bound).
EurotopPrediction eurotop_smooth_slope(const EurotopConditions& c);
/// Vertical wall: 7.1 when h/Hm0 > 4 (no foreshore influence, the breakwater package's
/// reading of the manual's decision chart), else 7.5 when h²/(Hm0 L_m-1,0) >= 0.23
/// (non-impulsive), else 7.7 or 7.8 (impulsive) by Rc/Hm0.
EurotopPrediction eurotop_vertical_wall(const EurotopConditions& c);
/// eurotop_vertical_wall when cot_alpha is 0, eurotop_smooth_slope otherwise.
EurotopPrediction eurotop_mean_overtopping(const EurotopConditions& c);

}  // namespace overtop::coastal
