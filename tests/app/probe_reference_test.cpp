// A probe's `reference`: measured data read, scaled into the probe's units and drawn on its
// compare chart; a bad file, column or scale is refused at load time with the key that is wrong.
#include "app/preset/probe_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/compare/charts.h"
#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSource(OVERTOP_SOURCE_DIR);
const std::string kMartinMoyce = (kSource / "cases/data/dambreak_front_MM1952_n2-2_table_lethe.csv").string();

std::string dam_break_with(const std::string& reference) {
  return R"({"name": "db", "dr0": 0.01, "duration": 0.1,
    "domain": {"min": [0, 0], "max": [0.6, 0.4]},
    "walls": [{"points": [[0, 0.4], [0, 0], [0.6, 0], [0.6, 0.4]]}],
    "fluid": [{"box": {"min": [0, 0], "max": [0.15, 0.3]}}],
    "probes": [{"name": "front", "type": "surge_front", "position": [0, 0], "reference": )" +
         reference + "}]}";
}

TEST(ProbeReference, DamBreakPresetScalesMartinAndMoyceIntoSecondsAndMetres) {
  const LoadResult result = load_preset(kSource / "cases/dam_break.json", {});
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  ASSERT_EQ(result.preset->references.size(), 1u);
  const ProbeReference& r = result.preset->references[0];
  EXPECT_EQ(r.probe, "front");
  EXPECT_EQ(r.label, "Martin & Moyce (1952)");
  ASSERT_EQ(r.times.size(), 14u);  // the table's 14 rows
  // First row T = 0, Z/a = 1: the front at the column's width a = 0.146 m at t = 0.
  EXPECT_DOUBLE_EQ(r.times[0], 0.0);
  EXPECT_NEAR(r.values[0], 0.146, 1e-12);
  // Second row T = 0.41, Z/a = 1.11 → t = 0.41·sqrt(a/2g), x = 1.11·a.
  EXPECT_NEAR(r.times[1], 0.41 * std::sqrt(0.146 / (2 * 9.81)), 1e-4);
  EXPECT_NEAR(r.values[1], 1.11 * 0.146, 1e-12);
}

TEST(ProbeReference, MissingColumnNamesTheKeyAndListsTheFilesColumns) {
  const LoadResult result = load_preset_text(
      dam_break_with(R"({"file": ")" + kMartinMoyce + R"(", "time_column": "T_t_sqrt_2g_over_a [-]", "value_column": "Z [m]"})"),
      "x.json", {});
  ASSERT_FALSE(result.ok());
  const std::string text = format_problems(result.problems);
  EXPECT_NE(text.find("/probes/0/reference/value_column"), std::string::npos) << text;
  EXPECT_NE(text.find("\"Z_over_a [-]\""), std::string::npos) << text;
}

TEST(ProbeReference, MissingFileAndNonPositiveScaleAreProblems) {
  const LoadResult missing = load_preset_text(
      dam_break_with(R"({"file": "/no/such.csv", "time_column": "t", "value_column": "v"})"), "x.json", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(format_problems(missing.problems).find("/probes/0/reference/file"), std::string::npos);
  const LoadResult scale = load_preset_text(
      dam_break_with(R"({"file": ")" + kMartinMoyce +
                     R"(", "time_column": "T_t_sqrt_2g_over_a [-]", "value_column": "Z_over_a [-]", "time_scale": -1})"),
      "x.json", {});
  ASSERT_FALSE(scale.ok());
  EXPECT_NE(format_problems(scale.problems).find("/probes/0/reference/time_scale"), std::string::npos);
}

TEST(ProbeReference, ProbeChartDrawsTheReferenceAsMarkersBesideTheRuns) {
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "probe_reference" / "run";
  fs::create_directories(dir / "probes");
  // The noise charts read diagnostics.csv: the header `overtop run` writes, two rows.
  std::ofstream(dir / "diagnostics.csv")
      << "t [s],dt [s],kinetic_energy [J/m],fluid_volume [m^2],max_speed [m/s],particles [-],removed [-],"
         "surface_velocity_rms [m/s],surface_pressure_rms [-],surface_particles [-],detached [-],"
         "surface_level_rms [m],ppe_iterations [-],ppe_residual [-],ppe_solve_time [s]\n"
         "0,1e-4,0,0.04,0,100,0,0,0,10,0,0,0,0,0\n0.1,1e-4,1,0.04,1,100,0,1,1,10,0,1,0,0,0\n";
  std::ofstream(dir / "probes" / "front.csv") << "t [s],front_x [m],column_height [m]\n0,0.146,0.292\n0.1,0.2,0.25\n";
  CompareChartsSpec spec;
  spec.case_name = "db";
  spec.probes = {"front"};
  ProbeReference r;
  r.probe = "front";
  r.label = "Martin & Moyce (1952)";
  r.times = {0.0, 0.05};
  r.values = {0.146, 0.16};
  spec.references = {r};
  const std::vector<ChartMember> members = {{"SV off", dir, {}, "", {}}};
  const std::vector<NamedChart> charts = compare_charts(spec, members);
  const auto it = std::find_if(charts.begin(), charts.end(),
                               [](const NamedChart& c) { return c.file == "charts/probe_front.png"; });
  ASSERT_NE(it, charts.end());
  ASSERT_EQ(it->spec.series.size(), 2u);
  EXPECT_EQ(it->spec.series[1].label, "Martin & Moyce (1952)");
  EXPECT_EQ(it->spec.series[1].style, render::SeriesStyle::Markers);
  EXPECT_EQ(it->spec.series[1].xs, r.times);
}

// A run folder's resolved.json loads back as a preset, wherever it is: its data files are absolute.
TEST(ProbeReference, ResolvedJsonLoadsBackFromTheRunFolder) {
  const LoadResult first = load_preset(kSource / "cases/dam_break.json", {});
  ASSERT_TRUE(first.ok()) << format_problems(first.problems);
  const std::string file = first.preset->resolved["probes"][0]["reference"]["file"].get<std::string>();
  EXPECT_TRUE(fs::path(file).is_absolute()) << file;
  EXPECT_TRUE(fs::exists(file)) << file;
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "probe_reference_resolved";
  fs::create_directories(dir);
  std::ofstream(dir / "resolved.json") << first.preset->resolved.dump(2);
  const LoadResult again = load_preset(dir / "resolved.json", {});
  ASSERT_TRUE(again.ok()) << format_problems(again.problems);
  EXPECT_EQ(again.preset->references.at(0).times, first.preset->references.at(0).times);
}

}  // namespace
}  // namespace overtop::app
