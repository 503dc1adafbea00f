// The dependency arrows of DESIGN §1, checked on the sources: app → render → solver → coastal,
// app → coastal, and nothing back. coastal/ is the standard library only, and the solver knows
// no JSON and no GL. An include that breaks an arrow fails here with its file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Rule {
  std::string folder;                  // sources under it...
  std::vector<std::string> forbidden;  // ...may not include a header starting with these
};

const std::vector<Rule> kRules = {
    {"coastal", {"solver/", "render/", "app/", "nlohmann/", "Eigen/", "GL/", "imgui", "libav", "omp.h"}},
    {"solver", {"render/", "app/", "nlohmann/", "GL/", "imgui", "libav", "CLI/", "stb"}},
    {"render", {"app/", "nlohmann/", "CLI/"}},
};

std::vector<std::string> broken_arrows(const fs::path& root, const Rule& rule) {
  static const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / rule.folder)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    std::ifstream in(entry.path());
    std::string line;
    std::smatch m;
    for (int n = 1; std::getline(in, line); ++n) {
      if (!std::regex_search(line, m, include)) continue;
      for (const std::string& f : rule.forbidden)
        if (m[1].str().rfind(f, 0) == 0)
          found.push_back(fs::relative(entry.path(), root).string() + ":" + std::to_string(n) + ": " + m[1].str());
    }
  }
  return found;
}

TEST(Layering, NoIncludeRunsAgainstTheArrows) {
  for (const Rule& rule : kRules) {
    const std::vector<std::string> found = broken_arrows(OVERTOP_SOURCE_DIR, rule);
    std::ostringstream list;
    for (const std::string& f : found) list << "\n  " << f;
    EXPECT_TRUE(found.empty()) << rule.folder << "/ includes what it may not:" << list.str();
  }
}

TEST(Layering, ScanSeesAnIncludeAgainstTheArrows) {
  const fs::path root = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "layering";
  fs::remove_all(root);
  fs::create_directories(root / "solver" / "probes");
  std::ofstream(root / "solver" / "probes" / "x.cpp") << "#include <cmath>\n  #include \"render/frame.h\"\n";
  std::ofstream(root / "solver" / "y.h") << "#include \"solver/types.h\"\n";
  const std::vector<std::string> found = broken_arrows(root, kRules[1]);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], "solver/probes/x.cpp:2: render/frame.h");
}

}  // namespace
