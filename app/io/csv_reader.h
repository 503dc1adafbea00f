#pragma once
// Reading back the CSVs Overtop writes (and measured data in the same form): one header line,
// then rows of numbers.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace overtop::app {

/// A CSV's columns by header ("t [s]" …). Throws std::runtime_error naming the file when it
/// cannot be read or a cell is not a number. Takes CRLF line ends.
struct CsvColumns {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
};
CsvColumns read_csv_columns(const std::filesystem::path& path);

}  // namespace overtop::app
