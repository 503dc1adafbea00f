// `overtop compare` as a user runs it: the built binary on CI-sized still-water runs, from a
// temporary folder; the video and the charts are decoded by ffmpeg (a separate program).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;
// fps 25 and playback 0.5 (the preset's) give an output instant every 0.02 s: t = 0 … 0.6 s
// is 31 instants, so 31 frames and 31 CSV rows.
constexpr int kInstants = 31;
constexpr int kWidth = 320, kHeight = 180;

std::vector<std::string> tiny_still_water(const std::string& command, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{command, kSource + "/cases/still_water.json", "--quiet",
                                "--set", "dr0=0.02", "--set", "duration=0.6",
                                "--set", "output.width=320", "--set", "output.height=180"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Pixels of a clear colour (a colour map's, not the white, greys and black of background,
// walls and text) in columns [x0, x1) and rows [y0, y1).
int coloured_pixels(const Rgb& image, int x0, int x1, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.at(x, y);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      n += hi - lo > 60;
    }
  return n;
}

double non_white_fraction(const Rgb& image) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      n += p[0] < 235 || p[1] < 235 || p[2] < 235;
    }
  return static_cast<double>(n) / (static_cast<double>(image.width) * image.height);
}

}  // namespace

TEST(CompareE2E, StillWaterWritesSideBySideVideoChartsRunFoldersAndReport) {
  const fs::path dir = fresh_dir("compare_still_water");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_still_water("compare"), dir, &out), 0) << out;
  const fs::path cmp = dir / "out" / "still_water-compare";

  // One frame per output instant, two halves each holding particles.
  ASSERT_TRUE(fs::exists(cmp / "compare.mp4"));
  EXPECT_EQ(ffprobe_frames(cmp / "compare.mp4"), kInstants);
  const Rgb frame = decode(cmp / "compare.mp4", kWidth, kHeight, kInstants / 2);
  ASSERT_EQ(frame.width, kWidth) << "could not decode a frame of compare.mp4";
  // Above the colour bar (the bottom quarter), left and right of the middle.
  const int rows = kHeight * 3 / 4;
  EXPECT_GT(coloured_pixels(frame, 0, kWidth / 2, 0, rows), 500);
  EXPECT_GT(coloured_pixels(frame, kWidth / 2, kWidth, 0, rows), 500);

  // Charts: every one there, and drawn (not a blank page).
  for (const char* chart : {"noise_surface_velocity", "noise_surface_pressure", "detached", "kinetic_energy",
                            "surface_level_rms", "probe_bed_pressure"}) {
    const fs::path png = cmp / "charts" / (std::string(chart) + ".png");
    ASSERT_TRUE(fs::exists(png)) << chart;
    const Rgb image = decode(png, 1280, 720);
    ASSERT_EQ(image.width, 1280) << chart;
    EXPECT_GT(non_white_fraction(image), 0.01) << chart;  // axes, ticks, labels and lines
  }
  EXPECT_FALSE(fs::exists(cmp / "charts" / "tradeoff_surface_velocity_rms.png"));  // no sweep

  // Each member's folder is complete, as `overtop run` writes it.
  for (const char* member : {"sv-off", "sv-on"}) {
    const fs::path run = cmp / "runs" / member;
    for (const char* f : {"resolved.json", "summary.json", "diagnostics.csv", "probes/bed_pressure.csv"})
      EXPECT_TRUE(fs::exists(run / f)) << member << "/" << f;
    const auto summary = read_json(run / "summary.json");
    EXPECT_EQ(summary["status"], "completed") << member;
    EXPECT_EQ(summary["frames"], kInstants) << member;
    EXPECT_EQ(read_csv(run / "diagnostics.csv").rows(), static_cast<std::size_t>(kInstants)) << member;
  }
  EXPECT_EQ(read_json(cmp / "runs" / "sv-off" / "summary.json")["surface_viscosity"]["enabled"], false);
  EXPECT_EQ(read_json(cmp / "runs" / "sv-on" / "summary.json")["surface_viscosity"]["enabled"], true);

  // The report's table holds both members, with the ratio to the first.
  const auto report = read_json(cmp / "report.json");
  EXPECT_EQ(report["status"], "completed");
  ASSERT_EQ(report["members"].size(), 2u);
  EXPECT_EQ(report["members"][0]["label"], "surface viscosity off");
  EXPECT_EQ(report["members"][1]["label"].get<std::string>().rfind("surface viscosity on (ν_S = ", 0), 0u);
  bool has_velocity_noise = false;
  for (const auto& row : report["table"]) {
    ASSERT_EQ(row["values"].size(), 2u) << row.dump();
    ASSERT_EQ(row["ratios"].size(), 2u) << row.dump();
    if (row["metric"] == "surface_velocity_rms_mean") {
      has_velocity_noise = true;
      EXPECT_GT(row["values"][0].get<double>(), 0.0);
      EXPECT_DOUBLE_EQ(row["ratios"][0].get<double>(), 1.0);
    }
  }
  EXPECT_TRUE(has_velocity_noise);
  const std::string md = read_text(cmp / "report.md");
  EXPECT_NE(md.find("| surface_velocity_rms_mean | m/s |"), std::string::npos) << md;
  EXPECT_NE(md.find("## How to read it"), std::string::npos);

  // Running it again takes a numbered sibling.
  ASSERT_EQ(run_overtop(tiny_still_water("compare", {"--set", "output.video=false"}), dir, &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "out" / "still_water-compare-2" / "report.json"));
}

TEST(CompareE2E, MembersGiveTheNumbersOfSeparateRuns) {
  // In lockstep, on member threads, each member's CSVs are byte for byte those of `overtop run`.
  const fs::path dir = fresh_dir("compare_same_numbers");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_still_water("compare", {"--out", "cmp", "--set", "output.video=false"}), dir, &out), 0)
      << out;
  ASSERT_EQ(run_overtop(tiny_still_water("run", {"--out", "on", "--set", "output.video=false", "--threads", "1"}), dir,
                        &out),
            0)
      << out;
  for (const char* f : {"diagnostics.csv", "probes/bed_pressure.csv"}) {
    const std::string a = read_text(dir / "cmp" / "runs" / "sv-on" / f), b = read_text(dir / "on" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
}

TEST(CompareE2E, NuSweepWritesTheTradeoffCharts) {
  const fs::path dir = fresh_dir("compare_nu_sweep");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_still_water("compare", {"--nu-s", "0,0.0005,0.002", "--set", "output.video=false"}),
                        dir, &out),
            0)
      << out;
  const fs::path cmp = dir / "out" / "still_water-compare";
  for (const char* metric : {"surface_velocity_rms", "surface_pressure_rms", "detached", "surface_level_rms",
                             "kinetic_energy"}) {
    const fs::path png = cmp / "charts" / ("tradeoff_" + std::string(metric) + ".png");
    ASSERT_TRUE(fs::exists(png)) << metric;
    EXPECT_GT(non_white_fraction(decode(png, 1280, 720)), 0.01) << metric;
  }
  EXPECT_FALSE(fs::exists(cmp / "compare.mp4"));  // output.video=false holds for the compare too
  for (const char* member : {"nu_s-0", "nu_s-0.0005", "nu_s-0.002"})
    EXPECT_TRUE(fs::exists(cmp / "runs" / member / "summary.json")) << member;
  EXPECT_EQ(read_json(cmp / "runs" / "nu_s-0.002" / "summary.json")["surface_viscosity"]["nu_s_m2_per_s"], 0.002);
  EXPECT_EQ(read_json(cmp / "runs" / "nu_s-0" / "summary.json")["surface_viscosity"]["enabled"], false);
  const auto report = read_json(cmp / "report.json");
  EXPECT_EQ(report["kind"], "nu_s_sweep");
  for (const auto& row : report["table"]) EXPECT_EQ(row["values"].size(), 3u) << row.dump();
}

TEST(CompareE2E, NineMembersAreTiledAndTooManyForTheFrameGetANote) {
  // Nine members do not fit side by side: a 3×3 grid of 426×240 tiles at 1280×720; at 640×360
  // a tile would be smaller than 320×180, so there is no compare.mp4 and the report says why.
  const fs::path dir = fresh_dir("compare_grid");
  const std::vector<std::string> nine{"--nu-s", "0,1e-4,2e-4,3e-4,4e-4,5e-4,6e-4,7e-4,8e-4",
                                    "--set", "duration=0.1", "--set", "metrics.noise_window_start=0.05"};
  std::string out;
  std::vector<std::string> wide = tiny_still_water("compare", nine);
  wide.insert(wide.end(), {"--set", "output.width=1280", "--set", "output.height=720", "--out", "wide"});
  ASSERT_EQ(run_overtop(wide, dir, &out), 0) << out;
  EXPECT_EQ(ffprobe_frames(dir / "wide" / "compare.mp4"), 6);  // t = 0 … 0.1 s every 0.02 s
  const Rgb frame = decode(dir / "wide" / "compare.mp4", 1280, 720, 3);
  ASSERT_EQ(frame.width, 1280);
  for (int cell = 0; cell < 9; ++cell) {  // every tile has a tank drawn in it
    const int x0 = (cell % 3) * 426, y0 = (cell / 3) * 240;
    EXPECT_GT(coloured_pixels(frame, x0, x0 + 426, y0, y0 + 240), 200) << "tile " << cell;
  }
  std::vector<std::string> small = tiny_still_water("compare", nine);
  small.insert(small.end(), {"--set", "output.width=640", "--set", "output.height=360", "--out", "small"});
  ASSERT_EQ(run_overtop(small, dir, &out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "small" / "compare.mp4"));
  const auto report = read_json(dir / "small" / "report.json");
  EXPECT_TRUE(report["video"].is_null());
  EXPECT_NE(report.value("video_note", "").find("9 members do not fit a 640x360 frame"), std::string::npos)
      << report.dump();
}

TEST(CompareE2E, BadMembersExitTwoAndRunNothing) {
  const fs::path dir = fresh_dir("compare_bad");
  std::string out;
  EXPECT_EQ(run_overtop(tiny_still_water("compare", {"--nu-s", "0,-1"}), dir, &out), 2);
  EXPECT_NE(out.find("--nu-s: expected surface viscosities"), std::string::npos) << out;
  EXPECT_EQ(run_overtop(tiny_still_water("compare", {"--sweep", "solver.cfl=0.2,-3"}), dir, &out), 2);
  EXPECT_NE(out.find("/solver/cfl: expected"), std::string::npos) << out;
  EXPECT_EQ(run_overtop(tiny_still_water("compare", {"--sweep", "output.fps=10,20"}), dir, &out), 2);
  EXPECT_NE(out.find("--sweep: expected a key other than output"), std::string::npos) << out;
  EXPECT_EQ(run_overtop(tiny_still_water("compare", {"--set", "dr0=-1"}), dir, &out), 2);
  EXPECT_NE(out.find("/dr0: expected"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CompareE2E, InterruptFinalisesTheVideoAndWritesReports) {
  const fs::path dir = fresh_dir("compare_sigint");
  const Child child = start_overtop({"compare", kSource + "/cases/still_water.json", "--quiet", "--out", "cmp",
                                     "--set", "dr0=0.01", "--set", "duration=5", "--set", "output.width=320",
                                     "--set", "output.height=180"},
                                    dir, dir / "overtop.log");
  const fs::path diag = dir / "cmp" / "runs" / "sv-on" / "diagnostics.csv";
  for (int i = 0; i < 600 && count_lines(diag) < 4; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_GE(count_lines(diag), 4u) << read_text(dir / "overtop.log");
  kill(child.pid, SIGINT);
  EXPECT_EQ(wait_exit(child), 130) << read_text(dir / "overtop.log");

  const auto report = read_json(dir / "cmp" / "report.json");
  EXPECT_EQ(report["status"], "interrupted");
  // Both members stopped at the same instant: equal rows, and one frame per row.
  const Table off = read_csv(dir / "cmp" / "runs" / "sv-off" / "diagnostics.csv");
  const Table on = read_csv(diag);
  EXPECT_EQ(off.rows(), on.rows());
  EXPECT_EQ(ffprobe_frames(dir / "cmp" / "compare.mp4"), static_cast<int>(on.rows()));
  EXPECT_EQ(read_json(dir / "cmp" / "runs" / "sv-off" / "summary.json")["status"], "interrupted");
  EXPECT_TRUE(fs::exists(dir / "cmp" / "charts" / "noise_surface_velocity.png"));
  EXPECT_TRUE(fs::exists(dir / "cmp" / "report.md"));
}
