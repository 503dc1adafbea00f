#include "coastal/weggel.h"

#include <cmath>
#include <numbers>

#include "coastal/linear_wave_theory.h"

namespace overtop::coastal {
namespace {

constexpr double kPi = std::numbers::pi;

// Slope angle θ (rad) from cot θ; a vertical wall (cot θ = 0) is θ = π/2.
double slope_angle(double cot_theta) { return cot_theta > 0.0 ? std::atan(1.0 / cot_theta) : kPi / 2.0; }

// Surf similarity ξ = tan θ / sqrt(H/L0), L0 = g T²/(2π).
double surf_similarity(double height, double period, double cot_theta, double g) {
  return std::tan(slope_angle(cot_theta)) / std::sqrt(height / deepwater_wavelength(period, g));
}

}  // namespace

double weggel_deepwater_height(double height, double period, double depth, double g) {
  // Linear shoaling: Cg = n c, n = (1 + 2kd/sinh 2kd)/2; deep water Cg0 = c0/2 = g T/(4π).
  const double omega = 2.0 * kPi / period;
  const double cg = group_velocity(omega, depth, g);
  const double cg0 = g * period / (4.0 * kPi);
  return height / std::sqrt(cg0 / cg);
}

double ahrens_titus_runup(double height, double period, double toe_depth, double cot_theta, double g) {
  const double theta = slope_angle(cot_theta);
  const double xi = cot_theta > 0.0 ? surf_similarity(height, period, cot_theta, g) : INFINITY;
  // Ahrens & Titus (1985), ACES Technical Reference ch. 5 eqs 4–8.
  const double c_plunging = 1.002 * xi;
  const double length = wavelength(period, toe_depth, g);
  const double nonlinearity = (height / length) / std::pow(std::tanh(2.0 * kPi * toe_depth / length), 3.0);
  const double c_nonbreaking = 1.087 * std::sqrt(kPi / (2.0 * theta)) + 0.775 * nonlinearity;
  double c;
  if (xi <= 2.0) c = c_plunging;
  else if (xi >= 3.5) c = c_nonbreaking;
  else c = ((3.5 - xi) / 1.5) * c_plunging + ((xi - 2.0) / 1.5) * c_nonbreaking;
  return c * height;
}

double rough_slope_runup(double height, double period, double cot_theta, double a, double b, double g) {
  const double xi = surf_similarity(height, period, cot_theta, g);
  return height * a * xi / (1.0 + b * xi);  // Ahrens & McCartney (1975)
}

double weggel_alpha_from_slope(double cot_theta) { return 0.06 - 0.0143 * std::log(std::sin(slope_angle(cot_theta))); }

double weggel_regular(const WeggelInputs& in) {
  const double f = in.freeboard, r = in.runup;
  // Overtopping needs the run-up to pass the crest; a crest at or below still water is outside
  // the fit (0 <= F < R), and so is a non-positive Q*0 or α (ACES returns 0 for all of these).
  if (!(f >= 0.0 && r > f && in.q0_star > 0.0 && in.alpha > 0.0)) return 0.0;
  const double theta = slope_angle(in.cot_theta);
  const double wind = in.wind_speed_mph * in.wind_speed_mph / 1800.0;
  const double cw = 1.0 + wind * (f / r + 0.1) * std::sin(theta);  // ACES eqs 10–11
  const double h0 = in.deepwater_height;
  return cw * std::sqrt(in.g * in.q0_star * h0 * h0 * h0) * std::pow((r + f) / (r - f), -0.1085 / in.alpha);
}

double weggel_irregular(const WeggelInputs& in) {
  const int n = in.runup >= in.freeboard ? 200 : 1000;
  double sum = 0.0;
  WeggelInputs one = in;
  for (int i = 1; i < n; ++i) {
    const double p = static_cast<double>(i) / n;
    one.runup = std::sqrt(std::log(1.0 / p) / 2.0) * in.runup;
    sum += weggel_regular(one);
  }
  return sum / (n - 1);
}

}  // namespace overtop::coastal
