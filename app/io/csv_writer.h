#pragma once
// A CSV time series: one header line with units in brackets, rows flushed as they are written
// so that an interrupted run leaves complete lines.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace overtop::app {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Numbers printed with %.9g: round-trip exact enough, and identical for identical doubles.
  void row(const std::vector<double>& values);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace overtop::app
