#pragma once
// A camera that follows a moving front along the flume (`output.view: {"follow": …}`): a window
// of fixed width whose centre eases towards the front, so the picture does not jump with every
// bin the front advances, yet never lets the front leave the frame; clamped to the domain.
// Its state is the last frame's centre, so it is deterministic for a given sequence of frame
// times and front positions.
#include <optional>

#include "render/render_spec.h"

namespace overtop::render {

class FollowCamera {
 public:
  explicit FollowCamera(FollowFront spec) : spec_(spec) {}
  /// A new width, lead or smoothing from the next update on; the centre is kept.
  void set_spec(const FollowFront& spec) { spec_ = spec; }

  /// The region in view at `time` (s) with the front at `front_x` (m, absolute), inside
  /// `bounds` (the whole scene: domain and walls). Starts over (on the front, no easing) on the
  /// first call and whenever time goes back (a restart).
  Region update(double time, float front_x, const Region& bounds);
  /// Where the window's centre is now (m); nullopt before the first update.
  std::optional<double> centre() const { return centre_; }

 private:
  FollowFront spec_;
  std::optional<double> centre_;
  double time_ = 0.0;
};

}  // namespace overtop::render
