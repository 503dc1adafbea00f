#include "render/axis_ticks.h"

#include <cmath>

#include <fmt/format.h>

namespace overtop::render {

namespace {

const char* kSuperscriptDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

// Typographic minus instead of the hyphen a number's text has.
std::string with_minus_sign(std::string s) {
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  for (std::size_t at = s.find("e-"); at != std::string::npos; at = s.find("e-", at))
    s.replace(at + 1, 1, "\u2212");
  return s;
}

double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / decade;
  const double nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  return nice * decade;
}

}  // namespace

std::string decade_label(int exponent) {
  std::string s = "10";
  if (exponent < 0) s += "⁻";
  const std::string digits = std::to_string(std::abs(exponent));
  for (char c : digits) s += kSuperscriptDigits[c - '0'];
  return s;
}

std::string tick_label(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // −0 and round-off at zero
  const double magnitude = std::max(std::abs(value), step);
  if (magnitude >= 1e5 || step < 1e-4) return with_minus_sign(fmt::format("{:.3g}", value));
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return with_minus_sign(fmt::format("{:.{}f}", value, decimals));
}

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  std::vector<Tick> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  double step = nice_step(hi - lo, target);
  // An axis needs two labelled ticks to be read: a short one whose nice step fits once
  // ([-0.012, 0.019] at step 0.02 gives only "0.00") takes the next smaller nice step.
  for (int tries = 0; tries < 4; ++tries) {
    ticks.clear();
    const double eps = 1e-9 * step;
    for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
      const double v = k * step;
      ticks.push_back({v, tick_label(v, step)});
    }
    if (ticks.size() >= 2) break;
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double f = std::round(step / decade);  // 1, 2 or 5
    step = f == 5.0 ? 2.0 * decade : f == 2.0 ? decade : 0.5 * decade;
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi) {
  std::vector<Tick> ticks;
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return ticks;
  // Relative slack of float precision: ranges often arrive as float (ValueRange).
  const double eps = 1e-6;
  const int e0 = static_cast<int>(std::floor(std::log10(lo) + eps));
  const int e1 = static_cast<int>(std::ceil(std::log10(hi) - eps));
  const bool label_minor = std::log10(hi / lo) < 2.0;
  for (int e = e0; e <= e1; ++e) {
    const double decade = std::pow(10.0, e);
    for (int m = 1; m <= 9; ++m) {
      const double v = m * decade;
      if (v < lo * (1 - eps) || v > hi * (1 + eps)) continue;
      // Spanning two decades or more: 10ⁿ at decades only. Less: 1, 2, 5 × 10ⁿ written out
      // plainly ("0.02"), since "10⁻² 0.02 0.05 10⁻¹" would mix notations.
      std::string label;
      if (!label_minor && m == 1) {
        label = decade_label(e);
      } else if (label_minor && (m == 1 || m == 2 || m == 5)) {
        label = with_minus_sign(fmt::format("{:g}", v));
      }
      ticks.push_back({v, label});
    }
  }
  return ticks;
}

}  // namespace overtop::render
