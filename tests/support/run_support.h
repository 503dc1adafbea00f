#pragma once
// Test helpers: run a shipped preset (with CI-sized overrides) through the real pipeline into a
// scratch folder, and read the CSVs it wrote.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/preset_loader.h"
#include "app/run/run_case.h"

namespace overtop::test {

// Columns of a CSV by header name ("t [s]", ...).
struct Table {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const {
    auto it = columns.find(name);
    if (it == columns.end()) throw std::runtime_error("no column '" + name + "'");
    return it->second;
  }
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
};

inline Table read_csv(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  Table t;
  std::string line, cell;
  // Reference files may carry Windows line ends.
  auto chomp = [](std::string& l) { if (!l.empty() && l.back() == '\r') l.pop_back(); };
  std::getline(f, line);
  chomp(line);
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) t.header.push_back(cell);
  while (std::getline(f, line)) {
    chomp(line);
    if (line.empty()) continue;
    std::stringstream ls(line);
    for (std::size_t c = 0; std::getline(ls, cell, ','); ++c) t.columns[t.header.at(c)].push_back(std::stod(cell));
  }
  return t;
}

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

// Mean of a column over the rows with t [s] in [t0, t1]; NaN when there are none.
inline double mean_over(const Table& t, const std::string& column, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (t["t [s]"][i] >= t0 && t["t [s]"][i] <= t1) {
      sum += t[column][i];
      ++n;
    }
  return n ? sum / n : NAN;
}

// Linear interpolation of (xs, ys) at x; xs ascending.
inline double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (x <= xs[i]) return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys.back();
}

}  // namespace overtop::test
