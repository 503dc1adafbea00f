// The `structure` preset block as the user sees it: read into StructureSpec, laid as a wall,
// and each class of bad input refused with the exact line (unknown key, wrong type, missing key,
// out-of-range value, impossible geometry, --set path).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/preset/preset_loader.h"
#include "solver/structure.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A flume 3.3 m long with a vertical seawall at x = 2 m, crest 0.05 m above 0.2 m of water.
json seawall() {
  return json::parse(R"({
    "name": "wall", "dr0": 0.02, "duration": 0.1,
    "domain": {"min": [-0.1, -0.15], "max": [3.3, 0.6]},
    "walls": [{"points": [[0, 0.6], [0, 0], [2.0, 0]]}],
    "structure": {"type": "vertical", "toe_x": 2.0, "bed_level": 0.0, "crest_height": 0.05,
                  "crest_width": 0.1, "basin_floor": -0.05, "basin_length": 0.6},
    "fluid": [{"box": {"min": [0, 0], "max": [2.0, 0.2]}}],
    "probes": [{"name": "q", "type": "overtopping_gate"}]
  })");
}

LoadResult load(const json& doc, const std::vector<std::string>& sets = {}) {
  return load_preset_text(doc.dump(2), "cases/x.json", sets);
}

std::string problems(const json& patch, const std::vector<std::string>& sets = {}) {
  json doc = seawall();
  doc.merge_patch(patch);
  return format_problems(load(doc, sets).problems);
}

TEST(StructurePreset, ReadsTheBlockAndPutsTheGateOnTheCrest) {
  LoadResult r = load(seawall());
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  const solver::CaseSpec& spec = r.preset->spec;
  ASSERT_TRUE(spec.structure.has_value());
  EXPECT_EQ(spec.structure->kind, solver::StructureKind::VerticalWall);
  EXPECT_DOUBLE_EQ(spec.structure->still_water_level, 0.2);  // from the fluid, when not given
  EXPECT_DOUBLE_EQ(spec.probes[0].x, 2.1);                    // the crest's landward edge
  EXPECT_DOUBLE_EQ(r.preset->resolved["probes"][0]["x"].get<double>(), 2.1);
  EXPECT_DOUBLE_EQ(r.preset->resolved["structure"]["still_water_level"].get<double>(), 0.2);
  // The structure continues the bed wall: one polyline.
  EXPECT_EQ(solver::case_walls(spec).size(), 1u);
  // A sweep's --set changes the crest and nothing else.
  LoadResult high = load(seawall(), {"structure.crest_height=0.08"});
  ASSERT_TRUE(high.ok()) << format_problems(high.problems);
  EXPECT_DOUBLE_EQ(solver::crest_level(*high.preset->spec.structure), 0.28);
}

TEST(StructurePreset, UnknownKeyWrongTypeAndMissingKey) {
  EXPECT_EQ(problems({{"structure", {{"crest_hieght", 0.1}}}}),
            "cases/x.json: /structure/crest_hieght: expected a known key (did you mean \"crest_height\"?), found "
            "\"crest_hieght\"\n");
  EXPECT_EQ(problems({{"structure", {{"type", "curved"}}}}),
            "cases/x.json: /structure/type: expected one of \"vertical\", \"sloping\", found \"curved\"\n");
  EXPECT_EQ(problems({{"structure", {{"basin_length", "long"}}}}),
            "cases/x.json: /structure/basin_length: expected a number, found a string \"long\"\n");
  EXPECT_EQ(problems({{"structure", {{"type", "sloping"}}}}),
            "cases/x.json: /structure/slope: expected cot(alpha) of the seaward face (3 for 1:3), found nothing\n");
}

TEST(StructurePreset, ImpossibleGeometryIsRefused) {
  EXPECT_EQ(problems({{"structure", {{"slope", 2.0}}}}),
            "cases/x.json: /structure/slope: expected 0 (or absent) for a vertical wall, found 2\n");
  EXPECT_EQ(problems({{"structure", {{"crest_width", 0.02}}}}),
            "cases/x.json: /structure/crest_width: expected a number >= the wall's thickness 0.06 m (layers x "
            "dr0), found 0.02\n");
  EXPECT_EQ(problems({{"structure", {{"basin_length", 1.5}}}}),
            "cases/x.json: /structure/basin_length: expected a basin whose far wall and its layers end inside "
            "the domain (x <= 3.3 m), found 1.5 (far wall at x = 3.6 m)\n");
  EXPECT_EQ(problems(json::object(), {"structure.crest_height=-0.1"}),
            "--set: /structure/crest_height: expected a number >= 0 (m above still water), found -0.1\n");
  EXPECT_EQ(problems({{"structure", {{"still_water_level", 0.25}}}}),
            "cases/x.json: /structure/still_water_level: expected the still level of the fluid blocks (the top "
            "of the highest, 0.2 m) within dr0/2, found 0.25\n");
}

TEST(StructurePreset, GateNeedsAnXWithoutAStructure) {
  json doc = seawall();
  doc.erase("structure");
  EXPECT_EQ(format_problems(load(doc).problems),
            "cases/x.json: /probes/0/x: expected a number (m) for a overtopping_gate probe (or a \"structure\" "
            "block: x is then its crest's landward edge), found nothing\n");
}

}  // namespace
}  // namespace overtop::app
