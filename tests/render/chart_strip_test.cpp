// The video's chart strip: charts under the scene, the time axis over the whole run, a cursor
// at the frame's time.
#include "render/chart_strip.h"

#include <gtest/gtest.h>

#include <cmath>

#include "golden_image.h"
#include "render/default_range.h"
#include "render/frame_renderer.h"
#include "test_snapshots.h"

namespace overtop::render {
namespace {

FrameRenderer& renderer() {
  static FrameRenderer r(320, 180);
  return r;
}

RenderSpec strip_spec() {
  PhysicalScales scales;
  scales.height = testing::kTestDepth;
  scales.dr0 = 0.02;
  RenderSpec spec;
  spec.width = 640;
  spec.height = 360;
  spec.field = solver::Field::Speed;
  spec.range = default_range(spec.field, scales);
  spec.style = DrawStyle::Fluid;
  return spec;
}

// Up to the snapshot's t = 0.25 s of a 1 s run: a gauge's oscillation and a growing volume.
ChartStrip strip() {
  ChartStrip s;
  s.t_end = 1.0;
  StripSeries eta{"g1: η [m]", {}, {}}, volume{"gate: V [m³/m]", {}, {}};
  for (int i = 0; i <= 25; ++i) {
    const double t = 0.01 * i;
    eta.t.push_back(t);
    eta.value.push_back(0.02 * std::sin(8.0 * t));
    volume.t.push_back(t);
    volume.value.push_back(1e-4 * t * t);
  }
  s.series = {eta, volume};
  return s;
}

const OverlayInfo kInfo{"dam break", "WCSPH", true, "", "", ""};

TEST(ChartStrip, UnderTheSceneMatchesGolden) {
  const ChartStrip s = strip();
  Frame frame;
  renderer().draw(testing::tank_snapshot(), strip_spec(), kInfo, frame, &s);
  EXPECT_TRUE(testing::matches_golden(frame, "chart_strip_fluid_640x360"));
}

TEST(ChartStrip, CursorMarksTheSnapshotTime) {
  // Without overlay the strip is the bottom quarter of the 348 px body (at least 90 px), and
  // each chart a half of its width. The cursor's vermilion appears in the strip and nowhere
  // in the scene above it.
  RenderSpec spec = strip_spec();
  spec.overlay = false;
  const ChartStrip s = strip();
  Frame frame;
  renderer().draw(testing::tank_snapshot(), spec, kInfo, frame, &s);
  auto vermilion_rows = [&](int y0, int y1) {
    int rows = 0;
    for (int y = y0; y < y1; ++y) {
      bool found = false;
      for (int x = 0; x < frame.width && !found; ++x) {
        const std::uint8_t* p = frame.row(y) + 4 * x;
        found = p[0] > 180 && p[0] - p[2] > 100 && p[1] + 40 < p[0];  // vermilion, anti-aliased
      }
      rows += found;
    }
    return rows;
  };
  const int strip_top = 6 + 348 - 90;
  EXPECT_GT(vermilion_rows(strip_top, 354), 30);
  EXPECT_EQ(vermilion_rows(0, strip_top - 6), 0);
}

TEST(ChartStrip, SmallFramesKeepTheSceneAndLeaveOutWhatDoesNotFit) {
  // 320×180 with seven probes and a strip: the header keeps to one row of probes ("+6 more")
  // and the strip is left out, so the domain's grey starts in the top third of the frame and
  // no chart cursor is drawn.
  solver::Snapshot s = testing::tank_snapshot();
  s.probes.clear();
  for (const char* name : {"g1", "g2", "g3", "toe", "face", "runup", "gate"}) s.probes.push_back({name, "eta", "m", 0.01});
  RenderSpec spec = strip_spec();
  spec.width = 320;
  spec.height = 180;
  const ChartStrip charts = strip();
  Frame frame;
  renderer().draw(s, spec, kInfo, frame, &charts);
  int first_grey = -1;
  for (int y = 0; y < frame.height && first_grey < 0; ++y)
    if (frame.row(y)[4 * 160] == 236) first_grey = y;
  EXPECT_GE(first_grey, 0);
  EXPECT_LT(first_grey, 60);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const std::uint8_t* p = frame.row(y) + 4 * x;
      ASSERT_FALSE(p[0] > 180 && p[0] - p[2] > 100 && p[1] + 40 < p[0]) << "cursor at " << x << ", " << y;
    }
}

}  // namespace
}  // namespace overtop::render
