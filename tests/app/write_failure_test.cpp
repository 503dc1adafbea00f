// Writes that fail say which file and why, and leave what was written before intact: CSV rows
// up to the last complete one, and whole-or-nothing JSON/Markdown files.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/io/atomic_file.h"
#include "app/io/csv_reader.h"
#include "app/io/csv_writer.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "write_failure" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

TEST(WriteFailure, AFullDiskIsNamedWithItsReason) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  try {
    CsvWriter w("/dev/full", {"t [s]", "eta [m]"});
    ADD_FAILURE() << "wrote to /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '/dev/full': No space left on device");
  }
  const fs::path dir = scratch();
  try {
    write_file_atomically(dir / "no" / "such" / "summary.json", "{}\n");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write '" + (dir / "no/such/summary.json").string() + "': No such file or directory (open)");
  }
}

// In a child process under a file-size limit (EFBIG, like a quota): rows past it fail.
TEST(WriteFailure, ACsvKeepsEveryCompleteRowWrittenBeforeTheFailure) {
  const fs::path file = scratch() / "series.csv";
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // else the kernel kills at the limit instead of failing the write
    const rlimit limit{100, 100};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      CsvWriter w(file, {"t [s]", "v [m]"});  // 13 bytes
      for (int i = 0; i < 100; ++i) w.row({0.001 * i, 123.456789 * i});
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()) == "cannot write '" + file.string() + "': File too large" ? 3 : 4);
    }
    _exit(5);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const CsvColumns csv = read_csv_columns(file);  // strict: a cut row would be refused
  EXPECT_GE(csv.rows(), 3u);
  EXPECT_LE(fs::file_size(file), 100u);
  EXPECT_EQ(read(file).back(), '\n');
}

TEST(WriteFailure, AnAtomicFileIsTheOldOneOrTheNewOneWhole) {
  const fs::path dir = scratch();
  const fs::path summary = dir / "summary.json";
  write_file_atomically(summary, "{\"status\": \"completed\"}\n");
  EXPECT_EQ(read(summary), "{\"status\": \"completed\"}\n");
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64, 64};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(summary, std::string(1000, ' ') + "{}\n");
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()) == "cannot write '" + summary.string() + "': File too large (write)" ? 3 : 4);
    }
    _exit(5);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(read(summary), "{\"status\": \"completed\"}\n");  // untouched
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
}

}  // namespace
}  // namespace overtop::app
