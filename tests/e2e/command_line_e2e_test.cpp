// The command line as a new user meets it: every bad command line exits 2 (README), names the
// flag or word that is wrong, and writes nothing; bad input files are refused by `check` and
// `run` with exit 2 and their place; --version; SIGTERM exits 143 with complete files.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/support/process.h"
#include "tests/support/run_support.h"

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;
const std::string kDamBreak = kSource + "/cases/dam_break.json";

struct Refused {
  std::vector<std::string> args;
  std::string says;  // the start of the one line on stderr
};

TEST(CommandLineE2E, EveryBadCommandLineExitsTwoNamingWhatIsWrong) {
  const fs::path dir = fresh_dir("e2e_cli");
  const std::string help = "; see overtop --help\n";
  const Refused cases[] = {
      {{}, "overtop: A subcommand is required" + help},
      {{"rn", kDamBreak}, "overtop: unknown command \"rn\"; expected one of run, check, compare, gui (did you mean run?)" + help},
      {{"run"}, "overtop: preset is required" + help},
      {{"run", kDamBreak, "--bogus"}, "overtop: The following argument was not expected: --bogus" + help},
      {{"run", kDamBreak, "--threads", "0"}, "overtop: --threads: Value 0 not in range 1 to 256" + help},
      {{"compare", kDamBreak, "--nu-s", "0,1", "--sweep", "solver.cfl=0.1,0.2"}, "overtop: --nu-s excludes --sweep" + help},
  };
  for (const Refused& c : cases) {
    std::string out;
    EXPECT_EQ(run_overtop(c.args, dir, &out), 2) << out;
    EXPECT_EQ(out, c.says);
  }
  EXPECT_FALSE(fs::exists(dir / "out"));  // nothing ran
}

TEST(CommandLineE2E, VersionAndHelpExitZero) {
  const fs::path dir = fresh_dir("e2e_version");
  std::string out;
  EXPECT_EQ(run_overtop({"--version"}, dir, &out), 0);
  EXPECT_EQ(out.rfind("overtop 0.", 0), 0u) << out;
  EXPECT_EQ(run_overtop({"run", "--help"}, dir, &out), 0);
  EXPECT_NE(out.find("--overwrite"), std::string::npos) << out;
}

TEST(CommandLineE2E, BadInputFilesAreRefusedByCheckAndRunWithTheirPlace) {
  const fs::path dir = fresh_dir("e2e_bad_files");
  std::ofstream(dir / "ref.csv") << "t,v\n0,1\n0.1\n";
  std::ofstream(dir / "ref_text.csv") << "t,v\n0,1\n0.1,0abc\n";
  // A preset with a key given twice, one with a short-rowed reference CSV, one with a 0abc cell.
  std::string dam = read_text(kDamBreak);
  std::ofstream(dir / "twice.json") << "{\"dr0\": 0.02," << dam.substr(dam.find('{') + 1);
  nlohmann::json doc = nlohmann::json::parse(dam);
  doc["probes"][0]["reference"] = {{"file", "ref.csv"}, {"time_column", "t"}, {"value_column", "v"}};
  std::ofstream(dir / "short_row.json") << doc.dump(2);
  doc["probes"][0]["reference"]["file"] = "ref_text.csv";
  std::ofstream(dir / "text_cell.json") << doc.dump(2);
  const Refused cases[] = {
      {{"twice.json"}, "twice.json: /dr0: expected each key once in an object, found \"dr0\" a second time"},
      {{"short_row.json"}, "short_row.json: /probes/0/reference/file: expected a readable CSV file of numbers "
                           "relative to the preset, found \"ref.csv\" (line 3, column 2: expected 2 cells"},
      {{"text_cell.json"}, "text_cell.json: /probes/0/reference/file: expected a readable CSV file of numbers "
                           "relative to the preset, found \"ref_text.csv\" (line 3, column 2: expected a finite "
                           "number (\"v\"), found \"0abc\")"},
      {{kDamBreak, "--set", "dr0=1e400"}, "--set: /dr0: expected a number within the range of a double"},
      {{kDamBreak, "--set", "duration=1e300"}, "--set: /duration: expected at most 1e+06 output instants"},
  };
  for (const Refused& c : cases)
    for (const std::string command : {"check", "run"}) {
      // run loads through the same code as check: once is enough to see it refuses too.
      if (command == "run" && &c != &cases[0]) continue;
      std::vector<std::string> args{command};
      args.insert(args.end(), c.args.begin(), c.args.end());
      std::string out;
      EXPECT_EQ(run_overtop(args, dir, &out), 2) << command << ": " << out;
      EXPECT_EQ(out.rfind(c.says, 0), 0u) << command << ": " << out;
    }
  EXPECT_FALSE(fs::exists(dir / "out"));  // refused before anything was written
}

TEST(CommandLineE2E, SigtermStopsARunWithExitCode143AndCompleteFiles) {
  const fs::path dir = fresh_dir("e2e_sigterm");
  const Child child = start_overtop({"run", kDamBreak, "--quiet", "--out", "run", "--set", "dr0=0.0073", "--set",
                                     "duration=5", "--set", "output.width=320", "--set", "output.height=180"},
                                    dir, dir / "overtop.log");
  const fs::path diag = dir / "run" / "diagnostics.csv";
  for (int i = 0; i < 600 && count_lines(diag) < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_GE(count_lines(diag), 3u) << read_text(dir / "overtop.log");
  kill(child.pid, SIGTERM);
  EXPECT_EQ(wait_exit(child), 143) << read_text(dir / "overtop.log");
  EXPECT_EQ(read_json(dir / "run" / "summary.json")["status"], "interrupted");
  const Table d = read_csv(diag);  // the strict reader: every row complete
  EXPECT_GE(d.rows(), 2u);
  EXPECT_EQ(read_csv(dir / "run" / "probes" / "front.csv").rows(), d.rows());
}

}  // namespace
