#pragma once
// The app tests' preset: tests/app/data/minimal.json with a JSON merge patch (RFC 7386: objects
// merge, arrays are replaced) and `--set` overrides, loaded as if it were cases/x.json, so that
// each test states only what it changes.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/preset_loader.h"

namespace overtop::test {

inline app::LoadResult load_patched(const nlohmann::json& patch, const std::vector<std::string>& sets = {}) {
  std::ifstream in(std::filesystem::path(OVERTOP_SOURCE_DIR) / "tests/app/data/minimal.json");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc = nlohmann::json::parse(text.str());
  doc.merge_patch(patch);
  return app::load_preset_text(doc.dump(2), "cases/x.json", sets);
}

}  // namespace overtop::test
