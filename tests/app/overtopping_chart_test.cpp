// The crest-height sweep's overtopping chart as a ChartSpec, from hand-made summary blocks (no
// simulation): the members' points per surface-viscosity setting, EurOtop's line and ±1σ band.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/compare/charts.h"
#include "coastal/eurotop.h"

namespace overtop::app {
namespace {

nlohmann::json block(double rc_over_h, double dimensionless_q) {
  return {{"relative_freeboard", rc_over_h}, {"dimensionless_q", dimensionless_q}, {"wave_height_m", 0.1},
          {"wave_period_s", 1.5},           {"toe_depth_m", 0.3},                 {"structure_slope_cot", 3.0},
          {"gravity_m_per_s2", 9.81},       {"weggel", {{"dimensionless_q", 1e-3 / rc_over_h}}}};
}

ChartMember member(const std::string& label, double rc_over_h, double q, bool sv) {
  ChartMember m{label, "unused", rc_over_h * 0.1, "", nlohmann::json::object()};
  m.overtopping = block(rc_over_h, q);
  m.surface_viscosity = sv;
  return m;
}

const render::Series* find(const render::ChartSpec& c, const std::string& prefix) {
  for (const render::Series& s : c.series)
    if (s.label.rfind(prefix, 0) == 0) return &s;
  return nullptr;
}

TEST(OvertoppingChart, PointsPerSurfaceViscositySettingAndEurotopBand) {
  const std::vector<ChartMember> members = {member("0.5 off", 0.5, 2e-3, false), member("0.5 on", 0.5, 1.5e-3, true),
                                            member("1 off", 1.0, 4e-4, false),   member("1 on", 1.0, 3e-4, true),
                                            member("1.5 off", 1.5, 0.0, false)};
  const render::ChartSpec c = overtopping_freeboard_chart("sloping_seawall", members);
  EXPECT_TRUE(c.log_y);
  EXPECT_FALSE(c.log_x);
  EXPECT_EQ(c.x_label, "relative freeboard Rc/H [-]");
  EXPECT_EQ(c.y_label, "q / sqrt(g H³) [-]");
  const render::Series* off = find(c, "SPH, surface viscosity off");
  const render::Series* on = find(c, "SPH, surface viscosity on");
  ASSERT_TRUE(off && on);
  EXPECT_EQ(off->xs, (std::vector<double>{0.5, 1.0}));  // q = 0 cannot sit on the log axis
  EXPECT_EQ(off->ys, (std::vector<double>{2e-3, 4e-4}));
  EXPECT_EQ(on->ys, (std::vector<double>{1.5e-3, 3e-4}));
  EXPECT_EQ(off->style, render::SeriesStyle::Markers);
  EXPECT_NE(c.title.find("1 run(s) with q = 0 not shown"), std::string::npos);
  const render::Series* weggel = find(c, "SPM/Weggel");
  ASSERT_TRUE(weggel);
  EXPECT_EQ(weggel->xs, (std::vector<double>{0.5, 1.0, 1.5}));  // one per crest, not per member

  // The line is EurOtop's for the first member's conditions, over the swept range and a margin.
  const render::Series* line = find(c, "EurOtop (2018)");
  ASSERT_TRUE(line);
  ASSERT_TRUE(c.band.has_value());
  EXPECT_LE(line->xs.front(), 0.5);
  EXPECT_GE(line->xs.back(), 1.5);
  coastal::EurotopConditions k;
  k.hm0 = 0.1;
  k.tm10 = 1.5;
  k.toe_depth = 0.3;
  k.cot_alpha = 3.0;
  for (std::size_t i = 0; i < line->xs.size(); i += 20) {
    k.crest_freeboard = line->xs[i] * 0.1;
    const coastal::EurotopPrediction p = coastal::eurotop_smooth_slope(k);
    EXPECT_NEAR(line->ys[i], p.dimensionless, 1e-12 * p.dimensionless);
    EXPECT_EQ(c.band->xs[i], line->xs[i]);
    EXPECT_NEAR(c.band->lo[i], p.dimensionless_lower, 1e-12 * p.dimensionless);
    EXPECT_NEAR(c.band->hi[i], p.dimensionless_upper, 1e-12 * p.dimensionless);
    EXPECT_LT(c.band->lo[i], line->ys[i]);
    EXPECT_GT(c.band->hi[i], line->ys[i]);
  }
  EXPECT_NE(line->label.find("Hm0 = H"), std::string::npos);
  EXPECT_NE(line->label.find("empirical"), std::string::npos);
}

TEST(OvertoppingChart, OnlyACrestSweepDrawsIt) {
  CompareChartsSpec spec;
  spec.case_name = "x";
  // No members: no charts at all, whatever the key (the members' CSVs are not read here).
  spec.sweep = true;
  spec.swept_key = "structure.crest_height";
  EXPECT_TRUE(compare_charts(spec, {}).empty());
  const render::ChartSpec empty = overtopping_freeboard_chart("x", {});
  EXPECT_TRUE(empty.series.empty());
  EXPECT_FALSE(empty.band.has_value());
}

// A member folder with the CSVs the time charts read.
std::filesystem::path folder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(OVERTOP_TEST_OUTPUT_DIR) / "overtopping_chart" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream d(dir / "diagnostics.csv");
  d << "t [s],kinetic_energy [J/m],surface_velocity_rms [m/s],surface_pressure_rms [-],detached [-],"
       "surface_level_rms [m]\n0,1,0.01,0.01,0,0.001\n1,1,0.01,0.01,0,0.001\n";
  return dir;
}

TEST(OvertoppingChart, CrestSweepTradeoffsHaveOneLinePerSurfaceViscositySetting) {
  CompareChartsSpec spec;
  spec.case_name = "x";
  spec.sweep = true;
  spec.swept_key = "structure.crest_height";
  std::vector<ChartMember> members;
  for (double rc : {0.02, 0.01})
    for (bool sv : {false, true}) {
      ChartMember m = member("m", rc / 0.1, 1e-3, sv);
      m.folder = folder("rc" + std::to_string(rc) + (sv ? "on" : "off"));
      m.metrics = {{"surface_velocity_rms_mean", sv ? 0.01 : 0.03}};
      members.push_back(m);
    }
  const std::vector<NamedChart> charts = compare_charts(spec, members);
  bool found_overtopping = false, found_tradeoff = false;
  for (const NamedChart& c : charts) {
    found_overtopping = found_overtopping || c.file == "charts/overtopping_q_vs_freeboard.png";
    if (c.file != "charts/tradeoff_surface_velocity_rms.png") continue;
    found_tradeoff = true;
    ASSERT_EQ(c.spec.series.size(), 2u);
    EXPECT_EQ(c.spec.series[0].label, "surface viscosity off, time average");
    EXPECT_EQ(c.spec.series[0].xs, (std::vector<double>{0.01, 0.02}));  // sorted by crest height
    EXPECT_EQ(c.spec.series[0].ys, (std::vector<double>{0.03, 0.03}));
    EXPECT_EQ(c.spec.series[1].label, "surface viscosity on, time average");
    EXPECT_EQ(c.spec.series[1].ys, (std::vector<double>{0.01, 0.01}));
  }
  EXPECT_TRUE(found_overtopping);
  EXPECT_TRUE(found_tradeoff);
}

}  // namespace
}  // namespace overtop::app
