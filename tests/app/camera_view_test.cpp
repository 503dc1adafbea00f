// `output.view`, `output.style`, `output.title` and `output.caption` as the user writes them:
// a region or a named target read into the RenderSpec, and each bad input refused with the
// exact line (file, JSON path, expected, found), from the file and from --set.
#include "app/preset/camera_view.h"

#include <gtest/gtest.h>

#include "app/preset/preset_loader.h"
#include "solver/structure.h"

namespace overtop::app {
namespace {

using nlohmann::json;

// A flume 3.4 m long (margin 5 % of it: 0.17 m) with a vertical seawall at x = 2 m, crest
// 0.05 m above 0.2 m of water, a gauge and the gate.
json seawall() {
  return json::parse(R"({
    "name": "wall", "description": "Waves on a wall; a second clause", "dr0": 0.02, "duration": 0.1,
    "domain": {"min": [-0.1, -0.15], "max": [3.3, 0.6]},
    "walls": [{"points": [[0, 0.6], [0, 0], [2.0, 0]]}],
    "structure": {"type": "vertical", "toe_x": 2.0, "bed_level": 0.0, "crest_height": 0.05,
                  "crest_width": 0.1, "basin_floor": -0.05, "basin_length": 0.6},
    "fluid": [{"box": {"min": [0, 0], "max": [2.0, 0.2]}}],
    "probes": [{"name": "g1", "type": "wave_gauge", "x": 0.5}, {"name": "q", "type": "overtopping_gate"}]
  })");
}

LoadResult load(const json& patch, const std::vector<std::string>& sets = {}) {
  json doc = seawall();
  doc.merge_patch(patch);
  return load_preset_text(doc.dump(2), "cases/x.json", sets);
}

std::string problems(const json& patch, const std::vector<std::string>& sets = {}) {
  return format_problems(load(patch, sets).problems);
}

void expect_region(const std::optional<render::Region>& r, float x0, float y0, float x1, float y1) {
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->min[0], x0, 1e-6);
  EXPECT_NEAR(r->min[1], y0, 1e-6);
  EXPECT_NEAR(r->max[0], x1, 1e-6);
  EXPECT_NEAR(r->max[1], y1, 1e-6);
}

TEST(CameraView, DefaultIsTheWholeDomainInParticles) {
  const LoadResult r = load(json::object());
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_FALSE(r.preset->output.render.view.has_value());
  EXPECT_EQ(r.preset->output.render.style, render::DrawStyle::Particles);
  EXPECT_EQ(r.preset->output.caption, "Waves on a wall");  // the description's first clause
  EXPECT_EQ(r.preset->output.title, "");
}

TEST(CameraView, StructureTargetFromSetIsToeToCrestGrownByTheMargin) {
  const LoadResult r = load(json::object(), {"output.view=structure", "output.style=fluid"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  // Toe (2.0, 0.0) to the crest's landward edge (2.1, 0.25), basin floor −0.05; margin 0.17 m.
  expect_region(r.preset->output.render.view, 2.0f - 0.17f, -0.05f - 0.17f, 2.1f + 0.17f, 0.25f + 0.17f);
  EXPECT_EQ(r.preset->output.render.style, render::DrawStyle::Fluid);
}

TEST(CameraView, TargetsWithMarginAndRegions) {
  LoadResult r = load({{"output", {{"view", {{"target", "gate"}, {"margin", 0.1}}}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  expect_region(r.preset->output.render.view, 2.0f, 0.15f, 2.2f, 0.35f);  // gate x = 2.1, crest 0.25
  r = load({{"output", {{"view", {{"target", "g1"}, {"margin", 0.2}}}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  expect_region(r.preset->output.render.view, 0.3f, 0.0f, 0.7f, 0.4f);  // (0.5, still level 0.2)
  r = load({{"output", {{"view", {{"min", {1.5, -0.1}}, {"max", {2.5, 0.4}}}}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  expect_region(r.preset->output.render.view, 1.5f, -0.1f, 2.5f, 0.4f);
}

TEST(CameraView, BadViewsAreRefusedWithPathExpectedAndFound) {
  EXPECT_EQ(problems({{"output", {{"view", "crest"}}}}),
            "cases/x.json: /output/view: expected \"structure\" (with a \"structure\" block), \"gate\" (with an "
            "overtopping_gate probe) or a probe name; this case has \"structure\", \"gate\", \"g1\", \"q\", found "
            "\"crest\"\n");
  EXPECT_EQ(problems({{"output", {{"view", {{"min", {2.5, 0.0}}, {"max", {1.5, 0.4}}}}}}}),
            "cases/x.json: /output/view/max: expected a point above and right of \"min\" (m), found [1.5, 0.4] "
            "with min [2.5, 0]\n");
  EXPECT_EQ(problems({{"output", {{"view", {{"min", {5.0, 0.0}}, {"max", {6.0, 0.4}}}}}}}),
            "cases/x.json: /output/view/min: expected a region that overlaps the domain, found [5, 0] to [6, 0.4]\n");
  EXPECT_EQ(problems({{"output", {{"view", {{"target", "gate"}, {"margin", -1}}}}}}),
            "cases/x.json: /output/view/margin: expected a number >= 0 (m), found -1\n");
  EXPECT_EQ(problems({{"output", {{"view", {{"max", {1.0, 1.0}}}}}}}),
            "cases/x.json: /output/view/min: expected [x, y] (m), or a \"target\", found nothing\n");
  EXPECT_EQ(problems({{"output", {{"view", {{"target", "gate"}, {"zoom", 2}}}}}}),
            "cases/x.json: /output/view/zoom: expected a known key (one of \"follow\", \"target\", \"margin\", "
            "\"min\", \"max\"), found \"zoom\"\n");
  EXPECT_EQ(problems({{"output", {{"style", "smooth"}}}}),
            "cases/x.json: /output/style: expected one of \"particles\", \"fluid\", found \"smooth\"\n");
  EXPECT_EQ(problems(json::object(), {"output.view=gates"}),
            "--set: /output/view: expected \"structure\" (with a \"structure\" block), \"gate\" (with an "
            "overtopping_gate probe) or a probe name; this case has \"structure\", \"gate\", \"g1\", \"q\", found "
            "\"gates\"\n");
}

// {"follow": "front"} follows the case's surge_front probe; its keys are checked like any other.
TEST(CameraView, FollowTakesASurgeFrontProbeAndCheckedKeys) {
  const json front = {{"probes", {{{"name", "g1"}, {"type", "wave_gauge"}, {"x", 0.5}},
                                  {{"name", "surge"}, {"type", "surge_front"}, {"position", {0.2, 0.0}}}}}};
  LoadResult r = load(front, {R"(output.view={"follow": "front", "width": 1.2, "lead": 0.3})"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_FALSE(r.preset->output.render.view.has_value());
  ASSERT_TRUE(r.preset->output.render.follow.has_value());
  const render::FollowFront& f = *r.preset->output.render.follow;
  EXPECT_EQ(f.probe, "surge");
  EXPECT_EQ(f.column, "front_x");
  EXPECT_FLOAT_EQ(f.origin_x, 0.2f);
  EXPECT_FLOAT_EQ(f.direction, 1.0f);
  EXPECT_FLOAT_EQ(f.width, 1.2f);
  EXPECT_FLOAT_EQ(f.lead, 0.3f);
  r = load(front, {R"(output.view={"follow": "surge"})"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_FLOAT_EQ(r.preset->output.render.follow->width, 1.7f);  // half the 3.4 m domain

  EXPECT_EQ(problems({{"output", {{"view", {{"follow", "front"}}}}}}),
            "cases/x.json: /output/view/follow: expected \"front\" or the name of a surge_front probe (the front it "
            "follows); this case has none, found \"front\"\n");
  json bad = front;
  bad["output"] = {{"view", {{"follow", "g1"}, {"width", 0}, {"lead", 0.6}, {"smoothing", -1}, {"margin", 0.1}}}};
  EXPECT_EQ(problems(bad),
            "cases/x.json: /output/view/width: expected a number > 0 (m, the window's width), found 0\n"
            "cases/x.json: /output/view/lead: expected a number in [0, 0.45] (of the width: how far ahead of the "
            "centre the front sits), found 0.6\n"
            "cases/x.json: /output/view/smoothing: expected a number >= 0 (s, the camera's easing time; 0: none), "
            "found -1\n"
            "cases/x.json: /output/view/margin: expected no \"margin\" (only a view with a \"target\" takes it), "
            "found a number 0.1\n"
            "cases/x.json: /output/view/follow: expected \"front\" or the name of a surge_front probe (the front it "
            "follows); this case has \"surge\", found \"g1\"\n");
}

// `output.size` names the two video sizes; `width`/`height` still give any other, not both.
TEST(OutputSize, PresetsBesideWidthAndHeight) {
  LoadResult r = load(json::object(), {"output.size=1080p"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_EQ(r.preset->output.width, 1920);
  EXPECT_EQ(r.preset->output.height, 1080);
  EXPECT_EQ(r.preset->output.render.width, 1920);
  r = load({{"output", {{"size", "720p"}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_EQ(r.preset->output.width, 1280);
  EXPECT_EQ(r.preset->output.height, 720);
  r = load({{"output", {{"width", 640}, {"height", 360}}}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_EQ(r.preset->output.width, 640);
  EXPECT_EQ(problems({{"output", {{"size", "4k"}}}}),
            "cases/x.json: /output/size: expected one of \"720p\", \"1080p\", found \"4k\"\n");
  EXPECT_EQ(problems({{"output", {{"width", 640}}}}, {"output.size=720p"}),
            "cases/x.json: /output/width: expected no \"width\" (\"size\" gives the width and height; give either "
            "\"size\" or \"width\" and \"height\"), found a number 640\n");
}

TEST(CameraView, StructureTargetNeedsAStructure) {
  json doc = seawall();
  doc.erase("structure");
  doc["probes"] = json::array({{{"name", "g1"}, {"type", "wave_gauge"}, {"x", 0.5}}});
  EXPECT_EQ(target_box(load_preset_text(doc.dump(), "cases/x.json", {}).preset->spec, "structure"), std::nullopt);
}

}  // namespace
}  // namespace overtop::app

namespace overtop::app {
namespace {

TEST(ChartsKey, NamesProbeColumnsAndRefusesOthers) {
  const LoadResult r = load(json::object(), {R"(output.charts=["g1.eta","q.volume"])"});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  ASSERT_EQ(r.preset->output.charts.size(), 2u);
  EXPECT_EQ(r.preset->output.charts[1].probe, "q");
  EXPECT_EQ(r.preset->output.charts[1].column, "volume");
  EXPECT_EQ(r.preset->output.charts[1].unit, "m3/m");
  EXPECT_EQ(problems({{"output", {{"charts", {"g1.height"}}}}}),
            "cases/x.json: /output/charts/0: expected one of \"g1.eta\", \"g1.surface_y\", \"q.volume\", "
            "\"q.discharge\", found \"g1.height\"\n");
}

}  // namespace
}  // namespace overtop::app
