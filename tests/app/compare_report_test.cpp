// report.json and report.md of a compare folder, from hand-made member summaries.
#include "app/compare/report.h"

#include <gtest/gtest.h>

namespace overtop::app {
namespace {

using nlohmann::json;

ReportMember member(const std::string& label, double velocity_noise, double detached, long steps) {
  ReportMember m;
  m.label = label;
  m.folder = "runs/" + label;
  m.overrides = {"surface_viscosity.enabled=" + std::string(label == "off" ? "false" : "true")};
  m.summary = {{"status", "completed"},
               {"steps", steps},
               {"wall_time_s", 2.0},
               {"metrics", {{"surface_velocity_rms_mean", velocity_noise}, {"detached_mean", detached}}}};
  return m;
}

json row(const json& report, const std::string& metric) {
  for (const json& r : report["table"])
    if (r["metric"] == metric) return r;
  return nullptr;
}

TEST(CompareReport, TableHoldsEveryMemberAndTheRatioToTheFirst) {
  CompareReportSpec spec;
  spec.case_name = "still_water";
  spec.kind = "surface_viscosity_on_off";
  spec.status = "completed";
  const json report = compare_report_json(spec, {member("off", 0.004, 0.0, 100), member("on", 0.001, 2.0, 110)});
  ASSERT_EQ(report["members"].size(), 2u);
  EXPECT_EQ(report["members"][1]["folder"], "runs/on");
  const json v = row(report, "surface_velocity_rms_mean");
  EXPECT_EQ(v["values"], json({0.004, 0.001}));
  EXPECT_DOUBLE_EQ(v["ratios"][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(v["ratios"][1].get<double>(), 0.25);
  // A first value of 0 has no ratio; a metric nobody wrote is null, not 0.
  EXPECT_TRUE(row(report, "detached_mean")["ratios"][1].is_null());
  EXPECT_TRUE(row(report, "kinetic_energy_mean")["values"][0].is_null());
  EXPECT_EQ(row(report, "steps")["values"], json({100, 110}));
  EXPECT_EQ(row(report, "wall_time_s")["unit"], "s");
}

TEST(CompareReport, MarkdownSaysWhatRanAndHowToReadIt) {
  CompareReportSpec spec;
  spec.case_name = "still_water";
  spec.command = "overtop compare cases/still_water.json";
  spec.status = "completed";
  spec.noise_window_start = 0.5;
  spec.frames = 31;
  spec.sets = {"dr0=0.02"};
  const std::string md =
      compare_report_markdown(compare_report_json(spec, {member("off", 0.004, 0.0, 100), member("on", 0.001, 2.0, 110)}));
  EXPECT_NE(md.find("# Compare: still_water"), std::string::npos) << md;
  EXPECT_NE(md.find("`overtop compare cases/still_water.json`"), std::string::npos) << md;
  EXPECT_NE(md.find("1. **off** — `runs/off/` — completed — overrides: `--set surface_viscosity.enabled=false`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Every member also had: `--set dr0=0.02`"), std::string::npos) << md;
  EXPECT_NE(md.find("t ≥ 0.5 s"), std::string::npos) << md;
  EXPECT_NE(md.find("| metric | unit | 1: off | 2: on |"), std::string::npos) << md;
  EXPECT_NE(md.find("| surface_velocity_rms_mean | m/s | 0.004 | 0.001 (×0.25) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| kinetic_energy_mean | J/m | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("31 frames in `compare.mp4`"), std::string::npos) << md;
}

}  // namespace
}  // namespace overtop::app
