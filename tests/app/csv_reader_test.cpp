// The one CSV reader (reference series, paddle files, the run folder's own CSVs): every malformed
// file is refused with its line and column, never read as other numbers; and the preset loader
// passes that place on at the key that names the file.
#include "app/io/csv_reader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "csv_reader" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct Malformed {
  const char* text;
  std::size_t line, column;
  const char* detail;  // the whole of CsvError::detail()
};

TEST(CsvReader, EveryMalformedFileIsRefusedWithItsLineAndColumn) {
  const Malformed cases[] = {
      {"t [s],eta [m]\n0,1\n0.1\n0.2,3\n", 3, 2, "line 3, column 2: expected 2 cells as in the header, found 1"},
      {"t [s],eta [m]\n0,1,2\n", 2, 3, "line 2, column 3: expected 2 cells as in the header, found 3"},
      {"t [s],eta [m],t [s]\n0,1,2\n", 1, 3,
       "line 1, column 3: expected a column name distinct from the others (column 1 is already \"t [s]\"), "
       "found \"t [s]\""},
      {"t [s],,eta\n", 1, 2, "line 1, column 2: expected a column name in the header, found an empty cell"},
      {"t,v\n0,1\n1,0abc\n", 3, 2, "line 3, column 2: expected a finite number (\"v\"), found \"0abc\""},
      {"t,v\n0,1.5.2\n", 2, 2, "line 2, column 2: expected a finite number (\"v\"), found \"1.5.2\""},
      {"t,v\n,1\n", 2, 1, "line 2, column 1: expected a finite number (\"t\"), found an empty cell"},
      {"t,v\n0,nan\n", 2, 2, "line 2, column 2: expected a finite number (\"v\"), found \"nan\""},
      {"t,v\n0,1\r\ninf,1\r\n", 3, 1, "line 3, column 1: expected a finite number (\"t\"), found \"inf\""},
      {"t,v\n0,-Infinity\n", 2, 2, "line 2, column 2: expected a finite number (\"v\"), found \"-Infinity\""},
      {"t,v\n0,1e400\n", 2, 2,
       "line 2, column 2: expected a finite number (\"v\"), found \"1e400\" (out of the range of a double)"},
      {"t,v\n0x10,1\n", 2, 1, "line 2, column 1: expected a finite number (\"t\"), found \"0x10\""},
      {"t,v\n0,++1\n", 2, 2, "line 2, column 2: expected a finite number (\"v\"), found \"++1\""},
      {"\n\n", 1, 0, "line 1: expected a header line of column names, found an empty file"},
  };
  for (const Malformed& c : cases) {
    try {
      parse_csv_columns(c.text, "ref.csv");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const CsvError& e) {
      EXPECT_EQ(e.file(), "ref.csv") << c.text;
      EXPECT_EQ(e.line(), c.line) << c.text;
      EXPECT_EQ(e.column(), c.column) << c.text;
      EXPECT_EQ(e.detail(), c.detail);
      EXPECT_EQ(std::string(e.what()), std::string("ref.csv: ") + c.detail);
    }
  }
}

TEST(CsvReader, TakesWhatSpreadsheetsAndWindowsWrite) {
  // Byte-order mark, CRLF, blank lines, spaces around cells, a leading '+', exponents.
  const CsvColumns t = parse_csv_columns("\xEF\xBB\xBFt [s], eta [m]\r\n\r\n0, +1.5\r\n 1e-1 ,-2E2\r\n\n", "x.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"t [s]", "eta [m]"}));
  EXPECT_EQ(t.columns.at("t [s]"), (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(t.columns.at("eta [m]"), (std::vector<double>{1.5, -200.0}));
  EXPECT_EQ(t.rows(), 2u);
}

TEST(CsvReader, RefusesFilesPastTheSizeLimitAndUnreadableOnes) {
  // /dev/zero never ends: reading must stop at the limit (the default 64 MiB or one given), not
  // fill memory.
  EXPECT_EQ(kMaxCsvBytes, 64u << 20);
  const auto start = std::chrono::steady_clock::now();
  try {
    read_csv_columns("/dev/zero", 1u << 20);
    ADD_FAILURE() << "read /dev/zero";
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: expected a file of at most 1048576 bytes, found a larger one");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));

  const fs::path dir = scratch();
  const fs::path big = write(dir / "big.csv", "t,v\n0,1\n1,2\n");
  EXPECT_THROW(read_csv_columns(big, 8), CsvError);
  EXPECT_EQ(read_csv_columns(big, 12).rows(), 2u);
  for (const fs::path& p : {dir / "missing.csv", dir}) {
    try {
      read_csv_columns(p);
      ADD_FAILURE() << p;
    } catch (const CsvError& e) {
      EXPECT_EQ(e.line(), 0u);
      EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": expected a", 0), 0u) << e.what();
    }
  }
}

// A preset with a reference CSV and a paddle file in `dir`; both CSVs given.
std::string waves_preset(const fs::path& paddle, const fs::path& reference) {
  nlohmann::json doc = {
      {"name", "paddle"},
      {"dr0", 0.01},
      {"duration", 0.1},
      {"domain", {{"min", {-0.05, -0.05}}, {"max", {1.05, 0.3}}}},
      {"walls", {{{"points", {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.3}}}}}},
      {"fluid", {{{"box", {{"min", {0.0, 0.0}}, {"max", {1.0, 0.1}}}}}}},
      {"waves", {{"type", "file"}, {"depth", 0.1}, {"paddle_x", 0.0}, {"file", paddle.string()}}},
      {"probes",
       {{{"name", "g"},
         {"type", "wave_gauge"},
         {"x", 0.5},
         {"reference", {{"file", reference.string()}, {"time_column", "t"}, {"value_column", "v"}}}}}}};
  return doc.dump(2);
}

TEST(CsvReader, PresetProblemsNameTheKeyTheCsvFileAndItsLineAndColumn) {
  const fs::path dir = scratch();
  const fs::path good_paddle = write(dir / "paddle.csv", "t [s],x [m]\n0,0\n0.05,0.001\n0.1,0\n");
  const fs::path good_reference = write(dir / "ref.csv", "t,v\n0,0\n1,2\n");
  const LoadResult ok = load_preset_text(waves_preset(good_paddle, good_reference), "p.json", {});
  ASSERT_TRUE(ok.ok()) << format_problems(ok.problems);
  EXPECT_EQ(ok.preset->spec.waves.file_displacement, (std::vector<double>{0.0, 0.001, 0.0}));

  struct Bad {
    std::string paddle, reference;  // empty: the good one
    std::string problems;
  };
  const std::string paddle_key = "p.json: /waves/file: expected a CSV file of two columns (time [s], displacement [m]) "
                                 "relative to the preset, found ";
  const std::string reference_key =
      "p.json: /probes/0/reference/file: expected a readable CSV file of numbers relative to the preset, found ";
  const Bad cases[] = {
      {"t,x\n0,0\n0.05\n0.1,0\n", "",
       paddle_key + "\"PADDLE\" (line 3, column 2: expected 2 cells as in the header, found 1)\n"},
      {"t,x\n0,0\n0.05,0abc\n", "",
       paddle_key + "\"PADDLE\" (line 3, column 2: expected a finite number (\"x\"), found \"0abc\")\n"},
      {"t,x,y\n0,0,0\n", "", paddle_key + "\"PADDLE\" (3 columns)\n"},
      {"", "t,v,v\n0,1,2\n",
       reference_key + "\"REFERENCE\" (line 1, column 3: expected a column name distinct from the others (column 2 "
                       "is already \"v\"), found \"v\")\n"},
      {"", "t,v\n0,1\n1,inf\n",
       reference_key + "\"REFERENCE\" (line 3, column 2: expected a finite number (\"v\"), found \"inf\")\n"},
      {"t,x\n0,0\n1,nan\n", "t,v\n0\n",
       reference_key + "\"REFERENCE\" (line 2, column 2: expected 2 cells as in the header, found 1)\n" + paddle_key +
           "\"PADDLE\" (line 3, column 2: expected a finite number (\"x\"), found \"nan\")\n"},
  };
  int n = 0;
  for (const Bad& c : cases) {
    const fs::path paddle = c.paddle.empty() ? good_paddle : write(dir / ("paddle" + std::to_string(n) + ".csv"), c.paddle);
    const fs::path reference =
        c.reference.empty() ? good_reference : write(dir / ("ref" + std::to_string(n) + ".csv"), c.reference);
    ++n;
    std::string expected = c.problems;
    for (const auto& [word, path] : {std::pair{"PADDLE", paddle}, std::pair{"REFERENCE", reference}})
      for (std::size_t at; (at = expected.find(word)) != std::string::npos;) expected.replace(at, std::string(word).size(), path.string());
    EXPECT_EQ(format_problems(load_preset_text(waves_preset(paddle, reference), "p.json", {}).problems), expected);
  }
}

}  // namespace
}  // namespace overtop::app
