// The run folder: numbered siblings, --out refusal and --overwrite, unwritable places.
#include "app/run/run_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test.
fs::path scratch() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "run_folder" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& file) { std::ofstream(file) << "x\n"; }

// The message of the RunFolderError that `prepare` throws, or "" when it throws none.
template <class F>
std::string refusal(F prepare) {
  try {
    prepare();
  } catch (const RunFolderError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, DefaultIsBaseSlashName) {
  const fs::path base = scratch() / "out";
  const fs::path folder = prepare_run_folder(base, "dam_break", std::nullopt, false);
  EXPECT_EQ(folder, base / "dam_break");
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_TRUE(fs::is_empty(folder));  // the write probe is gone
}

TEST(RunFolder, ExistingDefaultTakesNumberedSibling) {
  const fs::path base = scratch() / "out";
  EXPECT_EQ(prepare_run_folder(base, "dam_break", std::nullopt, false), base / "dam_break");
  EXPECT_EQ(prepare_run_folder(base, "dam_break", std::nullopt, false), base / "dam_break-2");
  EXPECT_EQ(prepare_run_folder(base, "dam_break", std::nullopt, false), base / "dam_break-3");
  touch(base / "dam_break-4");  // a file takes the name as well as a folder does
  EXPECT_EQ(prepare_run_folder(base, "dam_break", std::nullopt, false), base / "dam_break-5");
}

TEST(RunFolder, ExplicitOutIsCreated) {
  const fs::path out = scratch() / "a" / "b" / "run";
  EXPECT_EQ(prepare_run_folder("out", "dam_break", out, false), out);
  EXPECT_TRUE(fs::is_directory(out));
}

TEST(RunFolder, ExplicitOutThatExistsEmptyIsUsed) {
  const fs::path out = scratch() / "run";
  fs::create_directory(out);
  EXPECT_EQ(prepare_run_folder("out", "dam_break", out, false), out);
}

TEST(RunFolder, ExplicitOutNotEmptyIsRefused) {
  const fs::path out = scratch() / "run";
  fs::create_directory(out);
  touch(out / "summary.json");
  EXPECT_EQ(refusal([&] { prepare_run_folder("out", "dam_break", out, false); }),
            "output folder " + out.string() + ": exists and is not empty (give --overwrite to write into it)");
}

TEST(RunFolder, OverwriteWritesIntoItAndDeletesNothing) {
  const fs::path out = scratch() / "run";
  fs::create_directory(out);
  touch(out / "notes.txt");
  EXPECT_EQ(prepare_run_folder("out", "dam_break", out, true), out);
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
}

TEST(RunFolder, OverwriteClearsAPreviousRunsOwnFilesAndKeepsTheRest) {
  const fs::path out = scratch() / "run";
  for (const char* sub : {"frames", "probes", "vtk", "notes", "runs/sv-off/probes", "runs/sv-off/frames", "charts"})
    fs::create_directories(out / sub);
  const std::vector<std::string> previous{
      "resolved.json",        "summary.json",          "diagnostics.csv",    "video.mp4",
      "particles.pvd",        "overtopping.md",        "frames/frame_000000.png", "frames/frame_000001.png",
      "probes/old_gauge.csv", "vtk/particles_0000.vtp", "report.json",         "report.md",
      "compare.mp4",          "charts/detached.png",   "runs/sv-off/resolved.json", "runs/sv-off/probes/g.csv",
      "runs/sv-off/frames/frame_000000.png"};
  const std::vector<std::string> users{"notes.txt", "notes/plan.csv", "frames/logo.png", "probes/README",
                                       "runs/sv-off/my.txt"};
  for (const std::string& f : previous) touch(out / f);
  for (const std::string& f : users) touch(out / f);
  EXPECT_EQ(prepare_run_folder("out", "dam_break", out, true), out);
  for (const std::string& f : previous) EXPECT_FALSE(fs::exists(out / f)) << f;
  for (const std::string& f : users) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "vtk"));     // emptied folders go too
  EXPECT_FALSE(fs::exists(out / "charts"));
  EXPECT_TRUE(fs::exists(out / "frames"));   // still holds the user's logo

  // Without the mark of a run (resolved.json or report.json) nothing is taken for one.
  const fs::path plain = scratch() / "plain";
  fs::create_directories(plain / "probes");
  touch(plain / "probes" / "g.csv");
  touch(plain / "video.mp4");
  EXPECT_EQ(prepare_run_folder("out", "dam_break", plain, true), plain);
  EXPECT_TRUE(fs::exists(plain / "probes" / "g.csv"));
  EXPECT_TRUE(fs::exists(plain / "video.mp4"));
}

TEST(RunFolder, ExplicitOutThatIsAFileIsRefused) {
  const fs::path out = scratch() / "run";
  touch(out);
  EXPECT_EQ(refusal([&] { prepare_run_folder("out", "dam_break", out, true); }),
            "output folder " + out.string() + ": exists and is not a folder");
}

// Tests run as root, for whom permission bits do not stop a write; a path under a regular file
// cannot be created by anyone.
TEST(RunFolder, UnwritableLocationIsRefusedBeforeTheRun) {
  const fs::path file = scratch() / "plain_file";
  touch(file);
  EXPECT_EQ(refusal([&] { prepare_run_folder(file / "out", "dam_break", std::nullopt, false); }),
            "output folder " + (file / "out" / "dam_break").string() + ": cannot create " +
                (file / "out").string() + " (Not a directory)");
  EXPECT_EQ(refusal([&] { prepare_run_folder("out", "dam_break", file / "run", false); }),
            "output folder " + (file / "run").string() + ": cannot create " + file.string() +
                " (Not a directory)");
}

TEST(RunFolder, UnwritableProcIsRefused) {
  EXPECT_NE(refusal([&] { prepare_run_folder("/proc/overtop-test", "x", std::nullopt, false); }), "");
}

TEST(RunFolder, NameThatIsNotAFolderNameIsRefused) {
  const fs::path base = scratch();
  EXPECT_EQ(refusal([&] { prepare_run_folder(base, "../escape", std::nullopt, false); }),
            "output folder " + (base / "../escape").string() + ": the case name ../escape cannot name a folder");
}

}  // namespace
}  // namespace overtop::app
