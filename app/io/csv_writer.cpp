#include "app/io/csv_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace overtop::app {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header)
    : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(errno));
  for (std::size_t i = 0; i < header.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", header[i].c_str());
  std::fputc('\n', file_);
  std::fflush(file_);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(file_, "%s%.9g", i ? "," : "", values[i]);
  std::fputc('\n', file_);
  // One flush per row: rows are written at output instants only, and a killed run keeps them.
  if (std::fflush(file_) != 0) throw std::runtime_error("cannot write '" + path_.string() + "'");
}

}  // namespace overtop::app
