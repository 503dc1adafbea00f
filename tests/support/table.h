#pragma once
// Test helpers: a time series as columns by name ("t [s]", "eta [m]", ...), as a run folder's
// CSVs and the reference data files have them, filled either from a CSV file or in memory
// (tests/support/solver_run.h), and the few operations the tests do on one.
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/io/csv_reader.h"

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
  // One value per header column, in header order.
  void add_row(const std::vector<double>& values) {
    if (values.size() != header.size()) throw std::runtime_error("row and header differ in length");
    for (std::size_t c = 0; c < header.size(); ++c) columns[header[c]].push_back(values[c]);
  }
};

// Through the program's own strict reader (app/io/csv_reader.h), so that a test never reads a
// short row or a repeated header differently from the program.
inline Table read_csv(const std::filesystem::path& path) {
  app::CsvColumns csv = app::read_csv_columns(path);
  Table t;
  t.header = std::move(csv.header);
  t.columns = std::move(csv.columns);
  return t;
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
