// The compare charts as ChartSpecs, from hand-made member folders: what is drawn, with which
// axes and labels (the pixels are the render tests' business).
#include "app/compare/charts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

fs::path member_folder(const std::string& name, double noise) {
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "compare_charts" / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "probes");
  std::ofstream d(dir / "diagnostics.csv");
  d << "t [s],kinetic_energy [J/m],surface_velocity_rms [m/s],surface_pressure_rms [-],detached [-],"
       "surface_level_rms [m]\n";
  for (int k = 0; k <= 10; ++k)
    d << 0.1 * k << "," << 1e-4 * k << "," << noise * k << "," << 0.01 << "," << 0 << "," << 1e-4 << "\n";
  std::ofstream p(dir / "probes" / "gauge.csv");
  p << "t [s],eta [m],surface_y [m]\n0,0,0.3\n0.5,0.01,0.31\n1,0.02,0.32\n";
  return dir;
}

const NamedChart& find(const std::vector<NamedChart>& charts, const std::string& file) {
  for (const NamedChart& c : charts)
    if (c.file == file) return c;
  throw std::runtime_error("no chart " + file);
}

TEST(CompareCharts, TimeChartsHaveOneLabelledLinePerMemberAndTheWindow) {
  CompareChartsSpec spec;
  spec.case_name = "tank";
  spec.noise_window_start = 0.5;
  spec.probes = {"gauge"};
  const std::vector<ChartMember> members = {{"off", member_folder("off", 2e-3), std::nullopt, "", {}},
                                            {"on", member_folder("on", 1e-3), std::nullopt, "", {}}};
  const std::vector<NamedChart> charts = compare_charts(spec, members);
  EXPECT_EQ(charts.size(), noise_metrics().size() + 1);  // no sweep: no trade-off charts
  for (const NamedChart& c : charts) {
    EXPECT_FALSE(c.spec.title.empty()) << c.file;
    EXPECT_EQ(c.spec.x_label, "t [s]") << c.file;
    EXPECT_NE(c.spec.y_label.find('['), std::string::npos) << c.file;  // units in brackets
    ASSERT_EQ(c.spec.series.size(), 2u) << c.file;
    EXPECT_EQ(c.spec.series[0].label, "off");
    EXPECT_EQ(c.spec.series[1].xs.size(), c.spec.series[1].ys.size());
    ASSERT_TRUE(c.spec.y_range.has_value()) << c.file;  // room left for the legend
  }
  const NamedChart& v = find(charts, "charts/noise_surface_velocity.png");
  EXPECT_EQ(v.spec.series[1].ys.back(), 1e-2);
  ASSERT_TRUE(v.spec.band.has_value());
  EXPECT_EQ(v.spec.band->xs.front(), 0.5);
  EXPECT_TRUE(v.spec.log_y);
  // The legend's box sits above the data: the top of the range clears the largest value.
  EXPECT_GT(v.spec.y_range->at(1), 2e-2 * 1.2);
  const NamedChart& g = find(charts, "charts/probe_gauge.png");
  EXPECT_EQ(g.spec.y_label, "eta [m]");
  EXPECT_EQ(g.spec.series[0].ys, (std::vector<double>{0, 0.01, 0.02}));
}

TEST(CompareCharts, NuSweepDrawsMetricsAgainstNuOnALogAxisWithOffAsALevel) {
  CompareChartsSpec spec;
  spec.case_name = "tank";
  spec.sweep = true;
  spec.swept_nu_s = true;
  spec.swept_key = "surface_viscosity.nu";
  const nlohmann::json m0 = {{"surface_velocity_rms_mean", 3e-3}}, m1 = {{"surface_velocity_rms_mean", 2e-3}},
                       m2 = {{"surface_velocity_rms_mean", 1e-3}};
  const std::vector<ChartMember> members = {{"off", member_folder("n0", 3e-3), 0.0, "0", m0},
                                            {"a", member_folder("n2", 1e-3), 2e-3, "0.002", m2},
                                            {"b", member_folder("n1", 2e-3), 5e-4, "0.0005", m1}};
  const std::vector<NamedChart> charts = compare_charts(spec, members);
  const NamedChart& t = find(charts, "charts/tradeoff_surface_velocity_rms.png");
  EXPECT_TRUE(t.spec.log_x);
  EXPECT_EQ(t.spec.x_label, "ν_S [m²/s]");
  ASSERT_EQ(t.spec.series.size(), 2u);
  EXPECT_EQ(t.spec.series[0].xs, (std::vector<double>{5e-4, 2e-3}));  // sorted by ν_S
  EXPECT_EQ(t.spec.series[0].ys, (std::vector<double>{2e-3, 1e-3}));
  EXPECT_EQ(t.spec.series[1].label, "surface viscosity off (ν_S = 0)");
  EXPECT_EQ(t.spec.series[1].ys, (std::vector<double>{3e-3, 3e-3}));
  for (const char* f : {"charts/tradeoff_surface_pressure_rms.png", "charts/tradeoff_detached.png",
                        "charts/tradeoff_surface_level_rms.png", "charts/tradeoff_kinetic_energy.png"})
    EXPECT_NO_THROW(find(charts, f)) << f;
}

TEST(CompareCharts, MissingCsvNamesTheFile) {
  CompareChartsSpec spec;
  const std::vector<ChartMember> members = {{"x", fs::path(OVERTOP_TEST_OUTPUT_DIR) / "no_such_folder", {}, "", {}}};
  try {
    compare_charts(spec, members);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder/diagnostics.csv"), std::string::npos) << e.what();
  }
}

// A member that blew up writes nan/inf into its CSVs (CsvWriter's %.9g): its charts draw the
// finite part instead of failing the whole chart set ("charts failed"), for several such rows.
TEST(CompareCharts, AMemberThatBlewUpIsChartedWhereFinite) {
  for (const char* bad : {"nan", "-nan", "inf", "-inf"}) {
    const fs::path blown = member_folder(std::string("blown_") + bad, 1e-3);
    {
      std::ofstream d(blown / "diagnostics.csv", std::ios::app);
      d << "1.1," << bad << "," << bad << ",0.01,0," << bad << "\n";
      std::ofstream p(blown / "probes" / "gauge.csv", std::ios::app);
      p << "1.5," << bad << "," << bad << "\n";
    }
    CompareChartsSpec spec;
    spec.case_name = "tank";
    spec.noise_window_start = 0.5;
    spec.probes = {"gauge"};
    const std::vector<ChartMember> members = {{"ok", member_folder("ok", 2e-3), std::nullopt, "", {}},
                                              {"blown", blown, std::nullopt, "", {}}};
    std::vector<NamedChart> charts;
    ASSERT_NO_THROW(charts = compare_charts(spec, members)) << bad;
    const NamedChart& v = find(charts, "charts/noise_surface_velocity.png");
    ASSERT_EQ(v.spec.series.size(), 2u);
    EXPECT_EQ(v.spec.series[1].ys.size(), 12u);  // the non-finite row is kept as a gap
    ASSERT_TRUE(v.spec.y_range.has_value());
    EXPECT_TRUE(std::isfinite(v.spec.y_range->at(0)) && std::isfinite(v.spec.y_range->at(1))) << bad;
  }
}

}  // namespace
}  // namespace overtop::app
