// --set key.path=value: overrides pass the same checks as the file, and their problems name "--set".
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kMinimal = fs::path(OVERTOP_SOURCE_DIR) / "tests/app/data/minimal.json";

std::string problems(const std::vector<std::string>& sets) {
  return format_problems(load_preset(kMinimal, sets).problems);
}

TEST(PresetOverrides, SetReplacesValues) {
  LoadResult result = load_preset(kMinimal, {"dr0=0.02", "walls.0.layers=4", "solver.scheme=isph",
                                             "output.field=velocity", "name=tiny_dam_coarse",
                                             "fluid.0.box.max=[0.25, 0.3]"});
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  const solver::CaseSpec& spec = result.preset->spec;
  EXPECT_DOUBLE_EQ(spec.dr0, 0.02);
  EXPECT_EQ(spec.walls[0].layers, 4);
  EXPECT_EQ(spec.solver.scheme, solver::SchemeKind::Isph);
  EXPECT_EQ(spec.name, "tiny_dam_coarse");  // not JSON, so taken as a string
  EXPECT_DOUBLE_EQ(spec.fluid[0].box->max.x(), 0.25);
  EXPECT_EQ(result.preset->output.render.field, solver::Field::Speed);
  // resolved.json records what the run used, overrides included.
  EXPECT_EQ(result.preset->resolved["dr0"], 0.02);
  EXPECT_EQ(result.preset->resolved["solver"]["scheme"], "isph");
}

TEST(PresetOverrides, SetCreatesBlocksTheFileLeftOut) {
  LoadResult result = load_preset(kMinimal, {"surface_viscosity.enabled=true", "surface_viscosity.nu=0.001"});
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  EXPECT_TRUE(result.preset->spec.surface_viscosity.enabled);
  EXPECT_EQ(result.preset->spec.surface_viscosity.nu, 0.001);
}

TEST(PresetOverrides, LaterSetWins) {
  LoadResult result = load_preset(kMinimal, {"duration=0.5", "duration=0.2"});
  ASSERT_TRUE(result.ok());
  EXPECT_DOUBLE_EQ(result.preset->spec.duration, 0.2);
}

TEST(PresetOverrides, UnknownKeySuggests) {
  EXPECT_EQ(problems({"solver.shceme=isph"}),
            "--set: /solver/shceme: expected a known key (did you mean \"scheme\"?), found \"shceme\"\n");
  EXPECT_EQ(problems({"solvr.cfl=0.1"}),
            "--set: /solvr: expected a known key (did you mean \"solver\"?), found \"solvr\"\n");
}

TEST(PresetOverrides, BadValue) {
  EXPECT_EQ(problems({"dr0=abc"}), "--set: /dr0: expected a number, found a string \"abc\"\n");
  EXPECT_EQ(problems({"dr0=-1"}), "--set: /dr0: expected a number > 0 (m), found -1\n");
  EXPECT_EQ(problems({"solver.kernel=gaussian"}),
            "--set: /solver/kernel: expected one of \"wendland_c2\", \"cubic_spline\", found \"gaussian\"\n");
}

TEST(PresetOverrides, MalformedArgument) {
  EXPECT_EQ(problems({"dr0"}), "--set: expected key.path=value, found \"dr0\"\n");
  EXPECT_EQ(problems({"=1"}), "--set: expected key.path=value, found \"=1\"\n");
  EXPECT_EQ(problems({"solver..cfl=1"}), "--set: expected key.path=value, found \"solver..cfl=1\"\n");
}

TEST(PresetOverrides, PathThroughAnArrayOrAValue) {
  EXPECT_EQ(problems({"walls.3.layers=2"}), "--set: /walls: expected an array index (0 to 0), found \"3\"\n");
  EXPECT_EQ(problems({"walls.first.layers=2"}),
            "--set: /walls: expected an array index (0 to 0), found \"first\"\n");
  EXPECT_EQ(problems({"dr0.x=1"}), "--set: /dr0: expected an object or array to hold \"x\", found a number 0.01\n");
}

TEST(PresetOverrides, FileProblemsStillNameTheFile) {
  LoadResult result = load_preset(kMinimal, {"solver.c0=5", "output.fps=0"});
  EXPECT_EQ(format_problems(result.problems),
            "--set: /output/fps: expected a number > 0 (frames per video second), found 0\n"
            "--set: /solver/c0: expected 0 (automatic) or at least 10 sqrt(2 g H) = 24.3 m/s (H = 0.3 m), found 5\n");
  result = load_preset(kMinimal, {"domain.max=[0.1, 0.45]"});
  // The block is in the file, but it is the override that moved the domain's edge.
  EXPECT_EQ(format_problems(result.problems),
            kMinimal.string() +
                ": /fluid/0/box: expected a box inside the domain [-0.05, -0.05] to [0.1, 0.45] (m), found "
                "[0, 0] to [0.2, 0.3]\n");
}

TEST(PresetOverrides, DeepValueIsTakenAsText) {
  EXPECT_EQ(problems({"dr0=" + std::string(100000, '[')}),
            "--set: /dr0: expected a number, found a string \"" + std::string(59, '[') + "...\n");
}

TEST(PresetOverrides, NumbersPastARangeOfADoubleAreOutOfRangeNotStrings) {
  EXPECT_EQ(problems({"dr0=1e400"}),
            "--set: /dr0: expected a number within the range of a double (magnitude below 1.8e308), found 1e400 (out "
            "of range)\n");
  EXPECT_EQ(problems({"solver.cfl=-2e999", "duration=0.05"}),
            "--set: /solver/cfl: expected a number within the range of a double (magnitude below 1.8e308), found "
            "-2e999 (out of range)\n");
  // Still a string where it is one (a name), and a plain typo is still "a string".
  EXPECT_EQ(problems({"dr0=0.01x"}), "--set: /dr0: expected a number, found a string \"0.01x\"\n");
}

TEST(PresetOverrides, ADurationTooLongForItsOutputInstantsIsBlamedOnTheDuration) {
  EXPECT_EQ(problems({"duration=1e300"}),
            "--set: /duration: expected at most 1e+06 output instants (duration x output.fps / output.playback), "
            "found 1e+300 s (1.2e+302 instants at 30 fps, 0.25 s per video second)\n");
  EXPECT_EQ(problems({"duration=10000"}),
            "--set: /duration: expected at most 1e+06 output instants (duration x output.fps / output.playback), "
            "found 10000 s (1.2e+06 instants at 30 fps, 0.25 s per video second)\n");
  // A frame rate past 1e4 instants per simulated second is the typo, whatever the duration.
  EXPECT_EQ(problems({"output.fps=3e6"}),
            "--set: /output/fps: expected at most 1e+06 output instants (duration x fps / playback), found 3000000 "
            "(1.2e+06 instants)\n");
}

TEST(PresetOverrides, RepeatedKeysInsideASetValueAreRefused) {
  EXPECT_EQ(problems({"solver={\"cfl\": 0.2, \"cfl\": 0.3}"}),
            "--set: /solver/cfl: expected each key once in an object, found \"cfl\" a second time (which would "
            "silently replace the first)\n");
}

}  // namespace
}  // namespace overtop::app
