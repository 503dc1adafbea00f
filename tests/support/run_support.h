#pragma once
// Test helpers for the tests that exercise the app's run pipeline (validation's summary.json
// checks): run a shipped preset (with CI-sized overrides) through app::run_case into a scratch
// folder, and read the CSVs and JSON it wrote. The physics tests drive the solver directly
// instead (tests/support/solver_run.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/preset_loader.h"
#include "app/run/run_case.h"
#include "tests/support/table.h"

namespace overtop::test {

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(OVERTOP_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

// An empty scratch folder that exists (for a run's --out or a test's own files).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = scratch_dir(name);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs cases/<preset> with `sets` into a fresh scratch folder (video off unless asked) and
// returns the folder; fails the test if the preset does not load or the run does not complete.
inline std::filesystem::path run_preset(const std::string& preset, std::vector<std::string> sets,
                                        const std::string& folder) {
  sets.insert(sets.begin(), "output.video=false");
  const auto loaded = app::load_preset(std::filesystem::path(OVERTOP_SOURCE_DIR) / "cases" / preset, sets);
  if (!loaded.ok()) {
    ADD_FAILURE() << app::format_problems(loaded.problems);
    return {};
  }
  app::RunOptions options;
  options.out = scratch_dir(folder);
  options.quiet = true;
  const app::RunOutcome outcome = app::run_case(*loaded.preset, options);
  EXPECT_EQ(outcome.status, app::RunStatus::Completed) << outcome.message;
  return outcome.folder;
}

}  // namespace overtop::test
