// Preset loading: one test per class of bad input, each asserting the exact line the user sees.
#include "app/preset/preset_loader.h"
#include "tests/support/minimal_preset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kData = fs::path(OVERTOP_SOURCE_DIR) / "tests/app/data";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using test::load_patched;

std::string problems(const LoadResult& result) { return format_problems(result.problems); }

TEST(PresetLoader, LoadsMinimalPresetWithDefaultsFilledIn) {
  LoadResult result = load_preset(kData / "minimal.json", {});
  ASSERT_TRUE(result.ok()) << problems(result);
  const Preset& preset = *result.preset;
  EXPECT_EQ(preset.source, kData / "minimal.json");
  EXPECT_EQ(preset.spec.name, "tiny_dam");
  EXPECT_DOUBLE_EQ(preset.spec.dr0, 0.01);
  ASSERT_EQ(preset.spec.walls.size(), 1u);
  EXPECT_EQ(preset.spec.walls[0].points.size(), 4u);
  ASSERT_EQ(preset.spec.fluid.size(), 1u);
  ASSERT_TRUE(preset.spec.fluid[0].box.has_value());
  EXPECT_DOUBLE_EQ(preset.spec.fluid[0].box->max.y(), 0.3);
  ASSERT_EQ(preset.spec.probes.size(), 1u);
  EXPECT_EQ(preset.spec.probes[0].type, solver::ProbeType::SurgeFront);
  EXPECT_EQ(preset.spec.solver.scheme, solver::SchemeKind::Wcsph);

  // resolved.json holds every key with the value the run uses, defaults included.
  const json& r = preset.resolved;
  EXPECT_EQ(r["gravity"], json::array({0.0, -9.81}));
  EXPECT_EQ(r["solver"]["scheme"], "wcsph");
  EXPECT_EQ(r["solver"]["kernel"], "wendland_c2");
  EXPECT_EQ(r["solver"]["h_over_dr0"], 1.3);
  EXPECT_EQ(r["solver"]["density_diffusion"]["delta"], 0.1);
  EXPECT_EQ(r["solver"]["ppe"]["max_iterations"], 1000);
  EXPECT_EQ(r["turbulence"]["model"], "sps");
  EXPECT_EQ(r["surface_viscosity"]["enabled"], false);
  EXPECT_EQ(r["surface_viscosity"]["ramp"], json::array({0.75, 0.95}));
  EXPECT_FALSE(r["surface_viscosity"].contains("nu"));  // optional, no default
  EXPECT_EQ(r["walls"][0]["layers"], 0);
  EXPECT_EQ(r["open_sides"], json::array());
  EXPECT_EQ(r["probes"][0]["direction"], 1.0);
  EXPECT_EQ(r["output"]["fps"], 30.0);
  EXPECT_EQ(r["output"]["field"], "pressure");
  EXPECT_EQ(r["output"]["colormap"], "viridis");
  EXPECT_EQ(r["output"]["video"], true);
  EXPECT_FALSE(r["output"].contains("range"));  // from physical scales when not given
  EXPECT_EQ(preset.output.width, 1280);
  EXPECT_EQ(preset.output.render.width, 1280);
  EXPECT_FALSE(preset.output.range_given);
}

TEST(PresetLoader, ResolvedPresetLoadsBackToItself) {
  LoadResult first = load_preset(kData / "minimal.json", {});
  ASSERT_TRUE(first.ok()) << problems(first);
  LoadResult second = load_preset_text(first.preset->resolved.dump(2), "resolved.json", {});
  ASSERT_TRUE(second.ok()) << problems(second);
  EXPECT_EQ(second.preset->resolved, first.preset->resolved);
}

TEST(PresetLoader, NameDefaultsToFileStem) {
  json doc = json::parse(read_text(kData / "minimal.json"));
  doc.erase("name");
  LoadResult result = load_preset_text(doc.dump(), "cases/still_tank.json", {});
  ASSERT_TRUE(result.ok()) << problems(result);
  EXPECT_EQ(result.preset->spec.name, "still_tank");
  EXPECT_EQ(result.preset->resolved["name"], "still_tank");
}

TEST(PresetLoader, ReadsEveryBlock) {
  LoadResult result = load_patched(json::parse(R"({
    "open_sides": ["right", "top"],
    "solver": {"scheme": "isph", "kernel": "cubic_spline", "integrator": "verlet", "c0": 40,
               "ppe": {"source": "mixed", "tolerance": 1e-8}, "shifting": {"enabled": false}},
    "turbulence": {"model": "none"},
    "surface_viscosity": {"enabled": true, "coefficient": 0.05, "reference_depth": 0.3,
                          "criterion": "position_divergence", "ramp": [0.7, 0.9]},
    "initial_wave": {"amplitude": 0.01, "length": 0.4},
    "probes": [{"name": "gauge", "type": "wave_gauge", "x": 0.1},
               {"name": "p1", "type": "pressure", "position": [0.3, 0.01]}],
    "output": {"field": "surface_viscosity", "colormap": "turbo", "range": [0, 0.001],
               "width": 640, "height": 360, "png": true, "vtk": true}
  })"));
  ASSERT_TRUE(result.ok()) << problems(result);
  const solver::CaseSpec& spec = result.preset->spec;
  EXPECT_TRUE(spec.open_sides.right && spec.open_sides.top);
  EXPECT_FALSE(spec.open_sides.left || spec.open_sides.bottom);
  EXPECT_EQ(spec.solver.scheme, solver::SchemeKind::Isph);
  EXPECT_EQ(spec.solver.kernel, solver::KernelKind::CubicSpline);
  EXPECT_EQ(spec.solver.integrator, solver::IntegratorKind::Verlet);
  EXPECT_EQ(spec.solver.ppe.source, solver::PpeSource::Mixed);
  EXPECT_DOUBLE_EQ(spec.solver.ppe.tolerance, 1e-8);
  EXPECT_FALSE(spec.solver.shifting.enabled);
  EXPECT_EQ(spec.turbulence.model, solver::TurbulenceModel::None);
  EXPECT_TRUE(spec.surface_viscosity.enabled);
  EXPECT_EQ(spec.surface_viscosity.coefficient, 0.05);
  EXPECT_FALSE(spec.surface_viscosity.nu.has_value());
  EXPECT_EQ(spec.surface_viscosity.criterion, solver::SurfaceCriterion::PositionDivergence);
  EXPECT_DOUBLE_EQ(spec.surface_viscosity.ramp_full, 0.7);
  EXPECT_DOUBLE_EQ(spec.initial_wave_length, 0.4);
  ASSERT_EQ(spec.probes.size(), 2u);
  EXPECT_EQ(spec.probes[0].type, solver::ProbeType::WaveGauge);
  EXPECT_DOUBLE_EQ(spec.probes[0].x, 0.1);
  const OutputSpec& out = result.preset->output;
  EXPECT_EQ(out.render.field, solver::Field::SurfaceViscosity);
  EXPECT_EQ(out.render.colormap, render::Colormap::Turbo);
  EXPECT_TRUE(out.range_given);
  EXPECT_FLOAT_EQ(out.render.range.max, 0.001f);
  EXPECT_EQ(out.render.height, 360);
  EXPECT_TRUE(out.png && out.vtk && out.video);
}

// The position is where the parser noticed: the end of the token after the missing comma.
TEST(PresetLoader, SyntaxErrorGivesLineAndColumn) {
  const fs::path file = kData / "syntax_error.json";
  EXPECT_EQ(problems(load_preset(file, {})),
            file.string() +
                ": line 4, column 12: expected valid JSON, found syntax error while parsing object - "
                "unexpected string literal; expected '}'\n");
}

TEST(PresetLoader, EmptyFileIsASyntaxError) {
  EXPECT_EQ(problems(load_preset_text("", "cases/x.json", {})),
            "cases/x.json: line 1, column 1: expected valid JSON, found syntax error while parsing value - "
            "unexpected end of input; expected '[', '{', or a literal\n");
}

TEST(PresetLoader, NumberTooLargeIsRefused) {
  EXPECT_EQ(problems(load_preset_text(R"({"dr0": 1e400})", "cases/x.json", {})),
            "cases/x.json: /dr0 (line 1, column 9): expected a number within a double's range (|x| <= 1.8e+308), "
            "found 1e400\n");
}

TEST(PresetLoader, TopLevelMustBeAnObject) {
  EXPECT_EQ(problems(load_preset_text("[1, 2]", "cases/x.json", {})),
            "cases/x.json: expected a JSON object at the top level, found an array [1,2]\n");
}

TEST(PresetLoader, UnknownKeySuggestsClosestKnownKey) {
  EXPECT_EQ(problems(load_patched({{"solver", {{"shceme", "isph"}}}})),
            "cases/x.json: /solver/shceme: expected a known key (did you mean \"scheme\"?), found \"shceme\"\n");
  EXPECT_EQ(problems(load_patched({{"surface_viscocity", {{"enabled", true}}}})),
            "cases/x.json: /surface_viscocity: expected a known key (did you mean \"surface_viscosity\"?), "
            "found \"surface_viscocity\"\n");
}

TEST(PresetLoader, UnknownKeyFarFromAnyListsTheKnownOnes) {
  EXPECT_EQ(problems(load_patched({{"output", {{"bitrate", 5}}}})),
            "cases/x.json: /output/bitrate: expected a known key (one of \"fps\", \"playback\", \"size\", "
            "\"width\", \"height\", \"field\", \"colormap\", \"range\", \"overlay\", \"style\", \"view\", \"title\", "
            "\"caption\", \"charts\", \"video\", \"png\", \"vtk\", \"checkpoint_every\"), "
            "found \"bitrate\"\n");
}

TEST(PresetLoader, WrongTypeNamesExpectedAndFoundType) {
  EXPECT_EQ(problems(load_patched({{"dr0", "0.01"}})),
            "cases/x.json: /dr0: expected a number, found a string \"0.01\"\n");
  EXPECT_EQ(problems(load_patched({{"output", {{"video", 1}}}})),
            "cases/x.json: /output/video: expected true or false, found a number 1\n");
  EXPECT_EQ(problems(load_patched({{"domain", {{"min", {0}}}}})),
            "cases/x.json: /domain/min: expected [x, y] (two numbers), found an array [0]\n");
  EXPECT_EQ(problems(load_patched({{"walls", {{{"points", {{0, 0}, {1, 0}}}, {"layers", 2.5}}}}})),
            "cases/x.json: /walls/0/layers: expected an integer, found a number 2.5\n");
}

TEST(PresetLoader, MissingRequiredKey) {
  json doc = json::parse(read_text(kData / "minimal.json"));
  doc.erase("domain");
  EXPECT_EQ(problems(load_preset_text(doc.dump(), "cases/x.json", {})),
            "cases/x.json: /domain: expected an object {\"min\": [x, y], \"max\": [x, y]} (m), found nothing\n");
}

TEST(PresetLoader, NegativeDr0) {
  EXPECT_EQ(problems(load_patched({{"dr0", -0.01}})),
            "cases/x.json: /dr0: expected a number > 0 (m), found -0.01\n");
}

TEST(PresetLoader, AbsurdlySmallDr0GivesEstimateAndLimit) {
  EXPECT_EQ(problems(load_patched({{"dr0", 1e-5}})),
            "cases/x.json: /dr0: expected a spacing giving at most 5e+06 particles (2 GB at 400 B each), "
            "found 1e-05 (about 6e+08 particles, 240 GB)\n");
}

TEST(PresetLoader, ZeroDuration) {
  EXPECT_EQ(problems(load_patched({{"duration", 0}})),
            "cases/x.json: /duration: expected a number > 0 (s), found 0\n");
}

TEST(PresetLoader, NonPositiveFps) {
  EXPECT_EQ(problems(load_patched({{"output", {{"fps", 0}}}})),
            "cases/x.json: /output/fps: expected a number > 0 (frames per video second), found 0\n");
  EXPECT_EQ(problems(load_patched({{"output", {{"fps", -24}}}})),
            "cases/x.json: /output/fps: expected a number > 0 (frames per video second), found -24\n");
}

TEST(PresetLoader, FrameSizeMustBeEvenAndBounded) {
  EXPECT_EQ(problems(load_patched({{"output", {{"width", 1279}, {"height", 8}}}})),
            "cases/x.json: /output/width: expected an even integer in [16, 7680] (pixels), found 1279\n"
            "cases/x.json: /output/height: expected an even integer in [16, 7680] (pixels), found 8\n");
}

TEST(PresetLoader, ColourRangeMustIncrease) {
  EXPECT_EQ(problems(load_patched({{"output", {{"range", {5, 1}}}}})),
            "cases/x.json: /output/range: expected [min, max] with min < max (in the field's unit), found [5, 1]\n");
}

TEST(PresetLoader, BadEnumListsAllowedValues) {
  EXPECT_EQ(problems(load_patched({{"solver", {{"kernel", "gaussian"}}}})),
            "cases/x.json: /solver/kernel: expected one of \"wendland_c2\", \"cubic_spline\", found \"gaussian\"\n");
  EXPECT_EQ(problems(load_patched({{"output", {{"field", "speed"}}}})),
            "cases/x.json: /output/field: expected one of \"pressure\", \"velocity\", \"density_error\", "
            "\"effective_viscosity\", \"turbulent_viscosity\", \"surface_viscosity\", \"k_sps\", "
            "\"surface_flag\", \"vorticity\", \"kernel_sum\", found \"speed\"\n");
  EXPECT_EQ(problems(load_patched({{"open_sides", {"left", "up"}}})),
            "cases/x.json: /open_sides/1: expected one of \"left\", \"right\", \"top\", \"bottom\", found \"up\"\n");
}

TEST(PresetLoader, ProbeKeysFollowItsType) {
  EXPECT_EQ(problems(load_patched({{"probes", {{{"name", "g"}, {"type", "wave_gauge"}, {"position", {0.1, 0.1}}}}}})),
            "cases/x.json: /probes/0/position: expected no \"position\" (a wave_gauge probe takes \"x\"), "
            "found an array [0.1,0.1]\n"
            "cases/x.json: /probes/0/x: expected a number (m) for a wave_gauge probe, found nothing\n");
}

TEST(PresetLoader, ProbeNameMustBeAFileName) {
  EXPECT_EQ(problems(load_patched({{"probes", {{{"name", "../p"}, {"type", "pressure"}, {"position", {0.1, 0.1}}}}}})),
            "cases/x.json: /probes/0/name: expected a name of letters, digits, \"_\", \"-\" or \".\" "
            "(it names probes/<name>.csv), found \"../p\"\n");
}

TEST(PresetLoader, SeveralProblemsReportedAtOnce) {
  const fs::path file = kData / "several_problems.json";
  const std::string f = file.string() + ": ";
  EXPECT_EQ(problems(load_preset(file, {})),
            f + "/solver/kernel: expected one of \"wendland_c2\", \"cubic_spline\", found \"gaussian\"\n" +
            f + "/solver/cfl: expected a number, found a string \"0.2\"\n" +
            f + "/output/fps: expected a number > 0 (frames per video second), found 0\n" +
            f + "/output/width: expected an even integer in [16, 7680] (pixels), found 1279\n" +
            f + "/solver/shceme: expected a known key (did you mean \"scheme\"?), found \"shceme\"\n" +
            f + "/dr0: expected a number > 0 (m), found -0.01\n" +
            f + "/duration: expected a number > 0 (s), found 0\n" +
            f + "/fluid/0/box: expected a box inside the domain [0, 0] to [1, 1] (m), found [0.1, 0.1] to [0.5, 1.5]\n" +
            f + "/probes/0/position: expected a point inside the domain [0, 0] to [1, 1] (m), found [2, 0.5]\n");
}

TEST(PresetLoader, DeepNestingIsRefusedWithoutCrashing) {
  const std::string deep(100000, '[');
  EXPECT_EQ(problems(load_preset_text(deep, "cases/deep.json", {})),
            "cases/deep.json: line 1, column 65: expected JSON nested at most 64 levels deep, found deeper nesting\n");
  const std::string deep_value = "{\n  \"dr0\": " + std::string(100000, '[') + std::string(100000, ']') + "\n}";
  EXPECT_EQ(problems(load_preset_text(deep_value, "cases/deep.json", {})),
            "cases/deep.json: line 2, column 73: expected JSON nested at most 64 levels deep, found deeper nesting\n");
  // Brackets inside strings are text, not nesting.
  json doc = json::parse(read_text(kData / "minimal.json"));
  doc["description"] = std::string(1000, '[');
  EXPECT_TRUE(load_preset_text(doc.dump(), "cases/x.json", {}).ok());
}

TEST(PresetLoader, MissingFile) {
  const fs::path file = kData / "no_such_preset.json";
  EXPECT_EQ(problems(load_preset(file, {})), file.string() + ": expected an existing preset file, found no such file\n");
}

TEST(PresetLoader, DirectoryGivenAsPreset) {
  EXPECT_EQ(problems(load_preset(kData, {})), kData.string() + ": expected a preset file, found a directory\n");
}

TEST(PresetLoader, HugeFileIsRefusedUnread) {
  const fs::path dir = fs::path(OVERTOP_TEST_OUTPUT_DIR) / "preset_loader";
  fs::create_directories(dir);
  const fs::path file = dir / "huge.json";
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(kMaxPresetBytes + 1, ' ');
  }
  EXPECT_EQ(problems(load_preset(file, {})),
            file.string() + ": expected a file of at most 16 MiB, found a file of 16777217 bytes\n");
  fs::remove(file);
}

// The shipped presets are the first users of every key.
TEST(PresetLoader, EveryShippedCaseLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(OVERTOP_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".json") continue;
    LoadResult result = load_preset(entry.path(), {});
    EXPECT_TRUE(result.ok()) << format_problems(result.problems);
    // Each is drawn in whole rows of its dr0, so it starts at the still level it names.
    EXPECT_EQ(format_warnings(result.warnings), "") << entry.path();
    ++count;
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace overtop::app
