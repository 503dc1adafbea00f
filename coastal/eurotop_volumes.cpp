#include "coastal/eurotop_volumes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace overtop::coastal {

double eurotop_runup_2percent(const EurotopConditions& c) {
  if (!(c.cot_alpha > 0.0) || !(c.hm0 > 0.0) || !(c.tm10 > 0.0)) return 0.0;
  const double xi = eurotop_breaker_parameter(c);
  const double breaking = 1.65 * c.gamma_b * c.gamma_f * c.gamma_beta * xi;
  const double maximum = 1.0 * c.gamma_f * c.gamma_beta * (4.0 - 1.5 / std::sqrt(c.gamma_b * xi));
  return std::min(breaking, maximum) * c.hm0;
}

double OvertoppingVolumeDistribution::exceedance(double volume) const {
  if (!ok) return 0.0;
  if (volume <= 0.0) return 1.0;
  return std::exp(-std::pow(volume / a, b));
}

double OvertoppingVolumeDistribution::max_volume(double n_ow) const {
  if (!ok || n_ow < 1.0) return 0.0;
  return a * std::pow(std::log(n_ow), 1.0 / b);
}

OvertoppingVolumeDistribution weibull_volumes(double q, double mean_period, double probability, double b) {
  OvertoppingVolumeDistribution d;
  if (!(q > 0.0) || !(mean_period > 0.0) || !(probability > 0.0) || !(b > 0.0)) {
    d.note = "no distribution: q, T_m, P_ov and b must be > 0";
    return d;
  }
  d.ok = true;
  d.probability = probability;
  d.b = b;
  d.mean_volume = q * mean_period / probability;
  d.a = d.mean_volume / std::tgamma(1.0 + 1.0 / b);
  return d;
}

OvertoppingVolumeDistribution eurotop_volume_distribution(const EurotopConditions& c, double q, double mean_period) {
  if (!(c.cot_alpha > 0.0)) {
    OvertoppingVolumeDistribution d;
    d.note = "vertical wall: EurOtop's volume distributions for walls are not implemented here";
    return d;
  }
  const double ru2 = eurotop_runup_2percent(c);
  if (!(ru2 > 0.0) || !(c.g > 0.0)) {
    OvertoppingVolumeDistribution d;
    d.note = "no run-up: Hm0 and T_m-1,0 must be > 0";
    return d;
  }
  // Rayleigh run-up through its 2 % value: P(Ru > Rc) = exp(−(sqrt(−ln 0.02) Rc/Ru2%)²).
  const double x = std::sqrt(-std::log(0.02)) * std::max(0.0, c.crest_freeboard) / ru2;
  const double p_ov = std::exp(-x * x);
  const double b = 0.73 + 55.0 * std::pow(std::max(0.0, q) / (c.g * c.hm0 * c.tm10), 0.8);
  OvertoppingVolumeDistribution d = weibull_volumes(q, mean_period, p_ov, b);
  char text[160];
  std::snprintf(text, sizeof text, "smooth slope: Ru2%% = %.3g m (eqs 5.1/5.2), P_ov from a Rayleigh run-up, "
                "b = 0.73 + 55 (q/(g Hm0 Tm-1,0))^0.8", ru2);
  d.note = text;
  return d;
}

}  // namespace overtop::coastal
