#include "coastal/linear_wave_theory.h"

#include <cmath>
#include <numbers>

namespace overtop::coastal {

double wave_number(double omega, double depth, double g) {
  if (!(omega > 0.0 && depth > 0.0 && g > 0.0)) return 0.0;
  const double k_deep = omega * omega / g;
  // Eckart's explicit estimate, then Newton on F(k) = g k tanh(kd) − ω².
  double k = k_deep / std::sqrt(std::tanh(k_deep * depth));
  for (int it = 0; it < 50; ++it) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1.0 - th * th);
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return k;
}

double wavelength(double period, double depth, double g) {
  if (!(period > 0.0)) return 0.0;
  return 2.0 * std::numbers::pi / wave_number(2.0 * std::numbers::pi / period, depth, g);
}

double deepwater_wavelength(double period, double g) { return g * period * period / (2.0 * std::numbers::pi); }

double group_velocity(double omega, double depth, double g) {
  const double k = wave_number(omega, depth, g);
  if (!(k > 0.0)) return 0.0;
  const double kd2 = 2.0 * k * depth;
  return 0.5 * (1.0 + kd2 / std::sinh(kd2)) * omega / k;
}

}  // namespace overtop::coastal
