#include "app/io/csv_reader.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace overtop::app {

namespace fs = std::filesystem;

CsvColumns read_csv_columns(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  CsvColumns t;
  std::string line, cell;
  if (!std::getline(f, line)) throw std::runtime_error(path.string() + ": no header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) {
    t.header.push_back(cell);
    t.columns[cell];
  }
  for (int row = 2; std::getline(f, line); ++row) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream ls(line);
    for (std::size_t c = 0; std::getline(ls, cell, ','); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (c >= t.header.size() || end == cell.c_str())
        throw std::runtime_error(path.string() + ": line " + std::to_string(row) + ": not a row of numbers");
      t.columns[t.header[c]].push_back(v);
    }
  }
  return t;
}

}  // namespace overtop::app
