#pragma once
// Tick positions and labels for the colour bar and chart axes: "nice" steps (1, 2, 5 × 10ⁿ)
// on linear axes, whole decades on log axes.
#include <string>
#include <vector>

namespace overtop::render {

struct Tick {
  double value = 0.0;  ///< in data units (not log10)
  std::string label;   ///< empty for minor ticks
};

/// About `target` ticks at multiples of a nice step inside [lo, hi].
std::vector<Tick> linear_ticks(double lo, double hi, int target);
/// Ticks at 1…9 × 10ⁿ inside [lo, hi] (lo > 0): decades labelled 10ⁿ, or, when the range spans
/// under two decades, 1, 2 and 5 × 10ⁿ labelled as plain numbers; the rest unlabelled.
std::vector<Tick> log_ticks(double lo, double hi);
/// "10⁻⁶"-style label.
std::string decade_label(int exponent);
/// Label of `value` on an axis whose step is `step`: as many decimals as the step needs,
/// exponent form for very large or small magnitudes; "−" (U+2212) for negatives.
std::string tick_label(double value, double step);

}  // namespace overtop::render
