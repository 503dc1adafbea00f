#pragma once
// The one reader of CSV series: the files Overtop writes, measured reference data and paddle
// motion files. One header line of distinct names, then rows of exactly as many finite numbers.
// Anything else is refused with the file, line and column, never read as something else: a short
// row would shift later values to the wrong times, a repeated header would merge two columns and
// `0abc` would read as 0.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace overtop::app {

/// Larger files are refused before they fill memory (a pipe or /dev/zero has no size to check up
/// front, so reading stops at this many bytes). Measured series and paddle files are kB to a few MB.
inline constexpr std::uintmax_t kMaxCsvBytes = 64u << 20;

/// What is wrong, and where: line and column are 1-based; column is the cell's index (0 when the
/// problem is the whole file, e.g. unreadable). what() is `FILE: line L, column C: expected …, found …`.
class CsvError : public std::runtime_error {
 public:
  CsvError(std::filesystem::path file, std::size_t line, std::size_t column, std::string expected,
           std::string found);
  const std::filesystem::path& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  /// "line 3, column 2: expected a finite number, found \"0abc\"" — what() without the file name.
  const std::string& detail() const { return detail_; }

 private:
  std::filesystem::path file_;
  std::size_t line_, column_;
  std::string detail_;
};

/// A CSV's columns by header ("t [s]" …), and the header in file order. Takes CRLF line ends, a
/// UTF-8 byte-order mark, blank lines, spaces around cells and a leading '+'.
struct CsvColumns {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
};

/// Reads `path`; throws CsvError for everything wrong with it (unreadable, larger than
/// `max_bytes`, no header, an empty or repeated header name, a row with too few or too many
/// cells, a cell that is not a finite number).
/// `non_finite`: Keep reads "nan" and "inf" as such — for a run's own CSVs, where a blow-up writes
/// them and a chart should draw what is finite — instead of refusing them as in measured data.
enum class NonFinite { Refuse, Keep };
CsvColumns read_csv_columns(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxCsvBytes,
                            NonFinite non_finite = NonFinite::Refuse);

/// The same for text already in memory; `name` is how errors name it.
CsvColumns parse_csv_columns(const std::string& text, const std::filesystem::path& name,
                             NonFinite non_finite = NonFinite::Refuse);

}  // namespace overtop::app
