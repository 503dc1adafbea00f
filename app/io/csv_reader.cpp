#include "app/io/csv_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

namespace overtop::app {

namespace fs = std::filesystem;

namespace {

// "line 3, column 2: expected …, found …" (no place when the problem is the whole file).
std::string detail_text(std::size_t line, std::size_t column, const std::string& expected, const std::string& found) {
  std::string at;
  if (line > 0) at = column == 0 ? fmt::format("line {}: ", line) : fmt::format("line {}, column {}: ", line, column);
  return at + "expected " + expected + ", found " + found;
}

// A cell as messages show it: quoted, control bytes as '?', cut when long (binary junk stays one line).
std::string cell_text(std::string_view cell) {
  constexpr std::size_t kMaxChars = 40;
  std::string text = "\"";
  for (std::size_t i = 0; i < cell.size() && i < kMaxChars; ++i) {
    const unsigned char c = static_cast<unsigned char>(cell[i]);
    text += (c < 0x20 || c == 0x7f) ? '?' : cell[i];
  }
  text += cell.size() > kMaxChars ? "...\"" : "\"";
  return text;
}

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// The whole file, refused past `max_bytes`: read in chunks since a device or pipe has no size.
std::string read_limited(const fs::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw CsvError(path, 0, 0, "a CSV file", "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path, 0, 0, "a readable CSV file", std::strerror(errno));
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw CsvError(path, 0, 0, fmt::format("a file of at most {} bytes", max_bytes), "a larger one");
  }
  if (in.bad()) throw CsvError(path, 0, 0, "a readable CSV file", std::strerror(errno));
  return text;
}

}  // namespace

CsvError::CsvError(fs::path file, std::size_t line, std::size_t column, std::string expected, std::string found)
    : std::runtime_error(file.string() + ": " + detail_text(line, column, expected, found)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      detail_(detail_text(line, column, expected, found)) {}

CsvColumns parse_csv_columns(const std::string& text, const fs::path& name, NonFinite non_finite) {
  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // byte-order mark from spreadsheets
  CsvColumns t;
  std::vector<std::vector<double>*> by_index;  // header order → its column
  for (std::size_t line_no = 1; !rest.empty(); ++line_no) {
    const std::size_t newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // files written on Windows
    if (trim(line).empty()) continue;
    const std::vector<std::string_view> cells = split(line);
    if (t.header.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string name_c(cells[c]);
        if (name_c.empty()) throw CsvError(name, line_no, c + 1, "a column name in the header", "an empty cell");
        if (t.columns.count(name_c)) {
          std::size_t first = 0;
          while (t.header[first] != name_c) ++first;
          throw CsvError(name, line_no, c + 1,
                         fmt::format("a column name distinct from the others (column {} is already {})", first + 1,
                                     cell_text(name_c)),
                         cell_text(name_c));
        }
        t.header.push_back(name_c);
        by_index.push_back(&t.columns[name_c]);
      }
      continue;
    }
    if (cells.size() != t.header.size())
      throw CsvError(name, line_no, std::min(cells.size(), t.header.size()) + 1,
                     fmt::format("{} cells as in the header", t.header.size()), fmt::format("{}", cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::string_view cell = cells[c];
      // from_chars takes no '+', which spreadsheets and printf("%+g") write.
      if (cell.size() > 1 && cell[0] == '+' && cell[1] != '-' && cell[1] != '+') cell.remove_prefix(1);
      double v = 0.0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      const std::string expected = fmt::format("a finite number ({})", cell_text(t.header[c]));
      if (cells[c].empty()) throw CsvError(name, line_no, c + 1, expected, "an empty cell");
      if (ec == std::errc::result_out_of_range)
        throw CsvError(name, line_no, c + 1, expected, cell_text(cells[c]) + " (out of the range of a double)");
      if (ec != std::errc() || end != cell.data() + cell.size() || (!std::isfinite(v) && non_finite == NonFinite::Refuse))
        throw CsvError(name, line_no, c + 1, expected, cell_text(cells[c]));
      by_index[c]->push_back(v);
    }
  }
  if (t.header.empty()) throw CsvError(name, 1, 0, "a header line of column names", "an empty file");
  return t;
}

CsvColumns read_csv_columns(const fs::path& path, std::uintmax_t max_bytes, NonFinite non_finite) {
  return parse_csv_columns(read_limited(path, max_bytes), path, non_finite);
}

}  // namespace overtop::app
