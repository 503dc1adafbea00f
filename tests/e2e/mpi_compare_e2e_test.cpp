// `mpirun -np 2 overtop compare …` as a user on a cluster runs it (here both ranks on this
// machine): a 4-member sweep spread over 2 ranks gives each member the CSVs of the one-process
// compare byte for byte, a tiled compare.mp4 and a report that names the ranks; a member that
// fails is reported as failed while the others complete.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

#ifdef OVERTOP_HAS_MPI

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;
constexpr int kInstants = 16;  // t = 0 … 0.3 s every 0.02 s (fps 25, playback 0.5)

// The CI-sized still water of compare_e2e_test.cpp, half as long.
std::vector<std::string> tiny_still_water(std::vector<std::string> extra) {
  std::vector<std::string> args{"compare", kSource + "/cases/still_water.json", "--quiet",
                                "--set", "dr0=0.02", "--set", "duration=0.3",
                                "--set", "metrics.noise_window_start=0.1",
                                "--set", "output.width=640", "--set", "output.height=360"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::string quoted(const std::string& s) {
  std::string q = "'";  // += rather than "'" + s: GCC 12 -Wrestrict false positive (bug 105329)
  q += s;
  q += "'";
  return q;
}

// `mpirun -np ranks overtop ARGS` in `dir`; its exit code, its output in *output.
int mpirun_overtop(int ranks, const std::vector<std::string>& args, const fs::path& dir, std::string* output) {
  // Unbound: a rank pinned to a core that other jobs on this machine keep busy runs several
  // times slower (measured: 212 s bound against 29 s unbound, docs/performance.md).
  std::string cmd = "cd " + quoted(dir.string()) + " && mpirun --oversubscribe --bind-to none -np " + std::to_string(ranks);
  if (geteuid() == 0) cmd += " --allow-run-as-root";
  cmd += " " + quoted(OVERTOP_BINARY);
  for (const std::string& a : args) cmd += " " + quoted(a);
  cmd += " > mpirun.log 2>&1";
  const int status = std::system(cmd.c_str());
  *output = read_text(dir / "mpirun.log");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool have_mpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }

}  // namespace

TEST(MpiCompareE2E, SweepOnTwoRanksGivesTheOneProcessNumbersAndATiledVideo) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path dir = scratch_dir("mpi_compare_sweep");
  fs::create_directories(dir);
  const std::vector<std::string> sweep{"--nu-s", "0,0.0005,0.001,0.002"};
  std::string out;
  std::vector<std::string> spread = tiny_still_water(sweep);
  spread.insert(spread.end(), {"--out", "spread"});
  ASSERT_EQ(mpirun_overtop(2, spread, dir, &out), 0) << out;
  std::vector<std::string> alone = tiny_still_water(sweep);
  alone.insert(alone.end(), {"--out", "alone", "--set", "output.video=false"});
  ASSERT_EQ(run_overtop(alone, dir, &out), 0) << out;

  const nlohmann::json report = read_json(dir / "spread" / "report.json");
  EXPECT_EQ(report["ranks"], 2);
  EXPECT_EQ(report["status"], "completed");
  ASSERT_EQ(report["members"].size(), 4u);
  for (const auto& m : report["members"]) {
    EXPECT_EQ(m["status"], "completed") << m.dump();
    const std::string folder = m["folder"];
    for (const char* f : {"diagnostics.csv", "probes/bed_pressure.csv"}) {
      const std::string a = read_text(dir / "spread" / folder / f), b = read_text(dir / "alone" / folder / f);
      EXPECT_FALSE(a.empty()) << folder << "/" << f;
      EXPECT_EQ(a, b) << folder << "/" << f << " differs between 2 ranks and one process";
    }
  }
  EXPECT_EQ(ffprobe_frames(dir / "spread" / "compare.mp4"), kInstants);
  EXPECT_TRUE(fs::exists(dir / "spread" / "charts"));
  EXPECT_NE(read_text(dir / "spread" / "report.md").find("spread over 2 MPI ranks"), std::string::npos);
}

TEST(MpiCompareE2E, AFailedMemberIsReportedAndTheOthersComplete) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path dir = scratch_dir("mpi_compare_failed_member");
  fs::create_directories(dir);
  // ISPH with one iteration allowed: the second member's pressure solve cannot converge at its
  // first step, which no check before the run can know.
  std::string out;
  std::vector<std::string> args = tiny_still_water({"--set", "solver.scheme=isph", "--set", "output.video=false",
                                                    "--sweep", "solver.ppe.max_iterations=500,1,400", "--out", "cmp"});
  EXPECT_EQ(mpirun_overtop(2, args, dir, &out), 1) << out;
  const nlohmann::json report = read_json(dir / "cmp" / "report.json");
  EXPECT_EQ(report["status"], "failed");
  ASSERT_EQ(report["members"].size(), 3u);
  EXPECT_EQ(report["members"][0]["status"], "completed");
  EXPECT_EQ(report["members"][1]["status"], "failed");
  EXPECT_NE(report["members"][1].value("message", "").find("did not converge"), std::string::npos)
      << report["members"][1].dump();
  EXPECT_EQ(report["members"][2]["status"], "completed");
  EXPECT_FALSE(read_text(dir / "cmp" / report["members"][2]["folder"].get<std::string>() / "diagnostics.csv").empty());
}

#endif  // OVERTOP_HAS_MPI
