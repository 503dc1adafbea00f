#include "app/io/csv_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace overtop::app {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(errno));
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) line += (i ? "," : "") + header[i];
  append(line + "\n");
}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::int64_t bytes) : path_(path), complete_bytes_(bytes) {
  auto fail = [&](const std::string& reason) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot continue '" + path.string() + "': " + reason);
  };
  fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) fail(std::strerror(errno));
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) fail(std::strerror(errno));
  if (end < bytes)
    fail("it holds " + std::to_string(end) + " bytes, the restart file expects at least " + std::to_string(bytes));
  if (::ftruncate(fd_, bytes) != 0 || ::lseek(fd_, bytes, SEEK_SET) != bytes) fail(std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::string line;
  char cell[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(cell, sizeof cell, "%s%.9g", i ? "," : "", values[i]);
    line += cell;
  }
  // One write per row: rows are written at output instants only, and a killed run keeps them.
  append(line + "\n");
}

void CsvWriter::append(const std::string& line) {
  for (std::size_t done = 0; done < line.size();) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;  // Ctrl-C arrives as a signal: finish the line
    if (n <= 0) {
      const std::string reason = std::strerror(n < 0 ? errno : EIO);
      // A part of the line may have gone out: cut it off, so the file ends on a complete row.
      if (::ftruncate(fd_, complete_bytes_) == 0) ::lseek(fd_, complete_bytes_, SEEK_SET);
      throw std::runtime_error("cannot write '" + path_.string() + "': " + reason);
    }
    done += static_cast<std::size_t>(n);
  }
  complete_bytes_ += static_cast<std::int64_t>(line.size());
}

}  // namespace overtop::app
