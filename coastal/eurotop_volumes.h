#pragma once
// EurOtop (2018) individual overtopping volumes for smooth slopes: the 2 % run-up (eqs 5.1/5.2,
// mean-value coefficients), the probability of overtopping per wave from a Rayleigh run-up
// distribution, and the two-parameter Weibull distribution of the volumes with the manual's shape
// factor for smooth slopes, b = 0.73 + 55 (q/(g Hm0 T_m-1,0))^0.8, and scale
// a = q T_m / (P_ov Γ(1 + 1/b)) (so that N_ow · E[V] = q · N_w · T_m). The report draws the measured
// volumes beside it. The manual itself was not read here: these expressions are the ones three
// independent public implementations of EurOtop 2018 agree on (see tests/coastal/eurotop_volumes_test.cpp).
#include <string>

#include "coastal/eurotop.h"

namespace overtop::coastal {

/// Ru2% (m) on a smooth slope, mean-value approach: Ru2%/Hm0 = 1.65 γb γf γβ ξ_m-1,0 with a
/// maximum 1.0 γf γβ (4 − 1.5/sqrt(γb ξ_m-1,0)) (EurOtop 2018 eqs 5.1, 5.2). 0 for a vertical wall.
double eurotop_runup_2percent(const EurotopConditions& c);

/// A Weibull distribution of individual volumes, P(V_i > V) = exp(−(V/a)^b).
struct OvertoppingVolumeDistribution {
  bool ok = false;
  double probability = 0.0;  ///< P_ov = N_ow/N_w
  double a = 0.0;            ///< scale, m³/m
  double b = 0.0;            ///< shape
  double mean_volume = 0.0;  ///< a Γ(1 + 1/b) = q T_m / P_ov, m³/m
  std::string note;
  double exceedance(double volume) const;  ///< P(V_i > volume) among the overtopping waves
  /// Expected largest of n_ow volumes, a (ln N_ow)^(1/b) (EurOtop 2018); 0 for n_ow < 1.
  double max_volume(double n_ow) const;
};

/// The Weibull of a discharge q (m³/s per m) over waves of mean period T_m (s), with probability
/// P_ov and shape b: a = q T_m / (P_ov Γ(1 + 1/b)). Not ok for q, T_m, P_ov or b not > 0.
OvertoppingVolumeDistribution weibull_volumes(double q, double mean_period, double probability, double b);

/// EurOtop's prediction for the conditions: P_ov = exp(−(sqrt(−ln 0.02) Rc/Ru2%)²), b for smooth
/// slopes, at the discharge q (the caller passes EurOtop's mean q or the measured one). Vertical
/// walls: not ok (the manual's wall distributions are not implemented here), with a note.
OvertoppingVolumeDistribution eurotop_volume_distribution(const EurotopConditions& c, double q, double mean_period);

}  // namespace overtop::coastal
