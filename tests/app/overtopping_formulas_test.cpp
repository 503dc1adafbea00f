// The preset's `overtopping_formulas` block through the loader: values, defaults and each bad
// value's message.
#include "app/preset/overtopping_formulas.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

using nlohmann::json;

LoadResult load_with(const json& formulas) {
  std::ifstream in(std::filesystem::path(OVERTOP_SOURCE_DIR) / "tests/app/data/minimal.json");
  std::stringstream text;
  text << in.rdbuf();
  json doc = json::parse(text.str());
  if (!formulas.is_null()) doc["overtopping_formulas"] = formulas;
  return load_preset_text(doc.dump(2), "cases/x.json", {});
}

TEST(OvertoppingFormulas, AbsentMeansNothingGiven) {
  const LoadResult r = load_with(nullptr);
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_FALSE(r.preset->formulas.weggel.q0_star.has_value());
  EXPECT_FALSE(r.preset->formulas.weggel.alpha.has_value());
}

TEST(OvertoppingFormulas, WeggelValuesWithTheirSource) {
  const LoadResult r = load_with({{"weggel", {{"q0_star", 0.025}, {"alpha", 0.0765}, {"source", "SPM fig 7-25"}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_DOUBLE_EQ(*r.preset->formulas.weggel.q0_star, 0.025);
  EXPECT_DOUBLE_EQ(*r.preset->formulas.weggel.alpha, 0.0765);
  EXPECT_EQ(r.preset->formulas.weggel.source, "SPM fig 7-25");
  EXPECT_EQ(r.preset->resolved["overtopping_formulas"]["weggel"]["source"], "SPM fig 7-25");
}

TEST(OvertoppingFormulas, BadValuesAreRefused) {
  EXPECT_EQ(format_problems(load_with({{"weggel", {{"q0_star", -1}, {"source", "x"}}}}).problems),
            "cases/x.json: /overtopping_formulas/weggel/q0_star: expected a number > 0 (Weggel's Q*0, read from "
            "SPM 1984 figs 7-24..7-34), found -1\n");
  EXPECT_EQ(format_problems(load_with({{"weggel", {{"alpha", 0}, {"source", "x"}}}}).problems),
            "cases/x.json: /overtopping_formulas/weggel/alpha: expected a number > 0 (Weggel's alpha), found 0\n");
  EXPECT_EQ(format_problems(load_with({{"weggel", {{"q0_star", 0.02}}}}).problems),
            "cases/x.json: /overtopping_formulas/weggel/source: expected where Q*0 and alpha were read (e.g. \"SPM "
            "1984 fig 7-25, ds/H0' = 2, H0'/gT^2 = 0.002\"), found nothing\n");
  const std::string unknown = format_problems(load_with({{"weggel", {{"q0", 0.02}}}}).problems);
  EXPECT_NE(unknown.find("/overtopping_formulas/weggel/q0"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace overtop::app
