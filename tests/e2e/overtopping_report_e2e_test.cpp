// `overtop run` on a coarse, short overtopping case: the run folder gets overtopping.md and the
// summary.json "overtopping" block with the key names scripts read, and metrics carries q and
// volume per wave. Too short for a whole steady wave, so the measured numbers are zeros by
// design; the numbers themselves are the physics and validation labels' business.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;

TEST(OvertoppingReportE2E, RunWritesTheReportAndTheSummaryBlock) {
  const fs::path dir = scratch_dir("overtopping_report_e2e");
  fs::create_directories(dir);
  std::string output;
  const int code = run_overtop({"run", std::string(OVERTOP_SOURCE_DIR) + "/tests/app/data/overtopping_sweep_smoke.json",
                                "--quiet", "--out", (dir / "run").string(), "--set", "dr0=0.025", "--set",
                                "domain.min=[-0.25,-0.12]", "--set", "duration=1.0", "--set", "output.video=false"},
                               dir, &output);
  ASSERT_EQ(code, 0) << output;
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "run" / "summary.json"));
  ASSERT_TRUE(summary.contains("overtopping")) << summary.dump(2);
  const nlohmann::json& o = summary["overtopping"];
  for (const char* key : {"gate", "window_start_s", "window_end_s", "waves", "volume_per_wave_m3_per_m",
                          "mean_q_m3_per_s_per_m", "mean_q_l_per_s_per_m", "wave_height_m", "wave_period_s",
                          "crest_freeboard_m", "dimensionless_q", "relative_freeboard"})
    EXPECT_TRUE(o.contains(key)) << key;
  for (const char* key : {"equation", "q_m3_per_s_per_m", "q_lower", "q_upper"})
    EXPECT_TRUE(o["eurotop"].contains(key)) << key;
  for (const char* key : {"q_m3_per_s_per_m", "Q0_star", "alpha", "source"})
    EXPECT_TRUE(o["weggel"].contains(key)) << key;
  EXPECT_EQ(o["gate"], "crest");
  EXPECT_EQ(o["waves"], 0);  // 1 s is shorter than ramp + travel + two periods
  EXPECT_DOUBLE_EQ(o["crest_freeboard_m"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(o["wave_height_m"].get<double>(), 0.05);  // no Mansard & Funke gauges: the target
  EXPECT_EQ(o["eurotop"]["equation"], "5.10");
  EXPECT_TRUE(summary["metrics"].contains("mean_q_m3_per_s_per_m"));
  EXPECT_TRUE(summary["metrics"].contains("volume_per_wave_m3_per_m"));
  const std::string md = read_text(dir / "run" / "overtopping.md");
  EXPECT_NE(md.find("No whole wave in the steady window"), std::string::npos) << md;
  EXPECT_NE(md.find("Hm0 = H"), std::string::npos);
}

// Issue 25: a short JONSWAP seawall run writes the irregular-wave keys (incident Hm0, Tp,
// T_m-1,0, N_w, the standard error of q, the events and EurOtop's volume distribution) and the
// three charts; the existing keys keep their names.
TEST(OvertoppingReportE2E, IrregularRunWritesTheSpectralKeysEventsAndCharts) {
  const fs::path dir = scratch_dir("overtopping_report_irregular_e2e");
  fs::create_directories(dir);
  std::string output;
  const int code = run_overtop({"run", std::string(OVERTOP_SOURCE_DIR) + "/tests/app/data/irregular_overtopping_smoke.json",
                                "--quiet", "--out", (dir / "run").string()},
                               dir, &output);
  ASSERT_EQ(code, 0) << output;
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "run" / "summary.json"));
  ASSERT_TRUE(summary.contains("overtopping")) << summary.dump(2);
  const nlohmann::json& o = summary["overtopping"];
  for (const char* key : {"gate", "window_start_s", "window_end_s", "waves", "volume_per_wave_m3_per_m",
                          "mean_q_m3_per_s_per_m", "wave_height_m", "wave_period_s", "eurotop", "weggel",
                          "wave_type", "incident_hm0_m", "incident_tp_s", "incident_tm10_s", "mean_wave_period_s",
                          "mean_q_standard_error_m3_per_s_per_m", "overtopping_waves", "overtopping_probability",
                          "max_volume_m3_per_m", "event_volumes_m3_per_m", "eurotop_volumes", "measured_weibull", "charts"})
    EXPECT_TRUE(o.contains(key)) << key;
  EXPECT_EQ(o["wave_type"], "jonswap");
  EXPECT_EQ(o["conventions"], "irregular waves: Hm0 and T_m-1,0 of the incident spectrum");
  ASSERT_TRUE(o["incident_hm0_m"].is_number()) << o.dump(2);
  // The toe conditions EurOtop used are the measured spectral ones.
  EXPECT_DOUBLE_EQ(o["wave_height_m"].get<double>(), o["incident_hm0_m"].get<double>());
  EXPECT_DOUBLE_EQ(o["wave_period_s"].get<double>(), o["incident_tm10_s"].get<double>());
  EXPECT_GT(o["waves"].get<int>(), 0);
  EXPECT_EQ(o["overtopping_waves"].get<std::size_t>(), o["event_volumes_m3_per_m"].size());
  // With a toe gauge the events are tied to its waves: never more overtopping waves than waves.
  EXPECT_EQ(o["event_detection"]["method"], "wave_by_wave") << o["event_detection"].dump();
  EXPECT_LE(o["overtopping_waves"].get<int>(), o["event_waves"].get<int>());
  EXPECT_LE(o["overtopping_probability"].get<double>(), 1.0);
  EXPECT_TRUE(o["eurotop_volumes"]["ok"].get<bool>()) << o["eurotop_volumes"].dump();
  for (const char* chart : {"charts/overtopping_crest_volume.png", "charts/overtopping_crest_exceedance.png",
                            "charts/incident_spectrum.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "run" / chart)) << chart;
    EXPECT_NE(std::find(o["charts"].begin(), o["charts"].end(), chart), o["charts"].end()) << chart;
  }
  const std::string md = read_text(dir / "run" / "overtopping.md");
  EXPECT_NE(md.find("incident T_m-1,0"), std::string::npos) << md;
  EXPECT_NE(md.find("![charts/incident_spectrum.png]"), std::string::npos) << md;
}

// `compare --sweep waves.seed=1,2` gives an ensemble: each member's sea differs (random
// amplitudes and phases from its seed), and a seed run twice is the same sea.
TEST(OvertoppingReportE2E, SeedSweepGivesDifferentSeas) {
  const fs::path dir = scratch_dir("seed_sweep_e2e");
  fs::create_directories(dir);
  std::string output;
  const std::string preset = std::string(OVERTOP_SOURCE_DIR) + "/tests/app/data/irregular_overtopping_smoke.json";
  const int code = run_overtop({"compare", preset, "--quiet", "--out", (dir / "cmp").string(), "--sweep", "waves.seed=1,2",
                                "--set", "duration=1.5", "--set", "reflection_analysis.from_t=0.5"},
                               dir, &output);
  ASSERT_EQ(code, 0) << output;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "cmp" / "report.json"));
  ASSERT_EQ(report["members"].size(), 2u) << report.dump(2);
  const fs::path m1 = dir / "cmp" / report["members"][0]["folder"].get<std::string>();
  const fs::path m2 = dir / "cmp" / report["members"][1]["folder"].get<std::string>();
  const std::string g1_a = read_text(m1 / "probes" / "g1.csv");
  const std::string g1_b = read_text(m2 / "probes" / "g1.csv");
  EXPECT_FALSE(g1_a.empty());
  EXPECT_NE(g1_a, g1_b);
  const nlohmann::json s1 = nlohmann::json::parse(read_text(m1 / "summary.json"));
  const nlohmann::json s2 = nlohmann::json::parse(read_text(m2 / "summary.json"));
  EXPECT_NE(s1["state_fnv1a64"], s2["state_fnv1a64"]);
  // The same seed in a separate run gives the same sea, bit for bit.
  ASSERT_EQ(run_overtop({"run", preset, "--quiet", "--out", (dir / "again").string(), "--set", "waves.seed=2", "--set",
                         "duration=1.5", "--set", "reflection_analysis.from_t=0.5"},
                        dir, &output),
            0)
      << output;
  const nlohmann::json again = nlohmann::json::parse(read_text(dir / "again" / "summary.json"));
  EXPECT_EQ(again["state_fnv1a64"], s2["state_fnv1a64"]);
}
