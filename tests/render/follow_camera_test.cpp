// The camera that follows a surge front: smooth (it eases, it does not jump with the front),
// deterministic (the same frames give the same regions), never loses the front, and stays in
// the domain.
#include "render/follow_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace overtop::render {
namespace {

const Region kFlume{{-0.1f, -0.1f}, {3.3f, 0.7f}};

FollowFront spec(float width, float smoothing) {
  FollowFront f;
  f.probe = "front";
  f.width = width;
  f.lead = 0.2f;
  f.smoothing = smoothing;
  return f;
}

TEST(FollowCamera, StartsOnTheFrontWithTheSceneHeight) {
  FollowCamera cam(spec(1.0f, 0.2f));
  const Region r = cam.update(0.0, 1.0f, kFlume);
  // The front sits 0.2 of the width right of the centre: the window is [0.3, 1.3].
  EXPECT_NEAR(r.min[0], 0.3f, 1e-6);
  EXPECT_NEAR(r.max[0], 1.3f, 1e-6);
  EXPECT_EQ(r.min[1], kFlume.min[1]);
  EXPECT_EQ(r.max[1], kFlume.max[1]);
}

TEST(FollowCamera, EasesTowardsAJumpingFrontButKeepsItInView) {
  FollowCamera cam(spec(1.0f, 0.2f));
  cam.update(0.0, 1.0f, kFlume);
  // The front jumps 0.2 m in one 0.04 s frame: the centre moves 1 − e^(−0.2) of the way.
  const Region r = cam.update(0.04, 1.2f, kFlume);
  const double expected_centre = 0.8 + (1.0 - std::exp(-0.2)) * 0.2;
  EXPECT_NEAR(0.5 * (r.min[0] + r.max[0]), expected_centre, 1e-5);
  // A front far ahead of the eased centre is still kept 5 % of the width inside the frame.
  const Region far = cam.update(0.08, 2.0f, kFlume);
  EXPECT_LE(2.0f, far.max[0] - 0.05f + 1e-5f);
  EXPECT_GE(2.0f, far.min[0]);
}

TEST(FollowCamera, ClampedToTheDomainAndWholeWhenWider) {
  FollowCamera near_end(spec(1.0f, 0.0f));
  Region r = near_end.update(0.0, 3.25f, kFlume);
  EXPECT_NEAR(r.max[0], 3.3f, 1e-6);
  EXPECT_NEAR(r.min[0], 2.3f, 1e-6);
  r = near_end.update(0.1, -0.05f, kFlume);
  EXPECT_NEAR(r.min[0], -0.1f, 1e-6);
  FollowCamera wide(spec(5.0f, 0.2f));
  r = wide.update(0.0, 1.0f, kFlume);
  EXPECT_EQ(r.min[0], kFlume.min[0]);
  EXPECT_EQ(r.max[0], kFlume.max[0]);
}

TEST(FollowCamera, SameFramesSameRegionsAndARestartStartsOver) {
  const std::vector<std::pair<double, float>> frames{{0.0, 0.2f}, {0.04, 0.35f}, {0.08, 0.52f}, {0.12, 0.71f}};
  auto run = [&] {
    FollowCamera cam(spec(1.0f, 0.2f));
    std::vector<float> x;
    for (const auto& [t, front] : frames) x.push_back(cam.update(t, front, kFlume).min[0]);
    return x;
  };
  EXPECT_EQ(run(), run());
  FollowCamera cam(spec(1.0f, 0.2f));
  for (const auto& [t, front] : frames) cam.update(t, front, kFlume);
  const Region again = cam.update(0.0, 0.2f, kFlume);  // time went back: no easing from 0.71
  FollowCamera fresh(spec(1.0f, 0.2f));
  EXPECT_EQ(again.min[0], fresh.update(0.0, 0.2f, kFlume).min[0]);
}

}  // namespace
}  // namespace overtop::render
