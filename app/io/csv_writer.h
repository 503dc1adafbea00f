#pragma once
// A CSV time series: one header line with units in brackets, each row handed to the system as it
// is written so that an interrupted run leaves complete lines.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace overtop::app {

class CsvWriter {
 public:
  /// Throws std::runtime_error "cannot write 'PATH': REASON" when the file cannot be created or
  /// its header written.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header);
  /// Continues a file this class wrote (a resumed run): cuts it back to its first `bytes` (its
  /// length when the restart file was written; rows written after that are written again) and
  /// appends. Throws "cannot continue 'PATH': REASON" when it is missing or shorter.
  CsvWriter(const std::filesystem::path& path, std::int64_t bytes);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Numbers printed with %.9g: round-trip exact enough, and identical for identical doubles.
  // A failed write (full disk ENOSPC, EIO, a file-size limit) throws "cannot write 'PATH': REASON"
  // and cuts the file back to its last complete row, so that the rows before stay readable.
  void row(const std::vector<double>& values);
  const std::filesystem::path& path() const { return path_; }
  /// Length of the file up to its last complete row.
  std::int64_t bytes() const { return complete_bytes_; }

 private:
  void append(const std::string& line);
  std::filesystem::path path_;
  int fd_ = -1;
  std::int64_t complete_bytes_ = 0;  // the file up to its last complete line
};

}  // namespace overtop::app
