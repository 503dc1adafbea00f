#pragma once
// A reference CSV of tests/data (one header line, quoted cells may hold commas, empty
// cell = no value) as rows of cells keyed by header, for the empirical-formula tests.
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace overtop::test {

using CsvRow = std::map<std::string, std::string>;

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

inline std::vector<CsvRow> read_reference_csv(const std::string& relative) {
  const std::string path = std::string(OVERTOP_SOURCE_DIR) + "/tests/data/" + relative;
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(f, line);
  const std::vector<std::string> header = split_csv_line(line);
  std::vector<CsvRow> rows;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);
    CsvRow row;
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

/// The cell as a number, or nothing when it is empty or missing.
inline std::optional<double> cell_number(const CsvRow& row, const std::string& column) {
  auto it = row.find(column);
  if (it == row.end()) throw std::runtime_error("no column \"" + column + "\"");
  if (it->second.empty()) return std::nullopt;
  return std::stod(it->second);
}

}  // namespace overtop::test
