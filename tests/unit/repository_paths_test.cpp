// The repository stands alone: a user's clone has nothing beside it, so no tracked file may
// name a folder outside the checkout (the project's own machines keep a data folder next to
// it) or an absolute path of a build machine. Data a test or preset needs lives in tests/data
// or cases/data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Built from pieces so that this file does not match itself.
const std::string kSibling = std::string("..") + "/shared";
const std::vector<std::string> kOutsideAnywhere = {kSibling, std::string("shared") + "/reference"};
// Absolute paths of a build machine; docs may quote a command run there, code may not.
const std::vector<std::string> kMachinePaths = {"/" + std::string("work/"), "/" + std::string("home/"),
                                                "/" + std::string("root/"), "/" + std::string("tmp/"),
                                                "/" + std::string("Users/")};

bool is_build_tree(const fs::path& dir) {
  const std::string name = dir.filename().string();
  return name == ".git" || name.rfind("build", 0) == 0 || fs::exists(dir / "CMakeCache.txt");
}

bool is_code(const fs::path& file) {
  static const std::set<std::string> kExt = {".cpp", ".h", ".c", ".cmake", ".json", ".sh", ".py", ".txt"};
  const std::string top = file.begin()->string();
  return kExt.count(file.extension().string()) || top == ".ci" || top == "scripts";
}

bool is_text(const fs::path& file) { return is_code(file) || file.extension() == ".md"; }

std::vector<std::string> offending_lines(const fs::path& root) {
  std::vector<std::string> found;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory()) {
      if (is_build_tree(it->path())) it.disable_recursion_pending();
      continue;
    }
    const fs::path rel = fs::relative(it->path(), root);
    if (!it->is_regular_file() || !is_text(rel)) continue;
    std::vector<std::string> patterns = kOutsideAnywhere;
    if (is_code(rel)) patterns.insert(patterns.end(), kMachinePaths.begin(), kMachinePaths.end());
    std::ifstream in(it->path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      for (const std::string& p : patterns)
        if (line.find(p) != std::string::npos) {
          found.push_back(rel.string() + ":" + std::to_string(n) + ": " + p);
          break;  // one report per line
        }
  }
  return found;
}

TEST(RepositoryPaths, NoFileNamesAPathOutsideTheCheckout) {
  const std::vector<std::string> found = offending_lines(OVERTOP_SOURCE_DIR);
  std::ostringstream list;
  for (const std::string& f : found) list << "\n  " << f;
  EXPECT_TRUE(found.empty()) << "files that name a path outside the repository:" << list.str();
}

// The guard must see what it guards: a planted file is reported, with its line.
TEST(RepositoryPaths, GuardReportsAPlantedPath) {
  const fs::path root = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "repository_paths";
  fs::remove_all(root);
  fs::create_directories(root / "cases");
  fs::create_directories(root / "docs");
  fs::create_directories(root / "build-x");
  std::ofstream(root / "cases" / "p.json") << "{\n  \"file\": \"" << kSibling << "/reference/a.csv\"\n}\n";
  std::ofstream(root / "docs" / "run.md") << "ran /" << "tmp/x/overtop here\n";  // docs may quote one
  std::ofstream(root / "cases" / "q.json") << "{\"f\": \"/" << "home/me/a.csv\"}\n";
  std::ofstream(root / "build-x" / "gen.h") << kSibling << "\n";  // a build tree is not the project
  const std::vector<std::string> found = offending_lines(root);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].rfind("cases/", 0), 0u) << found[0];
  EXPECT_EQ(found[1].rfind("cases/", 0), 0u) << found[1];
}

}  // namespace
