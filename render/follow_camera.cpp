#include "render/follow_camera.h"

#include <algorithm>
#include <cmath>

namespace overtop::render {

Region FollowCamera::update(double time, float front_x, const Region& bounds) {
  const double width = std::max(1e-6, static_cast<double>(spec_.width));
  const double lo = bounds.min[0], hi = bounds.max[0];
  const double span = hi - lo;
  // Where the centre wants to be: `lead` of the width behind the front, so that the water
  // behind it (where it came from) fills most of the frame and some dry bed shows ahead.
  const double target = static_cast<double>(front_x) - spec_.direction * spec_.lead * width;
  if (!centre_ || time < time_) {
    centre_ = target;
  } else {
    // Exponential easing over the simulated time since the last frame: the same frames give
    // the same camera, whatever the frame rate of the wall clock.
    const double dt = time - time_;
    const double tau = std::max(0.0, static_cast<double>(spec_.smoothing));
    const double a = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
    *centre_ += a * (target - *centre_);
  }
  time_ = time;
  // Never let the front leave the frame: keep it at least 5 % of the width inside.
  const double keep = 0.45 * width;
  *centre_ = std::clamp(*centre_, static_cast<double>(front_x) - keep, static_cast<double>(front_x) + keep);
  double x0 = *centre_ - 0.5 * width;
  if (width >= span) {
    x0 = lo;
  } else {
    x0 = std::clamp(x0, lo, hi - width);
  }
  const double x1 = std::min(hi, x0 + width);
  return Region{{static_cast<float>(x0), bounds.min[1]}, {static_cast<float>(x1), bounds.max[1]}};
}

}  // namespace overtop::render
