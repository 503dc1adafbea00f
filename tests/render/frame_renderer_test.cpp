// Golden images of whole frames and charts drawn through OSMesa from hand-made snapshots.
#include "render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "golden_image.h"
#include "render/colormap.h"
#include "render/default_range.h"
#include "render/png_writer.h"
#include "test_snapshots.h"

namespace overtop::render {
namespace {

using testing::matches_golden;
using testing::tank_snapshot;

PhysicalScales tank_scales() {
  PhysicalScales scales;
  scales.height = testing::kTestDepth;
  scales.dr0 = 0.02;
  scales.nu_s = 1e-3;
  return scales;
}

RenderSpec spec_for(solver::Field field, int width, int height) {
  RenderSpec spec;
  spec.width = width;
  spec.height = height;
  spec.field = field;
  spec.colormap = default_colormap(field);
  spec.range = default_range(field, tank_scales());
  return spec;
}

OverlayInfo tank_info(bool sv) {
  return {"dam break", "WCSPH", sv, "", "", ""};
}

// One renderer for the whole suite: one GL context per thread, and gtest runs on one thread.
FrameRenderer& renderer() {
  static FrameRenderer r(320, 180);
  return r;
}

TEST(FrameRenderer, PressureFrameMatchesGolden) {
  Frame frame;
  renderer().draw(tank_snapshot(), spec_for(solver::Field::Pressure, 320, 180), tank_info(true), frame);
  ASSERT_EQ(frame.width, 320);
  ASSERT_EQ(frame.height, 180);
  EXPECT_TRUE(matches_golden(frame, "pressure_320x180"));
}

TEST(FrameRenderer, OverlayLegibleAt640x360MatchesGolden) {
  Frame frame;
  renderer().draw(tank_snapshot(), spec_for(solver::Field::Pressure, 640, 360), tank_info(false), frame);
  EXPECT_TRUE(matches_golden(frame, "pressure_640x360"));
}

TEST(FrameRenderer, DivergingFieldWithoutOverlayMatchesGolden) {
  RenderSpec spec = spec_for(solver::Field::Vorticity, 320, 180);
  spec.overlay = false;
  Frame frame;
  renderer().draw(tank_snapshot(), spec, tank_info(true), frame);
  EXPECT_TRUE(matches_golden(frame, "vorticity_no_overlay_320x180"));
}

TEST(FrameRenderer, SideBySideMatchesGolden) {
  const solver::Snapshot off = tank_snapshot(1.0f), on = tank_snapshot(0.6f);
  Frame frame;
  renderer().draw_side_by_side({&off, &on}, spec_for(solver::Field::Speed, 320, 180),
                               {{"dam break", "WCSPH", false, "surface viscosity off", "", ""},
                                {"dam break", "WCSPH", true, "surface viscosity on", "", ""}},
                               frame);
  EXPECT_TRUE(matches_golden(frame, "side_by_side_speed_320x180"));
}

TEST(FrameRenderer, ParticlesAreDrawnAtTheirFieldColour) {
  // A pixel at the centre of a bottom-row particle has the colour of its pressure exactly:
  // no overlay blending, no filtering between the canvas and the frame.
  RenderSpec spec = spec_for(solver::Field::Pressure, 320, 180);
  spec.overlay = false;
  const solver::Snapshot s = tank_snapshot();
  Frame frame;
  renderer().draw(s, spec, tank_info(true), frame);
  // Without overlay the body is the frame less a margin of round(11 px font / 2) = 6 px:
  // 308×168 at (6, 6); the 1.72 m × 0.68 m domain fits at min(308/1.72, 168/0.68) px/m.
  const float scale = std::min(308.0f / 1.72f, 168.0f / 0.68f);
  const float ox = 6.0f + 0.5f * (308.0f - scale * 1.72f), oy = 6.0f + 0.5f * (168.0f + scale * 0.68f);
  const float x = ox + (s.x[20] + 0.06f) * scale, y = oy - (s.y[20] + 0.06f) * scale;
  const std::uint8_t* p = frame.row(static_cast<int>(y)) + 4 * static_cast<int>(x);
  const Rgba8 expected = colormap_lut(spec.colormap).at(range_position(s.field(solver::Field::Pressure)[20], spec.range));
  EXPECT_NEAR(p[0], expected.r, 2);
  EXPECT_NEAR(p[1], expected.g, 2);
  EXPECT_NEAR(p[2], expected.b, 2);
  EXPECT_EQ(p[3], 255);
}

TEST(FrameRenderer, RejectsMismatchedSnapshotArrays) {
  solver::Snapshot s = tank_snapshot();
  s.kind.pop_back();
  Frame frame;
  EXPECT_THROW(renderer().draw(s, spec_for(solver::Field::Pressure, 320, 180), tank_info(true), frame),
               std::runtime_error);
}

ChartSpec overtopping_chart() {
  ChartSpec chart;
  chart.title = "Overtopping volume";
  chart.x_label = "t [s]";
  chart.y_label = "V [m³/m]";
  Series off{"surface viscosity off", {}, {}, SeriesStyle::Line, std::nullopt};
  Series on{"surface viscosity on", {}, {}, SeriesStyle::LineMarkers, std::nullopt};
  Band measured{{}, {}, {}, "measured ± 10 %", std::nullopt};
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.25 * i;
    const double v = 0.02 * (t - std::sin(t)) ;
    off.xs.push_back(t);
    off.ys.push_back(v * 1.15);
    if (i % 4 == 0) {
      on.xs.push_back(t);
      on.ys.push_back(v * 1.02);
    }
    measured.xs.push_back(t);
    measured.lo.push_back(v * 0.9);
    measured.hi.push_back(v * 1.1);
  }
  chart.series = {off, on};
  chart.band = measured;
  return chart;
}

TEST(Chart, TimeSeriesMatchesGolden) {
  Frame frame;
  renderer().draw_chart(overtopping_chart(), 480, 300, frame);
  ASSERT_EQ(frame.width, 480);
  EXPECT_TRUE(matches_golden(frame, "chart_overtopping_480x300"));
}

TEST(Chart, LogAxesMatchGolden) {
  ChartSpec chart;
  chart.title = "Surface noise against resolution";
  chart.x_label = "H/dr0 [-]";
  chart.y_label = "RMS velocity deviation [m/s]";
  chart.log_x = true;
  chart.log_y = true;
  Series a{"WCSPH", {10, 20, 40, 80, 160}, {0.08, 0.05, 0.03, 0.018, 0.011}, SeriesStyle::LineMarkers, std::nullopt};
  Series b{"WCSPH + ν_S", {10, 20, 40, 80, 160}, {0.03, 0.016, 0.0085, 0.0043, 0.0022}, SeriesStyle::Markers,
           std::nullopt};
  Series slope{"slope −1", {10, 160}, {0.04, 0.0025}, SeriesStyle::Line, Rgba8{120, 120, 120, 255}};
  chart.series = {a, b, slope};
  Frame frame;
  renderer().draw_chart(chart, 480, 300, frame);
  EXPECT_TRUE(matches_golden(frame, "chart_log_480x300"));
}

TEST(FrameRenderer, FramesAfterChartsAreUnchanged) {
  // Charts switch the buffer size and add font sizes; a frame drawn afterwards must be the same.
  Frame before, after, chart;
  const RenderSpec spec = spec_for(solver::Field::Pressure, 320, 180);
  renderer().draw(tank_snapshot(), spec, tank_info(true), before);
  renderer().draw_chart(overtopping_chart(), 400, 250, chart);
  renderer().draw(tank_snapshot(), spec, tank_info(true), after);
  EXPECT_EQ(before.rgba, after.rgba);
}

}  // namespace
}  // namespace overtop::render
