// The built binary on tiny runs of the shipped presets, from a temporary folder.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <thread>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;

std::vector<std::string> tiny_dam_break(std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run", kSource + "/cases/dam_break.json", "--quiet",
                                "--set", "dr0=0.0146", "--set", "duration=0.03",
                                "--set", "output.width=320", "--set", "output.height=180"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

}  // namespace

TEST(RunE2E, WritesEveryFileOfTheRunFolder) {
  const fs::path dir = fresh_dir("e2e_files");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_dam_break({"--set", "output.png=true", "--set", "output.vtk=true"}), dir, &out), 0) << out;
  const fs::path run = dir / "out" / "dam_break";
  for (const char* f : {"resolved.json", "summary.json", "diagnostics.csv", "probes/front.csv",
                        "probes/wall_pressure.csv", "video.mp4", "frames/frame_000000.png",
                        "vtk", "particles.pvd"})
    EXPECT_TRUE(fs::exists(run / f)) << f;

  const auto summary = read_json(run / "summary.json");
  for (const char* key : {"case", "scheme", "particles", "steps", "sim_time_s", "wall_time_s",
                          "particle_steps_per_s", "status", "metrics", "stage_seconds"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["case"], "dam_break");
  EXPECT_GT(summary["particles"]["fluid"].get<int>(), 0);
  EXPECT_GT(summary["particles"]["wall"].get<int>(), 0);

  const Table front = read_csv(run / "probes" / "front.csv");
  EXPECT_EQ(front.header, (std::vector<std::string>{"t [s]", "front_x [m]", "column_height [m]"}));
  const Table diag = read_csv(run / "diagnostics.csv");
  for (const char* c : {"t [s]", "dt [s]", "kinetic_energy [J/m]", "fluid_volume [m^2]", "max_speed [m/s]", "particles [-]"})
    EXPECT_TRUE(diag.columns.count(c)) << c;

  // One row, one frame per output instant: t = k/300 s for k = 0 … 9 (fps 30, playback 0.1).
  EXPECT_EQ(front.rows(), 10u);
  EXPECT_EQ(diag.rows(), 10u);
  std::string codec;
  EXPECT_EQ(ffprobe_frames(run / "video.mp4", &codec), 10);
  EXPECT_EQ(codec, "h264");
  EXPECT_EQ(summary["frames"], 10);

  // Running it again takes a numbered sibling instead of mixing two runs.
  ASSERT_EQ(run_overtop(tiny_dam_break(), dir, &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "out" / "dam_break-2" / "summary.json"));
}

// ParaView's readers: the VTP files of a real run load with VTK and hold the fields.
TEST(RunE2E, VtkOutputLoadsWithVtkReaders) {
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (std::system((std::string(candidate) + " -c 'import vtk' >/dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  if (python.empty()) GTEST_SKIP() << "no python3 with the vtk module (Debian: python3-vtk9)";
  const fs::path dir = fresh_dir("e2e_vtk");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_dam_break({"--out", "run", "--set", "output.vtk=true", "--set", "output.video=false"}), dir, &out), 0) << out;
  const auto summary = read_json(dir / "run" / "summary.json");
  const int particles = summary["particles"]["fluid"].get<int>() + summary["particles"]["wall"].get<int>();
  const std::string cmd = python + " " + kSource + "/tests/e2e/vtk_e2e_check.py " + (dir / "run").string() +
                          " " + std::to_string(particles) + " > " + (dir / "check.log").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "check.log");
}

// --profile prints the stage table to stdout at the end; summary.json holds the same stages.
TEST(RunE2E, ProfilePrintsTheStagesOfSummaryJson) {
  const fs::path dir = fresh_dir("e2e_profile");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_dam_break({"--out", "run", "--profile", "--set", "output.video=false"}), dir, &out), 0) << out;
  const auto stages = read_json(dir / "run" / "summary.json")["stage_seconds"];
  ASSERT_TRUE(stages.is_object());
  EXPECT_GE(stages.size(), 8u);
  EXPECT_NE(out.find("stage profile"), std::string::npos) << out;
  for (const auto& [name, seconds] : stages.items()) {
    EXPECT_GE(seconds.get<double>(), 0.0) << name;
    EXPECT_NE(out.find("\n" + name + " "), std::string::npos) << name << " not in\n" << out;
  }
  ASSERT_EQ(run_overtop(tiny_dam_break({"--out", "plain", "--set", "output.video=false"}), dir, &out), 0) << out;
  EXPECT_EQ(out.find("stage profile"), std::string::npos) << out;
}

TEST(RunE2E, OneAndTwoThreadsGiveByteIdenticalCsvs) {
  const fs::path dir = fresh_dir("e2e_threads");
  std::string out;
  ASSERT_EQ(run_overtop(tiny_dam_break({"--threads", "1", "--out", "one", "--set", "output.video=false"}), dir, &out), 0) << out;
  ASSERT_EQ(run_overtop(tiny_dam_break({"--threads", "2", "--out", "two", "--set", "output.video=false"}), dir, &out), 0) << out;
  for (const char* f : {"diagnostics.csv", "probes/front.csv", "probes/wall_pressure.csv"}) {
    const std::string a = read_text(dir / "one" / f), b = read_text(dir / "two" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
}

TEST(RunE2E, InterruptLeavesPlayableVideoAndCompleteCsvs) {
  const fs::path dir = fresh_dir("e2e_sigint");
  const Child child = start_overtop(
      {"run", kSource + "/cases/dam_break.json", "--quiet", "--out", "run", "--set", "dr0=0.0073",
       "--set", "duration=5", "--set", "output.width=320", "--set", "output.height=180"},
      dir, dir / "overtop.log");
  // Wait for the first output instants (header + 2 rows), then Ctrl-C.
  const fs::path diag = dir / "run" / "diagnostics.csv";
  for (int i = 0; i < 600 && count_lines(diag) < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_GE(count_lines(diag), 3u) << read_text(dir / "overtop.log");
  kill(child.pid, SIGINT);
  EXPECT_EQ(wait_exit(child), 130) << read_text(dir / "overtop.log");

  const auto summary = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  // Complete CSVs: every line has every column.
  const Table d = read_csv(diag);
  for (const auto& [name, column] : d.columns) EXPECT_EQ(column.size(), d.rows()) << name;
  const Table f = read_csv(dir / "run" / "probes" / "front.csv");
  EXPECT_EQ(f.rows(), d.rows());
  EXPECT_EQ(ffprobe_frames(dir / "run" / "video.mp4"), static_cast<int>(d.rows()));
}

TEST(RunE2E, UnwritableVideoFailsBeforeSimulating) {
  const fs::path dir = fresh_dir("e2e_badvideo");
  fs::create_directories(dir / "run" / "video.mp4");  // a folder where the video file should go
  std::string out;
  const int code = run_overtop(tiny_dam_break({"--out", "run", "--overwrite"}), dir, &out);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("video.mp4"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "run" / "diagnostics.csv") && count_lines(dir / "run" / "diagnostics.csv") > 1) << out;
}

TEST(RunE2E, BadPresetExitsTwoWithTheProblem) {
  const fs::path dir = fresh_dir("e2e_badpreset");
  std::string out;
  EXPECT_EQ(run_overtop({"run", kSource + "/cases/dam_break.json", "--set", "dr0=-1"}, dir, &out), 2);
  EXPECT_NE(out.find("/dr0: expected"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run_overtop({"check", kSource + "/cases/dam_break.json"}, dir, &out), 0) << out;
}

TEST(RunE2E, ARunReachesItsDurationWhenItIsNotAnOutputInstant) {
  // 0.031 s at 1/300 s intervals: instants 0 … 0.03 and then 0.031 itself, not a stop at 0.03.
  // The same for 0.0301 (just past an instant) and 0.002 (shorter than one interval).
  const fs::path dir = fresh_dir("e2e_duration");
  for (const auto& [duration, rows] : {std::pair{"0.031", 11u}, std::pair{"0.0301", 11u}, std::pair{"0.002", 2u}}) {
    std::string out;
    const std::string folder = std::string("d") + duration;
    ASSERT_EQ(run_overtop(tiny_dam_break({"--out", folder, "--set", std::string("duration=") + duration, "--set",
                                          "output.video=false"}),
                          dir, &out),
              0)
        << out;
    const Table diag = read_csv(dir / folder / "diagnostics.csv");
    EXPECT_EQ(diag.rows(), rows) << duration;
    EXPECT_GE(diag["t [s]"].back(), std::stod(duration)) << duration;
    EXPECT_GE(read_json(dir / folder / "summary.json")["sim_time_s"].get<double>(), std::stod(duration));
    EXPECT_EQ(read_json(dir / folder / "summary.json")["status"], "completed");
  }
}

// Under a file-size limit (EFBIG, as a quota or a full disk would fail it) diagnostics.csv stops
// growing mid-run: the run stops with exit 1 naming the file and the reason, its rows up to then
// stay complete, and summary.json says failed and why.
TEST(RunE2E, AFailedWriteStopsTheRunWithThePathAndReasonAndKeepsTheRowsBefore) {
  const fs::path dir = fresh_dir("e2e_write_failure");
  const fs::path log = dir / "overtop.log";
  std::vector<std::string> args = tiny_dam_break({"--out", "run", "--set", "duration=0.2", "--set", "output.video=false"});
  const Child child = start_overtop(args, dir, log, [] {
    signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of the kernel killing the run
    const rlimit limit{4000, 4000};
    setrlimit(RLIMIT_FSIZE, &limit);
  });
  EXPECT_EQ(wait_exit(child), 1) << read_text(log);
  const std::string out = read_text(log);
  const std::string diag = (dir / "run" / "diagnostics.csv").string();
  EXPECT_NE(out.find("cannot write '" + fs::path("run/diagnostics.csv").string() + "': File too large"), std::string::npos)
      << out;
  const auto summary = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["message"].get<std::string>().find("diagnostics.csv': File too large"), std::string::npos);
  const Table d = read_csv(diag);  // strict: a half-written last row would be refused
  EXPECT_GE(d.rows(), 20u);
  EXPECT_LT(d.rows(), 61u);
  EXPECT_NO_THROW(read_json(dir / "run" / "resolved.json"));
}
