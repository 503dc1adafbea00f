// Checkpoint and restart (issue 27 part 4): a run stopped (Ctrl-C, SIGTERM) or killed after a
// restart file, then continued with `run --resume`, ends with the same CSVs, byte for byte, and
// the same final state (summary.json's state_fnv1a64) as the run left alone; its frames go on
// in video_2.mp4. A restart file of another preset, a damaged one or none is refused (exit 2)
// and leaves the folder as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;

// CI-sized: the dam break at 200 particles for 0.4 s (121 instants), the 1:3 seawall at
// dr0 = 2 cm for 1.2 s (paddle with absorption, gauges, run-up, overtopping gate, breaking and
// reflection analysis), each a few seconds.
std::vector<std::string> dam_break(const std::vector<std::string>& extra) {
  std::vector<std::string> a{"run", kSource + "/cases/dam_break.json", "--quiet", "--set", "dr0=0.0146",
                             "--set", "duration=0.4", "--set", "output.width=320", "--set", "output.height=180",
                             "--set", "output.checkpoint_every=0.1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<std::string> seawall(const std::vector<std::string>& extra) {
  std::vector<std::string> a{"run", kSource + "/cases/sloping_seawall.json", "--quiet", "--set", "dr0=0.02",
                             "--set", "duration=1.2", "--set", "output.width=320", "--set", "output.height=180",
                             "--set", "output.checkpoint_every=0.3", "--set", "output.charts=[\"gate.volume\"]"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Every CSV of a run folder, by path relative to it.
std::vector<fs::path> csv_files(const fs::path& run) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(run))
    if (e.path().extension() == ".csv") files.push_back(fs::relative(e.path(), run));
  std::sort(files.begin(), files.end());
  return files;
}

void wait_for(const std::function<bool()>& ready, const fs::path& log) {
  for (int i = 0; i < 1200 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(ready()) << read_text(log);
}

// A CSV's text without its wall-clock column (diagnostics' ppe_solve_time differs between any
// two runs); every other column is simulation output and must match byte for byte.
std::string simulated_columns(const fs::path& csv) {
  std::istringstream in(read_text(csv));
  std::string line, out;
  long skip = -1;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (header)
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "ppe_solve_time [s]") skip = static_cast<long>(k);
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (static_cast<long>(k) != skip) out += cells[k] + ",";
    out += "\n";
  }
  return out;
}

// Frames in an MP4; 0 for one that holds none yet (a killed run's, before its first fragment).
int frames_in(const fs::path& mp4) {
  try {
    return std::max(0, ffprobe_frames(mp4));
  } catch (const std::exception&) {
    return 0;
  }
}

// The continued run against the one left alone: same CSV files with the same bytes, same final
// state and step count, and every output instant once in the frames. `parts`: the videos the
// split run wrote; `stopped`: every part ended by Ctrl-C/SIGTERM (a killed part may hold frames
// past its last restart file, or none at all if the encoder had not yet written a fragment).
void expect_same_run(const fs::path& alone, const fs::path& resumed, int parts, bool stopped, bool png) {
  const std::vector<fs::path> files = csv_files(alone);
  ASSERT_FALSE(files.empty());
  EXPECT_EQ(files, csv_files(resumed));
  for (const fs::path& f : files) EXPECT_EQ(simulated_columns(alone / f), simulated_columns(resumed / f)) << f;
  const auto a = read_json(alone / "summary.json"), b = read_json(resumed / "summary.json");
  EXPECT_EQ(b["status"], "completed");
  EXPECT_EQ(a["state_fnv1a64"], b["state_fnv1a64"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["sim_time_s"], b["sim_time_s"]);
  EXPECT_EQ(a["metrics"], b["metrics"]);
  if (a.contains("overtopping")) {
    EXPECT_EQ(a["overtopping"], b["overtopping"]);
  }
  EXPECT_EQ(a["frames"], b["frames"]);
  EXPECT_FALSE(fs::exists(resumed / "restart.bin"));  // a completed run keeps none
  const int frames = a["frames"].get<int>();
  EXPECT_EQ(frames_in(alone / "video.mp4"), frames);
  int split_frames = 0;
  for (int k = 1; k <= parts; ++k) {
    const fs::path part = resumed / (k == 1 ? std::string("video.mp4") : "video_" + std::to_string(k) + ".mp4");
    ASSERT_TRUE(fs::exists(part)) << part;
    split_frames += frames_in(part);
  }
  EXPECT_FALSE(fs::exists(resumed / ("video_" + std::to_string(parts + 1) + ".mp4")));
  if (stopped) EXPECT_EQ(split_frames, frames);
  else EXPECT_GT(frames_in(resumed / ("video_" + std::to_string(parts) + ".mp4")), 0);
  if (png)
    for (int k = 0; k < frames; k += 7) {
      const std::string name = "frames/frame_" + std::string(6 - std::to_string(k).size(), '0') + std::to_string(k) + ".png";
      EXPECT_EQ(read_text(alone / name), read_text(resumed / name)) << name;
    }
}

}  // namespace

// Ctrl-C part-way: the restart file is written where it stopped (between output instants).
TEST(RestartE2E, DamBreakStoppedByCtrlCResumesByteIdentical) {
  const fs::path dir = fresh_dir("e2e_restart_sigint");
  std::string out;
  ASSERT_EQ(run_overtop(dam_break({"--out", "alone", "--set", "output.png=true"}), dir, &out), 0) << out;
  const Child child = start_overtop(dam_break({"--out", "split", "--set", "output.png=true"}), dir, dir / "split.log");
  wait_for([&] { return count_lines(dir / "split" / "diagnostics.csv") > 40; }, dir / "split.log");
  kill(child.pid, SIGINT);
  ASSERT_EQ(wait_exit(child), 130) << read_text(dir / "split.log");
  EXPECT_NE(read_text(dir / "split.log").find("--resume split"), std::string::npos) << read_text(dir / "split.log");
  ASSERT_TRUE(fs::exists(dir / "split" / "restart.bin"));
  EXPECT_EQ(read_json(dir / "split" / "summary.json")["status"], "interrupted");
  ASSERT_EQ(run_overtop({"run", "--resume", "split", "--quiet"}, dir, &out), 0) << out;
  expect_same_run(dir / "alone", dir / "split", 2, true, true);
}

// Killed (SIGKILL) after a periodic restart file: the rows written after it are cut off and
// written again.
TEST(RestartE2E, WavePresetKilledAfterACheckpointResumesByteIdentical) {
  const fs::path dir = fresh_dir("e2e_restart_kill");
  std::string out;
  ASSERT_EQ(run_overtop(seawall({"--out", "alone"}), dir, &out), 0) << out;
  const Child child = start_overtop(seawall({"--out", "split"}), dir, dir / "split.log");
  const fs::path diag = dir / "split" / "diagnostics.csv";
  std::size_t rows_at_checkpoint = 0;
  wait_for([&] { return fs::exists(dir / "split" / "restart.bin"); }, dir / "split.log");
  rows_at_checkpoint = count_lines(diag);
  // Let it write rows past the restart point, then kill it without warning.
  wait_for([&] { return count_lines(diag) > rows_at_checkpoint + 2; }, dir / "split.log");
  kill(child.pid, SIGKILL);
  wait_exit(child);
  ASSERT_EQ(run_overtop({"run", "--resume", "split", "--quiet"}, dir, &out), 0) << out;
  expect_same_run(dir / "alone", dir / "split", 2, false, false);
}

// ISPH (its once-only incompressible conversion, the Poisson warm start), killed after a
// periodic restart file. (A stop inside a Poisson solve writes none: run_case.cpp.)
TEST(RestartE2E, IsphKilledAfterACheckpointResumesByteIdentical) {
  const fs::path dir = fresh_dir("e2e_restart_isph");
  const std::vector<std::string> isph{"--set", "solver.scheme=isph"};
  std::vector<std::string> a = dam_break(isph), b = a;
  a.insert(a.end(), {"--out", "alone"});
  b.insert(b.end(), {"--out", "split"});
  std::string out;
  ASSERT_EQ(run_overtop(a, dir, &out), 0) << out;
  const Child child = start_overtop(b, dir, dir / "split.log");
  wait_for([&] { return fs::exists(dir / "split" / "restart.bin"); }, dir / "split.log");
  kill(child.pid, SIGKILL);
  wait_exit(child);
  ASSERT_EQ(run_overtop({"run", "--resume", "split", "--quiet"}, dir, &out), 0) << out;
  expect_same_run(dir / "alone", dir / "split", 2, false, false);
}

// A completed run keeps its last periodic restart file as last_checkpoint.bin; `--resume` with a
// longer duration goes on from there and ends as the longer run left alone, byte for byte, even
// when killed on the way; the folder's resolved.json is then the longer preset's. Without a
// longer duration, or with another change, it is refused.
TEST(RestartE2E, CompletedRunRunsLongerFromItsLastCheckpoint) {
  const fs::path dir = fresh_dir("e2e_restart_longer");
  std::string out;
  ASSERT_EQ(run_overtop(dam_break({"--out", "alone", "--set", "duration=1"}), dir, &out), 0) << out;
  ASSERT_EQ(run_overtop(dam_break({"--out", "split"}), dir, &out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "split" / "restart.bin"));
  ASSERT_TRUE(fs::exists(dir / "split" / "last_checkpoint.bin"));
  const std::string csv = read_text(dir / "split" / "diagnostics.csv");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--resume", "split"},
        std::vector<std::string>{"run", "--resume", "split", "--set", "duration=0.3"}}) {
    EXPECT_EQ(run_overtop(args, dir, &out), 2) << out;
    EXPECT_NE(out.find("--set duration=T"), std::string::npos) << out;
    EXPECT_EQ(read_text(dir / "split" / "diagnostics.csv"), csv);
  }
  EXPECT_EQ(run_overtop({"run", "--resume", "split", "--set", "duration=1", "--set", "solver.cfl=0.1"}, dir, &out), 2)
      << out;
  EXPECT_NE(out.find("another preset"), std::string::npos) << out;
  // Killed part-way to 1 s (past the old end: the folder is the longer run's by then), then
  // resumed with no --set.
  const std::size_t rows = count_lines(dir / "split" / "diagnostics.csv");
  const Child child = start_overtop({"run", "--resume", "split", "--quiet", "--set", "duration=1"}, dir, dir / "longer.log");
  wait_for([&] { return count_lines(dir / "split" / "diagnostics.csv") > rows + 5; }, dir / "longer.log");
  kill(child.pid, SIGKILL);
  wait_exit(child);
  ASSERT_EQ(run_overtop({"run", "--resume", "split", "--quiet"}, dir, &out), 0) << out;
  expect_same_run(dir / "alone", dir / "split", 3, false, false);
  EXPECT_EQ(read_json(dir / "split" / "resolved.json")["duration"], 1.0);
  ASSERT_TRUE(fs::exists(dir / "split" / "last_checkpoint.bin"));
}

// What cannot be resumed is refused as bad input, naming the restart file and the reason, and
// the folder keeps every file as it was.
TEST(RestartE2E, RefusesAnotherPresetADamagedFileOrNone) {
  const fs::path dir = fresh_dir("e2e_restart_refused");
  const Child child = start_overtop(dam_break({"--out", "split", "--set", "duration=5"}), dir, dir / "split.log");
  wait_for([&] { return count_lines(dir / "split" / "diagnostics.csv") > 10; }, dir / "split.log");
  kill(child.pid, SIGINT);
  ASSERT_EQ(wait_exit(child), 130) << read_text(dir / "split.log");
  const std::string csv = read_text(dir / "split" / "diagnostics.csv");
  const std::string restart = read_text(dir / "split" / "restart.bin");
  auto refused = [&](const std::vector<std::string>& args, const std::string& reason) {
    std::string out;
    EXPECT_EQ(run_overtop(args, dir, &out), 2) << out;
    EXPECT_NE(out.find("restart.bin: "), std::string::npos) << out;
    EXPECT_NE(out.find(reason), std::string::npos) << out;
    EXPECT_EQ(read_text(dir / "split" / "diagnostics.csv"), csv);
  };
  // Another preset: a --set, the shipped file itself, another case.
  refused({"run", "--resume", "split", "--set", "solver.cfl=0.1"}, "another preset");
  refused({"run", kSource + "/cases/dam_break.json", "--resume", "split"}, "another preset");
  refused({"run", kSource + "/cases/still_water.json", "--resume", "split"}, "another preset");
  // Damaged: one byte changed, cut short, not a restart file at all.
  std::string flipped = restart;
  flipped[flipped.size() / 2] ^= 0x5a;
  std::ofstream(dir / "split" / "restart.bin", std::ios::binary) << flipped;
  refused({"run", "--resume", "split"}, "damaged");
  std::ofstream(dir / "split" / "restart.bin", std::ios::binary) << restart.substr(0, restart.size() / 3);
  refused({"run", "--resume", "split"}, "damaged");
  std::ofstream(dir / "split" / "restart.bin", std::ios::binary) << "{\"json\": true}";
  refused({"run", "--resume", "split"}, "not an Overtop restart file");
  fs::remove(dir / "split" / "restart.bin");
  refused({"run", "--resume", "split"}, "no restart file");
  // --out and --overwrite do not go with --resume (the run stays in its folder).
  std::string out;
  EXPECT_EQ(run_overtop({"run", "--resume", "split", "--out", "elsewhere"}, dir, &out), 2) << out;
  EXPECT_EQ(run_overtop({"run"}, dir, &out), 2) << out;
  EXPECT_NE(out.find("preset is required"), std::string::npos) << out;  // the message of before --resume
}
