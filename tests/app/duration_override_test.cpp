// `--set duration=…` alone on a shipped preset: the analysis windows the file places in its own
// duration move with it (same fraction of the run, one warning each, resolved.json updated)
// instead of being blamed on the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
const fs::path kCases = fs::path(OVERTOP_SOURCE_DIR) / "cases";

TEST(DurationOverride, EveryShippedPresetShortensWithItsWindowsMoved) {
  int moved = 0;
  for (const auto& entry : fs::directory_iterator(kCases)) {
    if (entry.path().extension() != ".json") continue;
    const LoadResult r = load_preset(entry.path(), {"duration=0.05"});
    ASSERT_TRUE(r.ok()) << entry.path() << "\n" << format_problems(r.problems);
    const solver::CaseSpec& spec = r.preset->spec;
    EXPECT_LE(spec.noise_window_start, 0.05) << entry.path();
    EXPECT_LT(spec.reflection.from_t, 0.05) << entry.path();
    for (const Problem& w : r.warnings) {
      if (w.pointer != "/metrics/noise_window_start" && w.pointer != "/reflection_analysis/from_t") continue;
      ++moved;
      EXPECT_EQ(w.file, entry.path().string());
      EXPECT_NE(w.found.find("the same fraction of the file's"), std::string::npos) << w.found;
      const double now = w.pointer == "/metrics/noise_window_start" ? spec.noise_window_start : spec.reflection.from_t;
      EXPECT_EQ(r.preset->resolved.at(nlohmann::json::json_pointer(w.pointer)).get<double>(), now);
    }
  }
  // still_water, standing_wave and the seven presets with a reflection analysis (two of them CLASH's)
  EXPECT_EQ(moved, 9);
}

TEST(DurationOverride, TheMovedWindowKeepsItsFractionOfTheRun) {
  const LoadResult r = load_preset(kCases / "still_water.json", {"duration=0.4"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_DOUBLE_EQ(r.preset->spec.noise_window_start, 0.1);  // 0.5 s of 2 s
  EXPECT_EQ(format_warnings(r.warnings),
            "warning: " + (kCases / "still_water.json").string() +
                ": /metrics/noise_window_start: expected a start within the run's 0.4 s (--set duration), found 0.5 "
                "s; moved to 0.1 s, the same fraction of the file's 2 s (--set metrics.noise_window_start=... to "
                "choose another)\n");
  // A window the file leaves inside the shorter run is not touched.
  const LoadResult kept = load_preset(kCases / "still_water.json", {"duration=1"});
  ASSERT_TRUE(kept.ok());
  EXPECT_DOUBLE_EQ(kept.preset->spec.noise_window_start, 0.5);
  EXPECT_TRUE(kept.warnings.empty()) << format_warnings(kept.warnings);
}

TEST(DurationOverride, AWindowTheUserAlsoSetsOrTheFileGetsWrongIsStillRefused) {
  // Given on the command line as well: the user's own value, refused under --set.
  const LoadResult both =
      load_preset(kCases / "still_water.json", {"duration=0.4", "metrics.noise_window_start=0.6"});
  EXPECT_EQ(format_problems(both.problems),
            "--set: /metrics/noise_window_start: expected a number in [0, duration] (s), found 0.6\n");
  // Past the file's own duration: the file is wrong, and it is named.
  const LoadResult file = load_preset_text(
      R"({"dr0": 0.01, "duration": 0.1, "domain": {"min": [-0.05, -0.05], "max": [0.65, 0.45]},
          "walls": [{"points": [[0, 0.4], [0, 0], [0.6, 0], [0.6, 0.4]]}],
          "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3]}}], "metrics": {"noise_window_start": 0.2}})",
      "w.json", {"duration=0.05"});
  EXPECT_EQ(format_problems(file.problems),
            "w.json: /metrics/noise_window_start: expected a number in [0, duration] (s), found 0.2\n");
}

}  // namespace
}  // namespace overtop::app
