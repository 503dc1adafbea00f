// Every long operation stops on Ctrl-C (SIGINT) and SIGTERM within a second (issue 27 part 3):
// an ISPH pressure Poisson solve that would never converge (a huge max_iterations, a tolerance
// below rounding), and reading a preset that never arrives (a FIFO nobody writes) in `check`,
// `run` and `compare`. Exit codes 130 / 143; a run keeps complete files and a restart file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <thread>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;

// Seconds from the signal to the child's exit, and its exit code.
std::pair<double, int> signal_and_wait(const Child& child, int signal) {
  const auto t0 = Clock::now();
  kill(child.pid, signal);
  const int code = wait_exit(child);
  return {std::chrono::duration<double>(Clock::now() - t0).count(), code};
}

// Stopping within a second is the target; 2 s leaves room for a machine shared with other jobs
// (set before the runs; measured 0.15 s here on 2 busy cores).
constexpr double kStopSeconds = 2.0;

}  // namespace

TEST(InterruptE2E, NeverConvergingPoissonSolveStopsOnSignal) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path dir = fresh_dir("e2e_interrupt_ppe_" + std::to_string(signal));
    const Child child = start_overtop(
        {"run", kSource + "/cases/dam_break.json", "--quiet", "--out", "run", "--set", "dr0=0.0146", "--set",
         "solver.scheme=isph", "--set", "solver.ppe.max_iterations=1000000", "--set",
         "solver.ppe.tolerance=1e-300", "--set", "output.width=320", "--set", "output.height=180"},
        dir, dir / "overtop.log");
    // The t = 0 row is written before the first step; then the first solve never ends.
    const fs::path diag = dir / "run" / "diagnostics.csv";
    for (int i = 0; i < 400 && count_lines(diag) < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ASSERT_EQ(count_lines(diag), 2u) << read_text(dir / "overtop.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // well inside the solve
    const auto [seconds, code] = signal_and_wait(child, signal);
    const std::string log = read_text(dir / "overtop.log");
    EXPECT_EQ(code, 128 + signal) << log;
    EXPECT_LT(seconds, kStopSeconds) << log;
    EXPECT_NE(log.find("stopped during the pressure Poisson solve"), std::string::npos) << log;
    const auto summary = read_json(dir / "run" / "summary.json");
    EXPECT_EQ(summary["status"], "interrupted");
    EXPECT_EQ(summary["steps"], 0);
    EXPECT_EQ(count_lines(diag), 2u);  // the row written before is kept, complete
    EXPECT_FALSE(fs::exists(dir / "run" / "restart.bin"));  // mid-step: no restart file (run_case.cpp)
    EXPECT_EQ(ffprobe_frames(dir / "run" / "video.mp4"), 1);
  }
}

// A preset file that blocks its reader forever: check, run and compare all end on the signal,
// and nothing is written (no run folder).
TEST(InterruptE2E, ReadingAPresetStopsOnSignal) {
  const fs::path dir = fresh_dir("e2e_interrupt_read");
  const fs::path fifo = dir / "never.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const std::vector<std::vector<std::string>> commands{
      {"check", kSource + "/cases/dam_break.json", fifo.string()},
      {"run", fifo.string(), "--quiet"},
      {"compare", fifo.string(), "--quiet"},
  };
  for (const auto& args : commands)
    for (const int signal : {SIGINT, SIGTERM}) {
      const Child child = start_overtop(args, dir, dir / "overtop.log");
      std::this_thread::sleep_for(std::chrono::milliseconds(700));  // blocked in open() by now
      const auto [seconds, code] = signal_and_wait(child, signal);
      EXPECT_EQ(code, 128 + signal) << args[0] << ": " << read_text(dir / "overtop.log");
      EXPECT_LT(seconds, kStopSeconds) << args[0];
      EXPECT_FALSE(fs::exists(dir / "out")) << args[0];
    }
}
